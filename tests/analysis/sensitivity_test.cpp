// Exact derivatives of the hybrid map (variational equations, knee lock, heel-strike saltation)
// against finite differences that share none of their code: differences of whole maps, of whole
// Newton solves, and of a heel strike integrated through by hand.
#include <gtest/gtest.h>

#include <cstdio>

#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>

#include "analysis/gait.hpp"

using namespace kneewalk;
using namespace kneewalk::analysis;

namespace {

sim::SimOptions precise(double tol = kNewtonTolerance, bool work = false) {
  sim::SimOptions o;
  o.tol.abs = o.tol.rel = tol;
  o.measure_work = work;
  return o;
}

GaitFixedPoint gait(const BipedParams& p, const ReferenceParams& ref, const Vec3& guess) {
  return find_gait(sim::Walker(p, ref), guess);
}

const GaitFixedPoint& nominal() {
  static const GaitFixedPoint g = gait(BipedParams{}, ReferenceParams{}, paper_fixed_point());
  return g;
}

Eigen::Matrix3d exact_jacobian(const sim::Walker& w, const Vec3& x) {
  const MapSensitivity m = poincare_map_with_sensitivity(w, x, false);
  EXPECT_TRUE(m.map.next) << sim::to_string(m.map.step.outcome);
  return m.d.next;
}

// Points where the map is evaluated: the paper's gait, states off it, and other gaits (other
// A_m, δ, foot radius) that no test or figure was tuned on.
struct Case {
  const char* name;
  BipedParams p;
  ReferenceParams ref;
  Vec3 x;
};
std::vector<Case> cases() {
  std::vector<Case> c;
  c.push_back({"paper gait", {}, {}, nominal().fp.x});
  c.push_back({"off the gait", {}, {}, nominal().fp.x + Vec3(0.01, -0.03, 0.05)});
  ReferenceParams r1;
  r1.Am = 1.0;
  r1.delta = 0.15;
  c.push_back({"Am 1.0, delta 0.15", {}, r1, nominal().fp.x + Vec3(-0.005, 0.02, -0.02)});
  BipedParams p2;
  p2.R = 0.45;
  ReferenceParams r2;
  r2.Tset = 0.75;
  c.push_back({"R 0.45, Tset 0.75", p2, r2, nominal().fp.x});
  return c;
}

}  // namespace

TEST(Sensitivity, ExactJacobianMatchesRichardsonDifferences) {
  // Richardson-extrapolated central differences at h = 4e-4: truncation O(h⁴) ~ 1e-13, and the
  // map's integration noise (~1e-12 at tolerance 1e-12) enters as ~1e-12/h ~ 3e-9.
  for (const Case& c : cases()) {
    const sim::Walker w(c.p, c.ref, precise());
    auto P = [&](const Vec3& x) { return poincare_map(w, x).next; };
    const auto fd = jacobian<3>(P, c.x, 4e-4);
    ASSERT_TRUE(fd) << c.name;
    const Eigen::Matrix3d J = exact_jacobian(w, c.x);
    const double diff = (J - *fd).cwiseAbs().maxCoeff();
    EXPECT_LT(diff, 1e-7) << c.name << "\nexact\n" << J << "\nfd\n" << *fd;
    std::printf("[ measured ] %s: max |J - J_fd| = %.2e\n", c.name, diff);
    EXPECT_GT(J.cwiseAbs().maxCoeff(), 0.1) << c.name;  // not a trivially small matrix
  }
}

