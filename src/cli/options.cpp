#include "cli/options.hpp"

#include <sstream>

namespace kneewalk::cli {

void add_model_options(CLI::App& app, ModelOptions& m) {
  auto& p = m.params;
  auto& r = m.ref;
  app.add_option("--Am", r.Am, "knee flexion amplitude A_m [rad]")->capture_default_str();
  app.add_option("--Tset", r.Tset, "settling time T_set [s]")->capture_default_str();
  app.add_option("--delta", r.delta, "bending delay δ [s]")->capture_default_str();
  app.add_option("--R", p.R, "foot radius [m]")->capture_default_str();
  app.add_option("--a2", p.a2, "thigh length [m]")->capture_default_str();
  app.add_option("--a3", p.a3, "shank length [m]")->capture_default_str();
  app.add_option("--r2", p.r2, "hip to thigh mass [m]")->capture_default_str();
  app.add_option("--r3", p.r3, "knee to shank mass [m]")->capture_default_str();
  app.add_option("--m2", p.m2, "thigh mass [kg]")->capture_default_str();
  app.add_option("--m3", p.m3, "shank mass [kg]")->capture_default_str();
  app.add_option("--mH", p.mH, "hip mass [kg]")->capture_default_str();
  app.add_option("--l", p.l, "leg length, must equal a2 + a3 [m]")->capture_default_str();
  app.add_option("--g", p.g, "gravity [m/s^2]")->capture_default_str();
  app.add_flag("--ignore-scuffing", m.ignore_scuffing,
               "let the swing foot pass through the ground mid-swing (Sections 6.2-6.3)");
}

Vec3 parse_triple(const std::string& text, const std::string& option) {
  std::istringstream in(text);
  Vec3 v;
  char sep = 0;
  if (!(in >> v[0] >> sep) || sep != ',' || !(in >> v[1] >> sep) || sep != ',' || !(in >> v[2]) ||
      !(in >> std::ws).eof())
    throw CLI::ValidationError(option, "expected three comma-separated numbers, got '" + text + "'");
  return v;
}

}  // namespace kneewalk::cli
