// Walks the kneed biped with a knee reference of this program's choosing and prints the fixed
// point of its gait: first eq. (4) with parameters other than the paper's, then a Bézier knee
// flexion from ordinates of our own. Built against the installed package (CMakeLists.txt).
//
//   walk_own_knee [--Am A] [--Tset T] [--delta D] [--bezier c1,c2,...]
//
// Every number is printed with %.17g, so that it reads back to the same double: the eq. (4)
// fixed point is `kneewalk fixed-point --Am A --Tset T --delta D --json`'s "state" to the bit.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include "model/params.hpp"  // BipedParams (Table I), ReferenceParams (eq. 4, or Bézier ordinates)
#include "sim/walker.hpp"    // WalkerInputs, from_section
#include "study/gait.hpp"    // the gait study: fixed point, multipliers, descriptors

namespace {

void print_gait(const kneewalk::study::gait::Result& r) {
  const kneewalk::sim::JointState s = kneewalk::sim::from_section(r.gait.fp.x);
  std::printf("state");
  for (int i = 0; i < 3; ++i) std::printf(" %.17g", s.th[i]);
  for (int i = 0; i < 3; ++i) std::printf(" %.17g", s.dth[i]);
  std::printf("\nmultiplier_moduli");
  for (const auto& m : r.gait.fp.multipliers) std::printf(" %.17g", std::abs(m));
  std::printf("\nstep_period %.17g\nspeed %.17g\nspecific_resistance %.17g\n", r.descriptors.step_period,
              r.descriptors.speed, r.descriptors.specific_resistance);
}

std::vector<double> parse_list(const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) out.push_back(std::stod(item));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace kneewalk;
  // Eq. (4) with our own amplitude, settling time and delay (the paper's: 1.2 rad, 0.8 s, 0.2 s).
  ReferenceParams own{.Am = 1.25, .Tset = 0.8, .delta = 0.15};
  // A Bézier flexion on [0, T_set] of our own: ordinates 0, 0, c1..cm, 0, 0 [rad], so the knee
  // starts and ends the swing locked (model/kneed_biped.hpp, bezier_reference_t).
  std::vector<double> bezier{0.0, 0.3, 1.4, 2.1, 1.4};
  try {
    for (int i = 1; i + 1 < argc; i += 2) {
      const std::string flag = argv[i], value = argv[i + 1];
      if (flag == "--Am")
        own.Am = std::stod(value);
      else if (flag == "--Tset")
        own.Tset = std::stod(value);
      else if (flag == "--delta")
        own.delta = std::stod(value);
      else if (flag == "--bezier")
        bezier = parse_list(value);
      else
        throw std::invalid_argument("unknown option " + flag);
    }
    if (argc % 2 == 0) throw std::invalid_argument("every option takes a value");

    study::gait::Config eq4;
    eq4.model.ref = own;  // Table I's robot, the default scuffing rule
    eq4.model.ref.validate();
    std::printf("reference eq4 Am %.17g Tset %.17g delta %.17g\n", own.Am, own.Tset, own.delta);
    print_gait(study::gait::run(eq4));

    study::gait::Config spline;
    spline.model.ref = ReferenceParams{.Tset = own.Tset, .delta = 0.0, .shape = bezier};
    spline.model.ref.validate();
    std::printf("reference bezier Tset %.17g ordinates", own.Tset);
    for (double c : bezier) std::printf(" %.17g", c);
    std::printf("\n");
    print_gait(study::gait::run(spline));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "walk_own_knee: %s\n", e.what());
    return 1;
  }
  return 0;
}
