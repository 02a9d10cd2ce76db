#pragma once
// Basin of attraction of the Section 6.3 gait (Fig. 15): classification of initial conditions
// on the post-impact section (θ1, θ̇1, θ̇2), the paper's three slices and a 3-D volume grid,
// deterministic shards with a merge, and the largest ball around the fixed point inside the
// basin.
//
// Membership (the paper: "walks 200 steps successfully" and converges to the fixed point):
// a point is in the basin when, within max_steps steps, its iterates come within capture_tol
// of the fixed point in the relative metric below. Early stops: the first failed step ends the
// run with that failure; reaching the capture ball ends it as a member (inside it the map is
// linear to ~2 % and contracts, see BasinOptions); an iterate that repeats itself after k ≤
// max_period steps while far from the fixed point is another gait of period k.
//
// Every result depends on the point only, so any thread count and any sharding give the same
// bytes.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "analysis/basin_tail.hpp"
#include "analysis/dfc.hpp"
#include "analysis/gait.hpp"
#include "analysis/progress.hpp"
#include "model/fields.hpp"

namespace kneewalk::analysis {

enum class BasinClass : int {
  Basin = 0,             // converged to the fixed point
  Fell,                  // sim::Outcome::Fell
  SteppedBack,           // sim::Outcome::SteppedBack
  SettlingTimeViolated,  // sim::Outcome::SettlingTimeViolated
  Scuffed,               // sim::Outcome::Scuffed (only when scuffing ends a step)
  NoHeelStrike,          // sim::Outcome::NoHeelStrike
  OtherGait,             // converged to another periodic gait (period in BasinPoint::period)
  NotConverged,          // walked max_steps steps without settling
};
inline constexpr int kBasinClassCount = 8;
std::string_view to_string(BasinClass c);
std::optional<BasinClass> basin_class_from_string(std::string_view s);
BasinClass basin_class_of(sim::Outcome failure);  // the class of a failed step

// Relative deviation from a reference point x*: |x − x*|_rel = sqrt(Σ ((x_i − x*_i)/|x*_i|)²)
// over (θ1, θ̇1, θ̇2). At the paper's fixed point one percent is 2.5 mrad in θ1, 11 mrad/s in
// θ̇1 and 9.3 mrad/s in θ̇2.
struct RelativeMetric {
  Vec3 center = Vec3::Zero();
  Vec3 scale = Vec3::Ones();  // |x*_i| (components that vanish are given scale 1)
  RelativeMetric() = default;
  explicit RelativeMetric(const Vec3& x_star);
  double distance(const Vec3& a, const Vec3& b) const;
  double from_center(const Vec3& x) const { return distance(x, center); }
  // center + r · (u ∘ scale): the point at relative distance r along unit direction u.
  Vec3 along(const Vec3& unit_direction, double r) const;
};

struct BasinOptions {
  int max_steps = 200;  // the paper's 200 steps
  // Capture radius in the relative metric. Justification (measured, see the basin tests):
  // the multipliers are −0.887, 0.861, −0.041, so in the linear regime the deviation shrinks
  // by ρ ≈ 0.887 per step, a contraction margin 1 − ρ ≈ 11 %; at 1e-3 the quadratic part of
  // the map is 0.4 % of the linear one (at 1e-4, ~0.04 %), so the linear picture holds. The
  // Jacobian's powers grow a deviation at most 3.5× (max_k ‖J^k‖_rel, reached at k = 1), so a
  // point inside the capture ball never leaves a 3.5e-4 ball, ~140× inside the basin's ball
  // (~5 %). The walking map's own fixed point sits 1.3e-8 from Newton's (integration
  // tolerance), far below the tolerance. Cost: ~19 more steps per member than 1e-3.
  double capture_tol = 1e-4;
  // A period-k orbit: |x_n − x_{n−k}|_rel ≤ cycle_tol on `cycle_confirm` consecutive steps,
  // while |x_n − x*|_rel > capture_tol. Near x* the left side is ≥ (1 − ρ)·capture_tol ≈ 1e-4,
  // so a trajectory converging to x* is never mistaken for a cycle. The period reported is the
  // minimal one: k only when every proper divisor d of k leaves |x_n − x_{n−d}| ≥ 1000× that
  // of k (a period-1 orbit approached along a negative multiplier also repeats after 2 steps).
  double cycle_tol = 1e-5;
  int cycle_confirm = 3;
  int max_period = 8;
  // Predict a walk's last steps once it is within 2 % of x* (analysis/basin_tail.hpp) instead of
  // walking them: the same classes and step counts, about 38 of a member's 52 steps predicted.
  // Without a control only (the controlled map's state is (x_k, x_k−1)).
  bool predict_tail = true;
};

struct BasinPoint {
  BasinClass cls = BasinClass::NotConverged;
  int steps = 0;   // steps simulated (walked steps plus the failed one)
  int period = 0;  // 1 for the basin, k for another gait, 0 otherwise
  bool operator==(const BasinPoint&) const = default;
};

// Classifies initial conditions against a fixed point. Thread-safe (const).
class BasinClassifier {
 public:
  // `w` should ignore scuffing (Section 6.3); `fixed_point` is the gait's post-impact state.
  // With `control` the points are walked by the controlled map (analysis/dfc.hpp), each from
  // (x0, x0) so that its control starts at zero, and a member must have both its last two
  // states in the capture ball (the augmented map's state).
  BasinClassifier(sim::Walker w, const Vec3& fixed_point, const BasinOptions& opt = {},
                  std::optional<dfc::Control> control = {});
  BasinPoint classify(const Vec3& x0) const;
  const Vec3& fixed_point() const { return metric_.center; }
  const RelativeMetric& metric() const { return metric_; }
  const BasinOptions& options() const { return opt_; }
  const sim::Walker& walker() const { return walker_; }
  const std::optional<dfc::Control>& control() const { return control_; }
  const std::optional<BasinTail>& tail() const { return tail_; }  // absent: every step is walked

