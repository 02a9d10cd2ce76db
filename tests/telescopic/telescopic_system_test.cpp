// The telescopic walker as a hybrid system (sim/hybrid.hpp): its witnesses and heel-strike
// reset called directly at the states its steps report (paper/telescopic.toml's gait).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/telescopic_gait.hpp"
#include "compute/telescopic_config.hpp"
#include "study/telescopic.hpp"
#include "sim/telescopic_walker.hpp"

using namespace kneewalk;
using namespace kneewalk::sim;

namespace {

using System = TelescopicSystem;

TelescopicWalker walker() {
  return study::telescopic::walker(
      figures::telescopic_setup(figures::Spec::load(std::string(KNEEWALK_SOURCE_DIR) + "/paper/specs/fig04.toml")));
}
const Eigen::Vector3d kGuess{-0.0674, 0.4138, 0.3426};

TelescopicStep record(const TelescopicWalker& w, const TelescopicState& start, std::vector<TelescopicSample>& out) {
  TelescopicSampler s;
  s.dt = 1e-3;
  s.emit = [&](const TelescopicSample& x) { out.push_back(x); };
  return w.step(start, 0.0, 0.0, &s);
}

System::State state_of(const TelescopicState& s) { return {s.th[0], s.th[1], s.dth[0], s.dth[1], 0.0, 0.0}; }

}  // namespace

TEST(TelescopicSystem, TouchdownWitnessVanishesAtTheReportedStrikeAndIsPositiveBefore) {
  const TelescopicWalker w = walker();
  const System sys = w.system();
  const auto fp = analysis::find_telescopic_gait(w, kGuess);
  ASSERT_TRUE(fp.converged);
  std::vector<TelescopicSample> samples;
  const TelescopicStep r = record(w, telescopic_from_section(fp.x), samples);
  ASSERT_EQ(r.outcome, Outcome::Walked);
  EXPECT_EQ(sys.initial_state(r.before_impact), state_of(r.before_impact));
  EXPECT_NEAR(sys.witnesses(r.duration, state_of(r.before_impact))[System::kTouchdown], 0.0, 1e-12);
  // Declared Down: positive over the swing's second half, up to the strike.
  int seen = 0;
  for (const TelescopicSample& smp : samples) {
    if (smp.t < 0.5 * r.duration || smp.t >= r.duration) continue;
    EXPECT_GT(sys.witnesses(smp.t, state_of(smp.state))[System::kTouchdown], 0.0) << smp.t;
    ++seen;
  }
  EXPECT_GT(seen, 50);
}

TEST(TelescopicSystem, DipWitnessIsTheSwingFootsVerticalVelocity) {
  // Independent of the witness's closed form: the clearance's time derivative along the sampled
  // motion, by central differences.
  const TelescopicWalker w = walker();
  const System sys = w.system();
  std::vector<TelescopicSample> s;
  record(w, telescopic_from_section(kGuess), s);
  ASSERT_GT(s.size(), 100u);
  for (std::size_t k = 1; k + 1 < s.size(); k += 37) {
    const double rate = (s[k + 1].clearance - s[k - 1].clearance) / (s[k + 1].t - s[k - 1].t);
    // The difference quotient's own error, h² z‴ / 6, is ~1e-5 at h = 1 ms.
    EXPECT_NEAR(sys.witnesses(s[k].t, state_of(s[k].state))[System::kDip], rate, 1e-4) << s[k].t;
  }
}

TEST(TelescopicSystem, HeelStrikeResetInvariantsAtTheReportedState) {
  const TelescopicWalker w = walker();
  const TelescopicParams& p = w.params();
  const System sys = w.system();
  for (const Eigen::Vector3d& s : {kGuess, Eigen::Vector3d{-0.09, 0.5, 0.3}}) {
    const TelescopicStep r = w.step(telescopic_from_section(s), 0.4);
    ASSERT_EQ(r.outcome, Outcome::Walked);
    const TelescopicHeelStrike hs = sys.heel_strike(r.before_impact, 0.4);
    EXPECT_EQ(hs.th, r.next.th);  // the step applied this very reset
    EXPECT_EQ(hs.dth, r.next.dth);
    // The striking foot comes to rest, the new stance foot is where it struck.
    const Vec2d hip_v{hs.dq_plus[0], hs.dq_plus[1]};
    const Vec2d foot_v = hip_v - p.l * hs.dq_plus[3] * Vec2d{std::cos(hs.q[3]), -std::sin(hs.q[3])};
    EXPECT_LT(foot_v.norm(), 1e-12);
    EXPECT_NEAR(hs.x_foot, telescopic_kinematics(p, r.before_impact.th, p.b1, 0.4).swing_foot.x, 1e-12);
    // Momentum about the new contact is kept; kinetic energy is lost, never gained.
    const Vec2 contact{hs.x_foot, 0.0};
    const double h0 = telescopic_angular_momentum(p, hs.q, hs.dq_minus, contact);
    EXPECT_NEAR(telescopic_angular_momentum(p, hs.q, hs.dq_plus, contact), h0, 1e-12 * std::abs(h0));
    EXPECT_GT(r.impact_loss, 0.0);
    // The old stance leg leaves the ground without an impulse at its foot: its massless rod
    // pushes its mass only along the leg, so the mass's velocity across the leg is kept.
    const Vec2d across{std::cos(hs.q[2]), -std::sin(hs.q[2])};
    auto mass_velocity = [&](const Vec4d& dq) -> Vec2d {  // a value, not an Eigen expression of temporaries
      return Vec2d{dq[0], dq[1]} - p.b1 * dq[2] * across;
    };
    EXPECT_NEAR(mass_velocity(hs.dq_plus).dot(across), mass_velocity(hs.dq_minus).dot(across), 1e-12);
    EXPECT_GT(std::abs(hs.dq_plus[2] - hs.dq_minus[2]), 1e-3);  // while its own rate does jump
    // Energy bookkeeping across the step: the work done is what the flow gained.
    EXPECT_NEAR(r.energy_before_impact - r.energy_start, r.pumping_work, 1e-8);
  }
}