TEST(Sensitivity, ParameterColumnsMatchDifferencesOfTheMap) {
  // ∂P/∂(A_m, T_set, δ) at fixed s, and ∂T, ∂(step length), ∂W along all six columns, against
  // Richardson differences of maps at tolerance 1e-13: at h = 1e-3 truncation (~h⁴) and noise
  // (~1e-13/h) stay below 1e-8 for P, T and the step length. The knee work W integrates |u ḟ|,
  // whose kinks make W's own integration error (~1e-10) jump with the step sequence, so its
  // differences are taken at h = 2e-3 and held to 1e-6 relative.
  const Vec3 x = nominal().fp.x;
  const ReferenceParams ref;
  const sim::Walker w(BipedParams{}, ref, precise(kNewtonTolerance, true));
  sim::StepSensitivity d;
  const sim::StepResult r = w.step_with_sensitivity(x, true, d);
  ASSERT_EQ(r.outcome, sim::Outcome::Walked);
  ASSERT_EQ(d.next.cols(), 6);
  auto values = [&](int col, double h) {
    Vec3 s = x;
    ReferenceParams q = ref;
    if (col < 3) s[col] += h;
    if (col == 3) q.Am += h;
    if (col == 4) q.Tset += h;
    if (col == 5) q.delta += h;
    const sim::StepResult st = sim::Walker(BipedParams{}, q, precise(1e-13, true)).step(sim::from_section(s));
    EXPECT_EQ(st.outcome, sim::Outcome::Walked);
    Eigen::Matrix<double, 6, 1> v;
    v << sim::to_section(st.next), st.duration, st.hip_advance, st.knee_work;
    return v;
  };
  auto richardson = [&](int col, double h) -> Eigen::Matrix<double, 6, 1> {
    const Eigen::Matrix<double, 6, 1> d1 = (values(col, h) - values(col, -h)) / (2 * h);
    const Eigen::Matrix<double, 6, 1> d2 = (values(col, h / 2) - values(col, -h / 2)) / h;
    return (4 * d2 - d1) / 3;
  };
  double worst = 0.0, worst_work = 0.0;
  for (int col = 0; col < 6; ++col) {
    Eigen::Matrix<double, 5, 1> exact;
    exact << d.next.col(col), d.duration[col], d.hip_advance[col];
    const Eigen::Matrix<double, 5, 1> fd = richardson(col, 1e-3).head<5>();
    const double diff = (exact - fd).cwiseAbs().maxCoeff();
    EXPECT_LT(diff, 1e-8) << "column " << col << "\nexact " << exact.transpose() << "\nfd    " << fd.transpose();
    const double work_fd = richardson(col, 2e-3)[5];
    const double work_diff = std::abs(d.knee_work[col] - work_fd) / std::max(1.0, std::abs(work_fd));
    EXPECT_LT(work_diff, 1e-6) << "column " << col << ": dW " << d.knee_work[col] << " vs " << work_fd;
    worst = std::max(worst, diff);
    worst_work = std::max(worst_work, work_diff);
  }
  std::printf("[ measured ] max |exact - fd|: P, T, step length %.2e; W (relative) %.2e\n", worst, worst_work);
}

TEST(Sensitivity, MultipliersAgreeBetweenTolerances) {
  // The exact Jacobian's error follows the integration tolerance, not a difference step.
  std::vector<std::complex<double>> mu[2];
  const double tols[2] = {1e-10, 1e-12};
  for (int k = 0; k < 2; ++k) {
    const sim::Walker w(BipedParams{}, ReferenceParams{}, precise(tols[k]));
    auto PJ = [&](const Vec3& x) -> std::optional<MapValue<3>> {
      const MapSensitivity m = poincare_map_with_sensitivity(w, x, false);
      if (!m.map.next) return std::nullopt;
      return MapValue<3>{*m.map.next, m.d.next};
    };
    NewtonOptions opt;
    opt.tolerance = 10 * tols[k];
    const FixedPoint<3> fp = newton_fixed_point_exact<3>(PJ, paper_fixed_point(), opt);
    ASSERT_TRUE(fp.converged);
    mu[k] = fp.multipliers;
  }
  ASSERT_EQ(mu[0].size(), 3u);
  double worst = 0.0;
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(mu[0][i] - mu[1][i]), 1e-9) << i << ": " << mu[0][i] << " vs " << mu[1][i];
    worst = std::max(worst, std::abs(mu[0][i] - mu[1][i]));
  }
  std::printf("[ measured ] max |mu(1e-10) - mu(1e-12)| = %.2e\n", worst);
}

TEST(Sensitivity, NewtonOnTheExactJacobianConvergesQuadratically) {
  const auto& g = nominal();
  ASSERT_TRUE(g.fp.converged);
  EXPECT_LE(g.fp.iterations, 5);  // from the printed 4-digit point: 1e-4 → 1e-8 → 1e-16
  const double rho = g.fp.spectral_radius();
  EXPECT_GT(rho, 0.8);
  EXPECT_LT(rho, 1.0);
}

