#include "analysis/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "analysis/gait.hpp"
#include "analysis/parallel.hpp"

namespace kneewalk::analysis {

Vec4 post_impact_state(const sim::JointState& j) { return {j.th[0], j.th[1], j.dth[0], j.dth[1]}; }

sim::JointState joint_from_post_impact(const Vec4& x) { return {{x[0], x[1], x[1]}, {x[2], x[3], x[3]}}; }

Vec4 section_to_post_impact(const Vec3& s) { return {s[0], -s[0], s[1], s[2]}; }

Indicators indicators(const sim::StepResult& s) { return {s.duration, s.hip_advance, s.hip_advance / s.duration}; }

TerrainStep terrain_map(const sim::Walker& w, const Vec4& x, double h, double behind) {
  return terrain_map(w, w.options(), x, h, behind);
}

TerrainStep terrain_map(const sim::Walker& w, const sim::SimOptions& opt, const Vec4& x, double h, double behind) {
  TerrainStep out;
  out.step = w.step(opt, joint_from_post_impact(x), 0.0, 0.0, nullptr, sim::Ground{behind, h});
  if (out.step.outcome == sim::Outcome::Walked) out.next = post_impact_state(out.step.next);
  return out;
}

namespace {

// Where the swing foot stands at a post-impact state: the ground behind the stance foot.
double ground_behind(const sim::Walker& w, const Vec4& x) { return clearance(w.model(), joint_from_post_impact(x).th); }

}  // namespace

std::optional<TerrainLinearisation> linearise_terrain_map(const sim::Walker& w, const Vec3& fixed_point, double eps) {
  const sim::SimOptions precise = newton_options(w);  // differences must resolve 1e-6 perturbations
  TerrainLinearisation lin;
  lin.x_star = section_to_post_impact(fixed_point);
  const TerrainStep s0 = terrain_map(w, precise, lin.x_star, 0.0, 0.0);
  if (!s0.next) return std::nullopt;
  lin.y_star = indicators(s0.step);
  // Central differences along the four state directions and h.
  Eigen::Matrix<double, 4, 5> dx;
  Eigen::Matrix<double, kIndicators, 5> dy;
  for (int j = 0; j < 5; ++j) {
    TerrainStep plus, minus;
    if (j < 4) {
      Vec4 e = Vec4::Zero();
      e[j] = eps;
      plus = terrain_map(w, precise, lin.x_star + e, 0.0, ground_behind(w, lin.x_star + e));
      minus = terrain_map(w, precise, lin.x_star - e, 0.0, ground_behind(w, lin.x_star - e));
    } else {
      plus = terrain_map(w, precise, lin.x_star, eps, 0.0);
      minus = terrain_map(w, precise, lin.x_star, -eps, 0.0);
    }
    if (!plus.next || !minus.next) return std::nullopt;
    dx.col(j) = (*plus.next - *minus.next) / (2.0 * eps);
    dy.col(j) = (indicators(plus.step) - indicators(minus.step)) / (2.0 * eps);
  }
  lin.A = dx.leftCols<4>();
  lin.C = dy.leftCols<4>();
  const BipedParams& p = w.params();
  Vec4 E = Vec4::Zero();  // the hip-velocity kick's direction in x
  E[2] = 1.0 / (p.R + (p.l - p.R) * std::cos(lin.x_star[0]));
  lin.B.col(0) = dx.col(4);
  lin.B.col(1) = lin.A * E;
  lin.D.col(0) = dy.col(4);
  lin.D.col(1) = lin.C * E;
  return lin;
}

Mat4 stationary_state_covariance(const TerrainLinearisation& lin, int channel) {
  // Doubling: X = Σ_k A^k B Bᵀ (A^k)ᵀ summed 2^j terms at a time.
  Mat4 X = lin.B.col(channel) * lin.B.col(channel).transpose();
  Mat4 A = lin.A;
  for (int j = 0; j < 60; ++j) {
    const Mat4 next = X + A * X * A.transpose();
    A = A * A;
    const bool done = (next - X).norm() <= 1e-15 * next.norm();
    X = next;
    if (done) break;
  }
  return X;
}

GaitSensitivityNorm gait_sensitivity_norm(const TerrainLinearisation& lin) {
  GaitSensitivityNorm g;
  for (int c = 0; c < kChannels; ++c) {
    const Mat4 X = stationary_state_covariance(lin, c);
    const Eigen::Matrix3d Y = lin.C * X * lin.C.transpose() + lin.D.col(c) * lin.D.col(c).transpose();
    g.gain.col(c) = Y.diagonal().cwiseSqrt();
    g.norm[c] = std::sqrt(Y.trace());
  }
  return g;
}

namespace {

std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// N(0, σ²) draws by Box–Muller on 53-bit uniforms: the same numbers on every platform (unlike
// std::normal_distribution, whose algorithm the standard leaves open).
class TerrainSource {
 public:
  TerrainSource(std::uint64_t seed, std::uint64_t walk, double sigma)
      : gen_(splitmix64(seed ^ splitmix64(walk))), sigma_(sigma) {}
  double next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = (double(gen_() >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
    const double u2 = double(gen_() >> 11) * 0x1.0p-53;
    const double r = sigma_ * std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * std::numbers::pi * u2);
    has_spare_ = true;
    return r * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::mt19937_64 gen_;
  double sigma_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace

std::vector<double> terrain_heights(std::uint64_t seed, std::uint64_t walk, int steps, double sigma) {
  TerrainSource src(seed, walk, sigma);
  std::vector<double> h(static_cast<std::size_t>(std::max(steps, 0)));
  for (double& v : h) v = src.next();
  return h;
}

TerrainWalk indicator_walk(const sim::Walker& w, const Vec4& x0, const std::vector<double>& heights) {
  TerrainWalk out;
  Vec4 x = x0;
  double behind = 0.0;
  for (const double h : heights) {
    const TerrainStep s = terrain_map(w, x, h, behind);
    if (!s.next) {
      out.outcome = s.step.outcome;
      break;
    }
    out.y.push_back(indicators(s.step));
    x = *s.next;
    behind = -h;
  }
  return out;
}

std::vector<Indicators> walk_linearised(const TerrainLinearisation& lin, const std::vector<double>& heights) {
  std::vector<Indicators> y;
  y.reserve(heights.size());
  Vec4 dx = Vec4::Zero();
  for (const double h : heights) {
    y.push_back(lin.y_star + lin.C * dx + lin.D.col(0) * h);
    dx = lin.A * dx + lin.B.col(0) * h;
  }
  return y;
}

Indicators sample_variance(const std::vector<Indicators>& y) {
  Indicators mean = Indicators::Zero(), var = Indicators::Zero();
  if (y.size() < 2) return var;
  for (const Indicators& v : y) mean += v;
  mean /= double(y.size());
  for (const Indicators& v : y) var += (v - mean).cwiseAbs2();
  return var / double(y.size() - 1);
}

FirstPassage first_passage(const sim::Walker& w, const Vec4& x0, std::uint64_t seed, std::uint64_t walk, double sigma,
                           int cap) {
  TerrainSource src(seed, walk, sigma);
  FirstPassage fp;
  Vec4 x = x0;
  double behind = 0.0;
  for (; fp.steps < cap; ++fp.steps) {
    const double h = src.next();
    const TerrainStep s = terrain_map(w, x, h, behind);
    if (!s.next) {
      fp.fell = true;
      return fp;
    }
    x = *s.next;
    behind = -h;
  }
  return fp;
}

MfptEstimate estimate_mfpt(const std::vector<FirstPassage>& walks) {
  MfptEstimate e;
  e.walks = walks.size();
  for (const FirstPassage& f : walks) {
    e.steps += f.steps + (f.fell ? 1 : 0);  // attempted steps, the failing one included
    if (f.fell)
      ++e.falls;
    else
      ++e.capped;
  }
  const double inf = std::numeric_limits<double>::infinity();
  if (e.falls == 0) {
    e.mfpt = e.lo = e.steps;
    e.hi = inf;
    return e;
  }
  const double F = double(e.falls);
  e.mfpt = e.steps / F;
  e.lo = e.steps / (F + 1.96 * std::sqrt(F));
  e.hi = e.falls >= 10 ? e.steps / (F - 1.96 * std::sqrt(F)) : inf;
  return e;
}

namespace {

// Standard normal CDF and quantile (Acklam's rational approximation polished by one Newton step).
double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }
double normal_quantile(double p) {
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  double x;
  if (p < 0.02425) {
    const double q = std::sqrt(-2 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else if (p > 1 - 0.02425) {
    const double q = std::sqrt(-2 * std::log(1 - p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  } else {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
  }
  const double e = normal_cdf(x) - p;
  return x - e * std::sqrt(2 * std::numbers::pi) * std::exp(x * x / 2);
}

// The failure boundary in h from a node: the last height (in units of σ, searched up to `limit`)
// on the side `dir` that still walks, by bisection (the failing heights lie beyond it).
double walking_limit(const sim::Walker& w, const Vec4& x, double behind, double sigma, int dir, double limit) {
  auto walks = [&](double z) { return terrain_map(w, x, dir * z * sigma, behind).next.has_value(); };
  if (walks(limit)) return limit;
  double lo = 0.0, hi = limit;
  for (int i = 0; i < 14; ++i) {  // to 2^-14 of the range: ~5e-4 σ
    const double mid = 0.5 * (lo + hi);
    (walks(mid) ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

namespace {

// Gauss–Legendre nodes and weights on [−1, 1] (Newton on P_n from Chebyshev guesses).
void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& wt) {
  x.assign(static_cast<std::size_t>(n), 0.0);
  wt.assign(static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5)), dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-15) break;
    }
    x[static_cast<std::size_t>(i)] = z;
    wt[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
}

}  // namespace

MarkovResult markov_mfpt(const sim::Walker& w, const TerrainLinearisation& lin, double sigma,
                         const MarkovOptions& opt) {
  // Mesh axes: the principal axes of the stationary covariance σ² X, scaled to unit deviation.
  // Eigen orders the eigenvalues ascending: the leading axes are the last columns.
  const Eigen::SelfAdjointEigenSolver<Mat4> eig(stationary_state_covariance(lin, 0));
  const Mat4 to_x = sigma * eig.eigenvectors().rowwise().reverse() *
                    eig.eigenvalues().reverse().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  const Mat4 to_u = to_x.inverse();
  const int n = opt.res, dims = std::clamp(opt.dims, 1, 4);
  const double spacing = 2.0 * opt.span / (n - 1);
  std::size_t states = 1;
  for (int k = 0; k < dims; ++k) states *= static_cast<std::size_t>(n);
  auto node_x = [&](std::size_t i) {
    Vec4 u = Vec4::Zero();
    for (int k = 0; k < dims; ++k, i /= n) u[k] = -opt.span + spacing * double(i % n);
    return Vec4(lin.x_star + to_x * u);
  };
  using Link = std::pair<std::size_t, double>;  // (target node, probability)
  // A landing state shared among the 2^dims nodes of its mesh cell by multilinear weights (the
  // state projected onto the meshed axes; beyond the mesh, onto its boundary), so that the chain
  // moves the expected value of every affine function of the state exactly.
  auto distribute = [&](const Vec4& x, double p, std::vector<Link>& out) {
    const Vec4 u = to_u * (x - lin.x_star);
    std::size_t base = 0, stride = 1;
    double frac[4];
    std::size_t strides[4];
    for (int k = 0; k < dims; ++k, stride *= n) {
      const double q = (std::clamp(u[k], -opt.span, opt.span) + opt.span) / spacing;
      const long j = std::clamp<long>(static_cast<long>(std::floor(q)), 0, n - 2);
      frac[k] = q - double(j);
      strides[k] = stride;
      base += stride * static_cast<std::size_t>(j);
    }
    for (unsigned corner = 0; corner < (1u << dims); ++corner) {
      double wgt = p;
      std::size_t to = base;
      for (int k = 0; k < dims; ++k) {
        const bool up = (corner >> k) & 1u;
        wgt *= up ? frac[k] : 1.0 - frac[k];
        to += up ? strides[k] : 0;
      }
      if (wgt > 0.0) out.emplace_back(to, wgt);
    }
  };
  // From each node: the walking interval of h (failures beyond, their probability exact from the
  // normal CDF), and inside it a `nodes`-point Gauss–Legendre rule in the probability
  // u = Φ(h/σ); a quadrature height whose step fails (the walking set need not be an interval)
  // sends its weight to the failure state.
  constexpr double kLimit = 8.0;  // σ: beyond this the probability is below 1e-15
  std::vector<double> gl_x, gl_w;
  gauss_legendre(opt.nodes, gl_x, gl_w);
  struct Row {
    double fall = 0.0;
    std::vector<Link> to;
  };
  std::vector<Row> rows(states);
  parallel_for(states, thread_count(opt.threads), [&](std::size_t i) {
    const Vec4 x = node_x(i);
    const double behind = ground_behind(w, x);
    Row& r = rows[i];
    // Where the level step fails, no interval is searched: the rule spans ± kLimit and each
    // height's own outcome decides.
    const bool level = terrain_map(w, x, 0.0, behind).next.has_value();
    const double up = level ? walking_limit(w, x, behind, sigma, 1, kLimit) : kLimit;
    const double down = level ? walking_limit(w, x, behind, sigma, -1, kLimit) : kLimit;
    const double p_lo = normal_cdf(-down), p_hi = normal_cdf(up);
    r.fall = p_lo + (1.0 - p_hi);
    for (int j = 0; j < opt.nodes; ++j) {
      const double half = 0.5 * (p_hi - p_lo), p = half * gl_w[static_cast<std::size_t>(j)];
      const double z = normal_quantile(p_lo + half * (1.0 + gl_x[static_cast<std::size_t>(j)]));
      const TerrainStep s = terrain_map(w, x, z * sigma, behind);
      if (s.next)
        distribute(*s.next, p, r.to);
      else
        r.fall += p;
    }
  });
  MarkovResult out;
  out.states = states;
  // Perron root of the transient part by power iteration on a distribution over the nodes.
  Eigen::VectorXd v = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(states), 1.0 / double(states));
  double lambda = 0.0;
  for (int it = 0; it < 100000; ++it) {
    Eigen::VectorXd next = Eigen::VectorXd::Zero(v.size());
    for (std::size_t i = 0; i < states; ++i)
      for (const auto& [j, p] : rows[i].to) next[static_cast<Eigen::Index>(j)] += v[static_cast<Eigen::Index>(i)] * p;
    const double l = next.sum();
    if (l <= 0.0) {
      lambda = 0.0;
      break;
    }
    next /= l;
    const bool done = it > 10 && std::abs(l - lambda) < 1e-13 && (next - v).lpNorm<1>() < 1e-10;
    lambda = l;
    v = next;
    if (done) break;
  }
  // Expected attempted steps to failure from each node: t = 1 + Q t (Gauss–Seidel, contracting as λ2).
  Eigen::VectorXd t = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(states));
  for (int it = 0; it < 200000; ++it) {
    double change = 0.0;
    for (std::size_t i = 0; i < states; ++i) {
      double ti = 1.0;
      for (const auto& [j, p] : rows[i].to) ti += p * t[static_cast<Eigen::Index>(j)];
      change = std::max(change, std::abs(ti - t[static_cast<Eigen::Index>(i)]));
      t[static_cast<Eigen::Index>(i)] = ti;
    }
    if (change <= 1e-10 * t.lpNorm<Eigen::Infinity>()) break;
  }
  // The gait x* is the mesh's centre (u = 0): a node for odd res, else shared among its neighbours.
  std::vector<Link> gait;
  distribute(lin.x_star, 1.0, gait);
  for (const auto& [j, p] : gait) out.mfpt_from_gait += p * t[static_cast<Eigen::Index>(j)];
  double fall = 0.0;
  for (const Row& r : rows) fall += r.fall;
  out.lambda2 = lambda;
  out.mfpt = lambda < 1.0 ? 1.0 / (1.0 - lambda) : std::numeric_limits<double>::infinity();
  out.fall_share = fall / double(states);
  return out;
}

}  // namespace kneewalk::analysis
