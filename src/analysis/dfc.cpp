#include "analysis/dfc.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace kneewalk::analysis::dfc {

std::string_view to_string(Feedback f) {
  switch (f) {
    case Feedback::Th1: return "th1";
    case Feedback::Dth1: return "dth1";
    case Feedback::Dth2: return "dth2";
  }
  return "unknown";
}

std::optional<Feedback> parse_feedback(std::string_view name) {
  if (name == "th1") return Feedback::Th1;
  if (name == "dth1") return Feedback::Dth1;
  if (name == "dth2") return Feedback::Dth2;
  return std::nullopt;
}

nlohmann::json to_json(const Control& c) {
  return {{"gain", c.gain}, {"state", std::string(to_string(c.state))}, {"max_change", c.max_change}};
}

namespace {

double raw_change(const Control& c, const Vec3& s, const Vec3& s_prev) {
  return c.gain * (s[c.index()] - s_prev[c.index()]);
}

sim::Walker with_amplitude(const sim::Walker& w, double Am) {
  ReferenceParams r = w.reference();
  r.Am = Am;
  return sim::Walker(w.params(), r, w.options());
}

Vec6 join(const Vec3& a, const Vec3& b) {
  Vec6 z;
  z << a, b;
  return z;
}

}  // namespace

double controlled_amplitude(double Am, const Control& c, const Vec3& s, const Vec3& s_prev) {
  return Am + std::clamp(raw_change(c, s, s_prev), -c.max_change, c.max_change);
}

ControlledStep controlled_step(const sim::Walker& w, const Control& c, const Vec3& s, const Vec3& s_prev) {
  ControlledStep out;
  out.amplitude = controlled_amplitude(w.reference().Am, c, s, s_prev);
  out.map = poincare_map(with_amplitude(w, out.amplitude), s);
  return out;
}

sim::StepResult ControlledStepper::step(const sim::JointState& start, double x_foot, double t0, sim::Sampler* sampler,
                                        sim::Ground ground) {
  const Vec3 s = sim::to_section(start);
  amplitude_ = controlled_amplitude(w_.reference().Am, c_, s, prev_.value_or(s));
  prev_ = s;
  return with_amplitude(w_, amplitude_).step(start, x_foot, t0, sampler, ground);
}

std::optional<Vec6> controlled_map(const sim::Walker& w, const Control& c, const Vec6& z) {
  const Vec3 s = z.head<3>(), s_prev = z.tail<3>();
  const ControlledStep st = controlled_step(w, c, s, s_prev);
  if (!st.map.next) return std::nullopt;
  return join(*st.map.next, s);
}

Mat6 augmented_jacobian(const Eigen::Matrix3d& Ps, const Vec3& PA, const Control& c) {
  Eigen::Matrix3d B = Eigen::Matrix3d::Zero();
  B.col(c.index()) = c.gain * PA;  // K P_A cᵀ
  Mat6 J = Mat6::Zero();
  J.topLeftCorner<3, 3>() = Ps + B;
  J.topRightCorner<3, 3>() = -B;
  J.bottomLeftCorner<3, 3>() = Eigen::Matrix3d::Identity();
  return J;
}

std::optional<MapValue<6>> controlled_map_with_jacobian(const sim::Walker& w, const Control& c, const Vec6& z) {
  return controlled_map_with_jacobian(w, w.options(), c, z);
}

std::optional<MapValue<6>> controlled_map_with_jacobian(const sim::Walker& w, const sim::SimOptions& opt,
                                                        const Control& c, const Vec6& z) {
  const Vec3 s = z.head<3>(), s_prev = z.tail<3>();
  const double Am = controlled_amplitude(w.reference().Am, c, s, s_prev);
  Control active = c;
  if (std::abs(raw_change(c, s, s_prev)) > c.max_change) active.gain = 0.0;  // saturated: A_m,k constant
  // ∂P/∂A_m only when the control acts: the step without parameter columns is cheaper.
  const bool acts = active.gain != 0.0;
  const MapSensitivity m = poincare_map_with_sensitivity(with_amplitude(w, Am), opt, s, acts);
  if (!m.map.next) return std::nullopt;
  const Eigen::Matrix3d Ps = m.d.next.leftCols<3>();
  const Vec3 PA = acts ? Vec3(m.d.next.col(3)) : Vec3::Zero();
  return MapValue<6>{join(*m.map.next, s), augmented_jacobian(Ps, PA, active)};
}

std::optional<Linearisation> linearise(const sim::Walker& w, const Vec3& x) {
  const MapSensitivity m = poincare_map_with_sensitivity(w, newton_options(w), x, true);
  if (!m.map.next) return std::nullopt;
  return Linearisation{m.d.next.leftCols<3>(), m.d.next.col(3)};
}

std::vector<std::complex<double>> controlled_multipliers(const Linearisation& l, const Control& c) {
  return multipliers_of<6>(augmented_jacobian(l.Ps, l.PA, c));
}

double controlled_radius(const Linearisation& l, const Control& c) { return std::abs(controlled_multipliers(l, c)[0]); }

std::vector<Interval> stabilising_gains(const Linearisation& l, Feedback state, double k_lo, double k_hi, int samples) {
  auto rho = [&](double K) { return controlled_radius(l, Control{.gain = K, .state = state}); };
  // The boundary between two scanned gains, by bisection on ρ − 1.
  auto edge = [&](double stable, double unstable) {
    while (std::abs(unstable - stable) > 1e-10) {
      const double mid = 0.5 * (stable + unstable);
      (rho(mid) < 1.0 ? stable : unstable) = mid;
    }
    return stable;
  };
  std::vector<Interval> out;
  const int n = std::max(samples, 2);
  bool inside = false;
  double prev_K = k_lo;
  for (int i = 0; i < n; ++i) {
    const double K = k_lo + (k_hi - k_lo) * i / (n - 1);
    const bool stable = rho(K) < 1.0;
    if (stable && !inside) out.push_back({i == 0 ? K : edge(K, prev_K), k_hi});
    if (!stable && inside) out.back().hi = edge(prev_K, K);
    inside = stable;
    prev_K = K;
  }
  return out;
}

ControlledWalk controlled_walk(const sim::Walker& w, const Control& c, const Vec3& s0, int steps) {
  ControlledWalk out;
  out.states.push_back(s0);
  Vec3 prev = s0;
  for (int k = 0; k < steps; ++k) {
    const Vec3 s = out.states.back();
    ControlledStep st = controlled_step(w, c, s, prev);
    out.amplitudes.push_back(st.amplitude);
    out.steps.push_back(st.map.step);
    if (!st.map.next) {
      out.outcome = st.map.step.outcome;
      break;
    }
    prev = s;
    out.states.push_back(*st.map.next);
  }
  return out;
}

FixedPoint<6> find_controlled_gait(const sim::Walker& w, const Control& c, const Vec3& guess,
                                   const NewtonOptions& opt) {
  const sim::SimOptions precise = newton_options(w);
  auto PJ = [&](const Vec6& z) { return controlled_map_with_jacobian(w, precise, c, z); };
  return newton_fixed_point_exact<6>(PJ, join(guess, guess), opt);
}

}  // namespace kneewalk::analysis::dfc