TEST(Sensitivity, FixedPointSensitivitiesMatchDifferencesOfNewtonSolves) {
  const auto& g = nominal();
  const sim::Walker w(BipedParams{}, ReferenceParams{});
  const auto s = gait_sensitivities(w, g);
  ASSERT_TRUE(s);
  // Each probe is a converged fixed point (residual < 1e-11, so its error is ≲ 1e-11/(1 − ρ) ≈
  // 1e-10); Richardson differences at h = 2e-3 then carry ~1e-10/h ≈ 5e-8 of noise.
  auto descriptors = [&](const ReferenceParams& ref) {
    const GaitFixedPoint q = gait(BipedParams{}, ref, g.fp.x);
    EXPECT_TRUE(q.fp.converged);
    const GaitDescriptors d = describe(BipedParams{}, q.step);
    Eigen::Matrix<double, 8, 1> v;
    v << q.fp.x, d.step_period, d.step_length, d.speed, d.specific_resistance, d.clearance;
    return v;
  };
  for (int col = 0; col < 3; ++col) {
    const double h = 2e-3;
    Eigen::Matrix<double, 8, 1> dk[2];
    for (int k = 0; k < 2; ++k) {
      const double hk = k == 0 ? h : h / 2;
      ReferenceParams plus, minus;
      double* pp[3] = {&plus.Am, &plus.Tset, &plus.delta};
      double* pm[3] = {&minus.Am, &minus.Tset, &minus.delta};
      *pp[col] += hk;
      *pm[col] -= hk;
      dk[k] = (descriptors(plus) - descriptors(minus)) / (2 * hk);
    }
    const Eigen::Matrix<double, 8, 1> fd = (4 * dk[1] - dk[0]) / 3;
    Eigen::Matrix<double, 8, 1> exact;
    exact << s->fixed_point.col(col), s->step_period[col], s->step_length[col], s->speed[col],
        s->specific_resistance[col], s->clearance[col];
    EXPECT_LT((exact - fd).cwiseAbs().maxCoeff(), 1e-6)
        << "parameter " << col << "\nexact " << exact.transpose() << "\nfd    " << fd.transpose();
    std::printf("[ measured ] parameter %d: max |exact - fd| = %.2e\n", col, (exact - fd).cwiseAbs().maxCoeff());
    EXPECT_GT(exact.cwiseAbs().maxCoeff(), 1e-2) << "parameter " << col;  // the gait does move
  }
}

namespace {

// The heel strike integrated through by hand: a reduced state z taken at the nominal strike time
// τ flows with the pre-impact dynamics to the surface (forward or backward by σ), strikes, and
// flows with the post-impact dynamics back to τ. Each leg is one RK4 step of length |σ| ~ |z − x⁻|,
// so its error (~σ⁵) is far below the differences' resolution.
struct JumpThrough {
  const sim::Walker& w;
  double tau;
  using S4 = std::array<double, 4>;
  S4 flow(const S4& x, double t) const {
    const KneeReference f = knee_reference(w.reference(), t);
    const ConstrainedMotion m = constrained_motion(w.model(), x[0], x[1], x[2], x[3], f);
    return {x[2], x[3], m.ddth1, m.ddth2};
  }
  S4 rk4(const S4& x, double t, double h) const {
    S4 out;
    boost::numeric::odeint::runge_kutta4<S4> rk;
    rk.do_step([&](const S4& y, S4& dy, double tt) { dy = flow(y, tt); }, x, t, out, h);
    return out;
  }
  double g(const S4& x) const { return clearance(w.model(), full_angles(x[0], x[1], 0.0)); }
  S4 operator()(const S4& z) const {
    // Secant on σ for g(RK4(z, σ)) = 0, starting from the linear guess.
    const S4 dz = flow(z, tau);
    const double gdot = clearance_rate(w.model(), full_angles(z[0], z[1], 0.0), {dz[0], dz[1], dz[1]});
    double s0 = 0.0, g0 = g(z), s1 = -g0 / gdot, g1 = g(rk4(z, tau, s1));
    for (int it = 0; it < 50 && g1 != g0; ++it) {
      const double s2 = s1 - g1 * (s1 - s0) / (g1 - g0);
      s0 = s1;
      g0 = g1;
      s1 = s2;
      g1 = g(rk4(z, tau, s1));
    }
    const S4 at = rk4(z, tau, s1);
    const HeelStrike hs = heel_strike(w.model(), full_angles(at[0], at[1], 0.0), {at[2], at[3], at[3]}, 0.0);
    const S4 post{hs.th[0], hs.th[1], hs.dth[0], hs.dth[1]};
    return rk4(post, 0.0, -s1);  // the next step's time 0 is the strike
  }
};

}  // namespace