 private:
  sim::Walker walker_;
  RelativeMetric metric_;
  BasinOptions opt_;
  std::optional<dfc::Control> control_;
  std::optional<BasinTail> tail_;
};

// The Section 6.3 set-up: Table I, A_m = 1.2, T_set = 0.8, δ = 0.2 unless given, scuffing
// ignored, and the fixed point found by Newton from the printed one. Throws std::runtime_error
// when there is no such gait.
struct BasinSetup {
  BipedParams params;
  ReferenceParams ref;
  sim::SimOptions sim;  // scuffing ignored, measure_work = false by default
  BasinOptions basin;
  std::optional<dfc::Control> control;  // the basin of the controlled gait (its stability too)
  BasinSetup();
};
struct BasinModel {
  GaitFixedPoint gait;  // its multipliers are the uncontrolled map's
  BasinClassifier classifier;
  std::vector<std::complex<double>> controlled_multipliers;  // with a control: the augmented map's
};
BasinModel make_basin_model(const BasinSetup& s);

// One axis of a grid: section coordinate `coord` (0: θ1, 1: θ̇1, 2: θ̇2) at n points evenly
// from lo to hi inclusive.
struct GridAxis {
  int coord = 0;
  double lo = 0.0, hi = 0.0;
  int n = 1;
  double value(int i) const { return n == 1 ? lo : lo + (hi - lo) * i / (n - 1); }
};

// A grid over the section: `base` supplies the coordinates no axis varies. Point i has
// indices (i mod n0, i / n0 mod n1, i / (n0 n1)): axis 0 runs fastest.
struct BasinGrid {
  std::string name;  // "a", "b", "c" (the paper's slices) or "volume"
  Vec3 base = Vec3::Zero();
  std::vector<GridAxis> axes;
  std::size_t size() const;
  std::array<int, 3> indices(std::size_t i) const;  // unused axes give 0
  Vec3 point(std::size_t i) const;
  nlohmann::json to_json() const;
};

// The paper's slices through the fixed point at res × res:
//  a: θ1 = θ1*, θ̇1 (x) × θ̇2 (y) over [0, 3] × [0, 3] rad/s;
//  b: θ̇2 = θ̇2*, θ1 from 0 to −0.4 rad (x; plotted as its magnitude) × θ̇1 over [0, 3];
//  c: θ̇1 = θ̇1*, θ1 from 0 to −0.4 rad (x) × θ̇2 over [0, 3].
// Throws std::invalid_argument for another name or res < 2.
// Both throw ParameterError for res outside [2, kMaxBasinRes] or more than kMaxBasinPoints points
// (model/fields.hpp).
BasinGrid paper_slice(char name, const Vec3& fixed_point, int res);
// The box of the three slices, θ1 ∈ [0, −0.4] × θ̇1 ∈ [0, 3] × θ̇2 ∈ [0, 3], res³ points.
BasinGrid basin_volume(const Vec3& fixed_point, int res);

// Shard I of N (0 ≤ I < N) holds the points i with i mod N = I: interleaved, so that each
// shard gets its share of the expensive basin interior.
struct Shard {
  int index = 0;
  int count = 1;
  bool contains(std::size_t i) const { return i % static_cast<std::size_t>(count) == static_cast<std::size_t>(index); }
};
std::vector<std::size_t> shard_indices(std::size_t n, const Shard& shard);

// Classifies grid points `indices` on `threads` threads (parallel_for); result k is point
// indices[k]. `progress` (optional) is called once per point.
std::vector<BasinPoint> classify_points(const BasinClassifier& c, const BasinGrid& g,
                                        const std::vector<std::size_t>& indices, unsigned threads,
                                        const ProgressFn& progress = {});

// Evenly spread unit vectors (Fibonacci sphere).
std::vector<Vec3> fibonacci_sphere(int n);

// The largest ball around the fixed point (relative metric) inside the basin: along each
// direction, march outward in steps of `march` until the first non-member, then bisect to
// `tolerance`; the radius is the smallest first exit over the directions.
//
// With `minimum_only`, only the minima matter: the radius, and for each of `gauges` (g(u) > 0, a
// norm of the unit direction u, as the caller reads the ball under other norms) the minimum over
// the directions of exit · g(u). The marches then go out in rounds of 4 marches;
// after each, a direction whose last member radius r already has r > radius and r · g(u) > that
// minimum for every gauge, over the directions that exited, is stopped: its exit can lower none
// of them (a march only goes further out). Each direction's probes are those of the full march,
// so the radius, the worst direction and the minima are the full march's to the bit, for any
// thread count; a stopped direction reports r as its exit, marked `bounded`.
struct BallOptions {
  int directions = 500;
  double march = 0.005;     // 0.5 % in the relative metric
  double max_radius = 0.6;  // give up on a direction beyond this
  double tolerance = 1e-4;
  bool minimum_only = false;
  std::vector<double (*)(const Vec3& u, const RelativeMetric& m)> gauges;
};
struct BallDirection {
  Vec3 direction;
  double exit = 0.0;  // first exit radius (max_radius when none found)
  BasinClass exit_class = BasinClass::Basin;
  bool bounded = false;  // minimum_only stopped the march: the exit lies beyond `exit`
};
struct BallResult {
  double radius = 0.0;
  Vec3 worst_direction = Vec3::Zero();
  BasinClass worst_class = BasinClass::Basin;
  std::vector<BallDirection> directions;
};
// The work of one direction is bounded before any: at most kMaxBallMarches marches out to
// max_radius, and a bisection no finer than a double resolves at that radius (kMinBallTolerance
// of it), below which the bisection's midpoint stops moving. Throws ParameterError
// naming the command line's option; basin_ball checks the same.
inline constexpr double kMaxBallMarches = 1e6, kMinBallTolerance = 1e-12;
void check_ball_options(const BallOptions& opt);
BallResult basin_ball(const BasinClassifier& c, const BallOptions& opt, unsigned threads,
                      const ProgressFn& progress = {});

}  // namespace kneewalk::analysis
