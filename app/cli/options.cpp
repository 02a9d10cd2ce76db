#include "cli/options.hpp"

#include <cstdlib>
#include <sstream>

namespace kneewalk::cli {

void add_model_options(CLI::App& app, ModelOptions& m) {
  for (const auto& f : reference_fields())
    app.add_option(std::string("--") + f.name, m.ref.*f.member, f.help)->check(in(f.range))->capture_default_str();
  for (const auto& f : biped_fields())
    app.add_option(std::string("--") + f.name, m.params.*f.member, f.help)->check(in(f.range))->capture_default_str();
  app.add_option("--slope", m.params.slope, "ground slope, downhill toward +x [rad]")
      ->check(in(Range::between(-0.5, 0.5)))
      ->capture_default_str();
  add_scuffing_option(app, m.scuffing);
}

void add_scuffing_option(CLI::App& app, sim::Scuffing& s) {
  app.add_option_function<std::string>(
         "--scuffing", [&s](const std::string& word) { s = *sim::scuffing_from_string(word); },
         "ends-step: a swing foot below the ground mid-swing ends the step; ignored: it passes "
         "through (Sections 6.2-6.3)")
      ->check(CLI::IsMember({std::string(sim::to_string(sim::Scuffing::EndsStep)),
                             std::string(sim::to_string(sim::Scuffing::Ignored))}))
      ->default_str(std::string(sim::to_string(s)));
}

CLI::Validator in(const Range& r) {
  return CLI::Validator(
      [r](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0') return "'" + text + "' is not a number";
        if (!r.contains(v)) return "value " + format_number(v) + " must be " + r.describe();
        return "";
      },
      "");
}

Vec3 parse_triple(const std::string& text, const std::string& option) {
  std::istringstream in(text);
  Vec3 v;
  char sep = 0;
  if (!(in >> v[0] >> sep) || sep != ',' || !(in >> v[1] >> sep) || sep != ',' || !(in >> v[2]) ||
      !(in >> std::ws).eof())
    throw CLI::ValidationError(option, "expected three comma-separated numbers, got '" + text + "'");
  if (!v.allFinite()) throw CLI::ValidationError(option, "the numbers must be finite, got '" + text + "'");
  return v;
}

std::optional<analysis::dfc::Control> DfcOptions::control() const {
  // K = 0 is the uncontrolled walker: the command then writes exactly what it writes without the option.
  if (!gain || *gain == 0.0) return std::nullopt;
  analysis::dfc::Control c;
  c.gain = *gain;
  c.state = *analysis::dfc::parse_feedback(state);  // the option's check admits the three names only
  return c;
}

void add_dfc_options(CLI::App& app, DfcOptions& d) {
  app.add_option("--dfc-gain", d.gain,
                 "delayed feedback control: A_m of step k is A_m + K (x_k - x_k-1), x the state of --dfc-state "
                 "after heel strikes k and k-1 (clamped to +-0.3 rad; the first step has x_-1 = x_0); it vanishes on a "
                 "period-1 gait; 0: no control")
      ->check(in(Range{}));
  app.add_option("--dfc-state", d.state, "the state the control feeds back: th1, dth1 or dth2")
      ->check(CLI::IsMember({"th1", "dth1", "dth2"}))
      ->needs(app.get_option("--dfc-gain"));
}

}  // namespace kneewalk::cli