TEST(Sensitivity, SaltationMatrixMatchesAJumpIntegratedThrough) {
  const auto& g = nominal();
  const sim::Walker w(BipedParams{}, ReferenceParams{}, precise());
  sim::StepSensitivity d;
  const sim::StepResult r = w.step_with_sensitivity(g.fp.x, false, d);
  ASSERT_EQ(r.outcome, sim::Outcome::Walked);
  const JumpThrough jump{w, r.duration};
  const JumpThrough::S4 x{r.before_impact.th[0], r.before_impact.th[1], r.before_impact.dth[0], r.before_impact.dth[1]};
  // Central differences at h = 1e-5, Richardson-extrapolated: truncation ~h⁴, rounding ~1e-16/h.
  Eigen::Matrix4d fd;
  for (int j = 0; j < 4; ++j) {
    Eigen::Vector4d dk[2];
    for (int k = 0; k < 2; ++k) {
      const double h = k == 0 ? 1e-5 : 5e-6;
      JumpThrough::S4 xp = x, xm = x;
      xp[j] += h;
      xm[j] -= h;
      const auto fp = jump(xp), fm = jump(xm);
      for (int i = 0; i < 4; ++i) dk[k][i] = (fp[i] - fm[i]) / (2 * h);
    }
    fd.col(j) = (4 * dk[1] - dk[0]) / 3;
  }
  const Eigen::Matrix4d& S = d.saltation;
  EXPECT_LT((S - fd).cwiseAbs().maxCoeff(), 1e-8) << "saltation\n" << S << "\nfd\n" << fd;
  std::printf("[ measured ] max |S - S_fd| = %.2e, det %.12f vs %.12f\n", (S - fd).cwiseAbs().maxCoeff(),
              S.determinant(), fd.determinant());
  EXPECT_NEAR(S.determinant(), fd.determinant(), 1e-8 * std::abs(fd.determinant()));
  // Its eigenstructure, as the jump's.
  Eigen::EigenSolver<Eigen::Matrix4d> es(S), ef(fd);
  auto sorted = [](Eigen::Vector4cd v) {
    std::vector<std::complex<double>> out(v.data(), v.data() + 4);
    std::sort(out.begin(), out.end(), [](auto a, auto b) { return std::abs(a) > std::abs(b); });
    return out;
  };
  const auto ls = sorted(es.eigenvalues()), lf = sorted(ef.eigenvalues());
  for (int i = 0; i < 4; ++i) EXPECT_LT(std::abs(ls[i] - lf[i]), 1e-7) << i << ": " << ls[i] << " vs " << lf[i];
  // And differs from the impact map's own Jacobian: the event-time term matters.
  EXPECT_GT((S - d.impact_jacobian).cwiseAbs().maxCoeff(), 1e-2);
}

TEST(Sensitivity, KneeLockJacobianIsTheIdentity) {
  // At T_set the knee-lock map (eq. 18) acts on θ̇ = (θ̇1, θ̇2, θ̇2 + ḟ) with ḟ(T_set) = 0: its
  // derivative with respect to the reduced state (θ1, θ2, θ̇1, θ̇2), by differences, is I.
  const KneedBiped model{BipedParams{}};
  const Eigen::Vector4d x(-0.1, 0.3, 1.0, -0.5);
  auto lock = [&](const Eigen::Vector4d& z) {
    const Vec3 th = full_angles(z[0], z[1], 0.0), dth{z[2], z[3], z[3]};
    const Vec3 v = knee_impact(model, th, dth);
    return Eigen::Vector4d(z[0], z[1], v[0], v[1]);
  };
  Eigen::Matrix4d J;
  for (int j = 0; j < 4; ++j) {
    const double h = 1e-6;
    Eigen::Vector4d e = Eigen::Vector4d::Zero();
    e[j] = h;
    J.col(j) = (lock(x + e) - lock(x - e)) / (2 * h);
  }
  EXPECT_LT((J - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff(), 1e-9) << J;
}
