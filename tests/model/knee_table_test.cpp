// The sampled knee flexion: the periodic spline through the samples, its exact derivatives, and
// the validation that names the sample at fault.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "model/kneed_biped.hpp"
#include "model/knee_table.hpp"

namespace kneewalk {
namespace {

struct Samples {
  std::vector<double> t, f;
};
// Eq. (4) of the paper's reference at n equally spaced times over [0, T_set].
Samples eq4_samples(int n, const ReferenceParams& ref = {}) {
  Samples s{std::vector<double>(n), std::vector<double>(n)};
  for (int i = 0; i < n; ++i) {
    s.t[i] = ref.Tset * i / (n - 1);
    s.f[i] = i == n - 1 ? 0.0 : knee_reference(ref, s.t[i]).f;
  }
  s.t.back() = ref.Tset;
  return s;
}

ReferenceParams with_table(const Samples& s) {
  ReferenceParams r;
  r.delta = 0.0;
  r.Tset = s.t.back();
  r.table = std::make_shared<const KneeTable>(s.t, s.f);
  return r;
}

TEST(KneeTable, InterpolatesItsSamplesExactly) {
  const Samples s = eq4_samples(41);
  const ReferenceParams r = with_table(s);
  for (std::size_t i = 0; i < s.t.size(); ++i) EXPECT_NEAR(knee_reference(r, s.t[i]).f, s.f[i], 1e-15) << i;
}

// The textbook bound of cubic-spline interpolation, |s − f| ≤ (5/384) h⁴ max|f⁗|, with eq. (4)'s
// max|f⁗| ≤ 21 A_m w⁴ (sin³φ = (3 sin φ − sin 3φ)/4, so |d⁴ sin³φ/dφ⁴| ≤ (3 + 81)/4).
TEST(KneeTable, ReproducesEq4WithinTheSplineBound) {
  const ReferenceParams eq4;
  const double w = std::numbers::pi / (eq4.Tset - eq4.delta);
  for (int n : {41, 81, 161}) {
    const ReferenceParams r = with_table(eq4_samples(n));
    const double h = eq4.Tset / (n - 1);
    const double bound = 5.0 / 384.0 * std::pow(h, 4) * 21.0 * eq4.Am * std::pow(w, 4);
    double worst = 0.0;
    for (int k = 0; k <= 20000; ++k) {
      const double t = eq4.Tset * k / 20000.0;
      worst = std::max(worst, std::abs(knee_reference(r, t).f - knee_reference(eq4, t).f));
    }
    EXPECT_LE(worst, bound) << n << " samples";
  }
}

// ḟ and f̈ are the spline's own derivatives: central differences of f and ḟ agree with them.
TEST(KneeTable, DerivativesAreTheSplines) {
  const ReferenceParams r = with_table(eq4_samples(41));
  const double e = 1e-6;
  for (double t : {0.05, 0.213, 0.4, 0.61, 0.79}) {
    const KneeReference at = knee_reference(r, t);
    EXPECT_NEAR(at.df, (knee_reference(r, t + e).f - knee_reference(r, t - e).f) / (2 * e), 1e-7) << t;
    EXPECT_NEAR(at.ddf, (knee_reference(r, t + e).df - knee_reference(r, t - e).df) / (2 * e), 1e-5) << t;
  }
}

// Periodic: value, slope and curvature meet across T_set; the knee is straight outside [0, T_set].
TEST(KneeTable, IsPeriodicAtTset) {
  const ReferenceParams r = with_table(eq4_samples(41));
  const KneeTable& k = *r.table;
  double f0, fs0, fss0, f1, fs1, fss1;
  k.at(0, 0.0, f0, fs0, fss0);
  k.at(k.knots().size() - 2, 1.0, f1, fs1, fss1);
  EXPECT_EQ(f0, 0.0);
  EXPECT_NEAR(f1, 0.0, 1e-15);
  EXPECT_NEAR(fs0, fs1, 1e-12);
  EXPECT_NEAR(fss0, fss1, 1e-9);
  EXPECT_EQ(knee_reference(r, r.Tset + 1e-9).f, 0.0);
  EXPECT_LE(std::abs(k.end_slope()), KneeTable::kMaxEndSlope);
}

std::string rejection(const Samples& s) {
  try {
    KneeTable k(s.t, s.f);
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

TEST(KneeTable, RejectionsNameTheSample) {
  Samples s = eq4_samples(41);
  Samples bad = s;
  bad.f[7] = 4.0;
  EXPECT_NE(rejection(bad).find("sample 7 (t = 0.14)"), std::string::npos) << rejection(bad);
  bad = s;
  bad.t[12] = bad.t[11];
  EXPECT_NE(rejection(bad).find("sample 12"), std::string::npos) << rejection(bad);
  bad = s;
  bad.f[0] = 0.1;
  EXPECT_NE(rejection(bad).find("sample 0 (t = 0): the knee starts the step locked"), std::string::npos);
  bad = s;
  bad.f.back() = 0.2;
  EXPECT_NE(rejection(bad).find("sample 40 (t = 0.8): the knee locks at T_set"), std::string::npos);
  bad = s;
  bad.t[0] = 0.01;
  EXPECT_NE(rejection(bad).find("sample 0 (t = 0.01)"), std::string::npos);
  bad = s;
  bad.f[20] = NAN;
  EXPECT_NE(rejection(bad).find("sample 20"), std::string::npos);
  bad = {{0.0, 0.1, 0.2}, {0.0, 0.5, 0.0}};
  EXPECT_NE(rejection(bad).find("3 samples"), std::string::npos) << rejection(bad);
  bad = {{0.0, 0.1, 0.2}, {0.0, 0.5}};
  EXPECT_NE(rejection(bad).find("3 times but 2 angles"), std::string::npos);
  // A flexion that leaves the lock steeply: the spline arrives at T_set with a slope.
  bad = {{0.0, 0.1, 0.2, 0.3, 0.4}, {0.0, 1.0, 0.5, 0.2, 0.0}};
  EXPECT_NE(rejection(bad).find("slope"), std::string::npos) << rejection(bad);
  // Samples inside the knee's range whose spline overshoots it between them.
  Samples spike = eq4_samples(41);
  for (double& f : spike.f) f *= 3.1 / 1.2;
  spike.f[20] = 3.14;
  EXPECT_NE(rejection(spike).find("between them"), std::string::npos) << rejection(spike);
}

TEST(KneeTable, ReferenceMustAgreeWithTheTable) {
  ReferenceParams r = with_table(eq4_samples(41));
  EXPECT_NO_THROW(r.validate());
  r.Tset = 0.7;
  EXPECT_THROW(r.validate(), ParameterError);
  r.Tset = 0.8;
  r.delta = 0.1;
  EXPECT_THROW(r.validate(), ParameterError);
  r.delta = 0.0;
  r.shape = {0.5};
  EXPECT_THROW(r.validate(), ParameterError);
}

}  // namespace
}  // namespace kneewalk
