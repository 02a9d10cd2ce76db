#pragma once
// Dormand–Prince 8(5,3) ("DOP853", Hairer, Nørsett & Wanner, Solving ODEs I, 2nd ed., §II.10)
// with its 7th-order dense output, as a Boost.Odeint dense-output stepper (the same concept as
// make_dense_output(…, runge_kutta_dopri5): initialize, do_step(system), calc_state). Odeint
// ships no embedded pair above order 5 with dense output; at the tolerances the gait analysis
// needs (1e-10 to 1e-12) order 8 takes about a third of the right-hand sides of order 5, and
// the dense output (three more stages) is only formed for steps that are interpolated.
//
// Step control as Hairer's: the error is the 5th-order estimate scaled by the 3rd-order one,
// err = |h| ‖e5‖² / √((‖e5‖² + 0.01 ‖e3‖²) n) on sk = abs + rel · max(|y|, |y_new|), accepted
// when err ≤ 1, the next step h · min(10, 0.9 err^(−1/8)) (no growth right after a rejection),
// capped at max_dt. Like Odeint's steppers it throws step_adjustment_error after 500 rejections
// in a row, or when the step underflows.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <type_traits>
#include <utility>

#include <boost/numeric/odeint/stepper/stepper_categories.hpp>
#include <boost/numeric/odeint/util/odeint_error.hpp>

namespace kneewalk::sim {

namespace detail {
// The split right-hand side a system may offer (sim/hybrid.hpp's FlowOf): TimePart, the part
// that depends on time alone, evaluated for all stage times at once by time_parts; Anchor, what
// a full evaluation leaves for the stages of the step it starts, so that they start from it
// (sys(y, dy, t, part, anchor)) rather than from scratch; anchor_flow(y, dy, t, part, anchor), the
// full evaluation, equal to sys(y, dy, t) to the bit.
struct NoAnchor {};
template <class System>
struct AnchorOfT {
  using type = NoAnchor;
};
template <class System>
requires requires {
  typename System::TimePart;
  typename System::Anchor;
}
struct AnchorOfT<System> {
  using type = typename System::Anchor;
};
template <class System>
using AnchorOf = typename AnchorOfT<std::remove_cvref_t<System>>::type;
template <class System>
struct TimePartOfT {
  using type = char;
};
template <class System>
requires requires { typename System::TimePart; }
struct TimePartOfT<System> {
  using type = typename System::TimePart;
};
template <class System>
using TimePartOf = typename TimePartOfT<System>::type;
}  // namespace detail

namespace dop853 {
constexpr int kStages = 12;    // K[0..11]; K[12] = f(t + h, y_new) is the next step's K[0]
constexpr int kExtended = 16;  // K[13..15]: the dense output's extra stages
// Nodes c_s and the (lower-triangular) Runge–Kutta matrix; row 12 is the weights b.
constexpr double C[kExtended] = {0.0,
                                 0.526001519587677318785587544488e-1,
                                 0.789002279381515978178381316732e-1,
                                 0.118350341907227396726757197510,
                                 0.281649658092772603273242802490,
                                 0.333333333333333333333333333333,
                                 0.25,
                                 0.307692307692307692307692307692,
                                 0.651282051282051282051282051282,
                                 0.6,
                                 0.857142857142857142857142857142,
                                 1.0,
                                 1.0,
                                 0.1,
                                 0.2,
                                 0.777777777777777777777777777778};
constexpr double A[kExtended][kExtended] = {
    {},
    {5.26001519587677318785587544488e-2},
    {1.97250569845378994544595329183e-2, 5.91751709536136983633785987549e-2},
    {2.95875854768068491816892993775e-2, 0.0, 8.87627564304205475450678981324e-2},
    {2.41365134159266685502369798665e-1, 0.0, -8.84549479328286085344864962717e-1, 9.24834003261792003115737966543e-1},
    {3.7037037037037037037037037037e-2, 0.0, 0.0, 1.70828608729473871279604482173e-1,
     1.25467687566822425016691814123e-1},
    {3.7109375e-2, 0.0, 0.0, 1.70252211019544039314978060272e-1, 6.02165389804559606850219397283e-2, -1.7578125e-2},
    {3.70920001185047927108779319836e-2, 0.0, 0.0, 1.70383925712239993810214054705e-1,
     1.07262030446373284651809199168e-1, -1.53194377486244017527936158236e-2, 8.27378916381402288758473766002e-3},
    {6.24110958716075717114429577812e-1, 0.0, 0.0, -3.36089262944694129406857109825,
     -8.68219346841726006818189891453e-1, 2.75920996994467083049415600797e1, 2.01540675504778934086186788979e1,
     -4.34898841810699588477366255144e1},
    {4.77662536438264365890433908527e-1, 0.0, 0.0, -2.48811461997166764192642586468,
     -5.90290826836842996371446475743e-1, 2.12300514481811942347288949897e1, 1.52792336328824235832596922938e1,
     -3.32882109689848629194453265587e1, -2.03312017085086261358222928593e-2},
    {-9.3714243008598732571704021658e-1, 0.0, 0.0, 5.18637242884406370830023853209, 1.09143734899672957818500254654,
     -8.14978701074692612513997267357, -1.85200656599969598641566180701e1, 2.27394870993505042818970056734e1,
     2.49360555267965238987089396762, -3.0467644718982195003823669022},
    {2.27331014751653820792359768449, 0.0, 0.0, -1.05344954667372501984066689879e1, -2.00087205822486249909675718444,
     -1.79589318631187989172765950534e1, 2.79488845294199600508499808837e1, -2.85899827713502369474065508674,
     -8.87285693353062954433549289258, 1.23605671757943030647266201528e1, 6.43392746015763530355970484046e-1},
    {5.42937341165687622380535766363e-2, 0.0, 0.0, 0.0, 0.0, 4.45031289275240888144113950566,
     1.89151789931450038304281599044, -5.8012039600105847814672114227, 3.1116436695781989440891606237e-1,
     -1.52160949662516078556178806805e-1, 2.01365400804030348374776537501e-1, 4.47106157277725905176885569043e-2},
    {5.61675022830479523392909219681e-2, 0.0, 0.0, 0.0, 0.0, 0.0, 2.53500210216624811088794765333e-1,
     -2.46239037470802489917441475441e-1, -1.24191423263816360469010140626e-1, 1.5329179827876569731206322685e-1,
     8.20105229563468988491666602057e-3, 7.56789766054569976138603589584e-3, -8.298e-3},
    {3.18346481635021405060768473261e-2, 0.0, 0.0, 0.0, 0.0, 2.83009096723667755288322961402e-2,
     5.35419883074385676223797384372e-2, -5.49237485713909884646569340306e-2, 0.0, 0.0,
     -1.08347328697249322858509316994e-4, 3.82571090835658412954920192323e-4, -3.40465008687404560802977114492e-4,
     1.41312443674632500278074618366e-1},
    {-4.28896301583791923408573538692e-1, 0.0, 0.0, 0.0, 0.0, -4.69762141536116384314449447206,
     7.68342119606259904184240953878, 4.06898981839711007970213554331, 3.56727187455281109270669543021e-1, 0.0, 0.0,
     0.0, -1.39902416515901462129418009734e-3, 2.9475147891527723389556272149, -9.15095847217987001081870187138}};
// Error estimators on K[0..12]: e5 of order 5, e3 = b − b̂3 of order 3.
constexpr double E5[kStages + 1] = {0.1312004499419488073250102996e-1,
                                    0.0,
                                    0.0,
                                    0.0,
                                    0.0,
                                    -0.1225156446376204440720569753e1,
                                    -0.4957589496572501915214079952,
                                    0.1664377182454986536961530415e1,
                                    -0.350328848749973681688648729,
                                    0.3341791187130174790297318841,
                                    0.8192320648511571246570742613e-1,
                                    -0.2235530786388629525884427845e-1,
                                    0.0};
constexpr double E3_hat[3] = {0.244094488188976377952755905512,  // b̂3 at stages 0, 8, 11
                              0.733846688281611857341361741547, 0.220588235294117647058823529412e-1};
// Dense output: rows 3..6 of the interpolant's coefficients, h · D K.
constexpr double D[4][kExtended] = {
    {-0.84289382761090128651353491142e1, 0.0, 0.0, 0.0, 0.0, 0.5667149535193777696253178359,
     -0.30689499459498916912797304727e1, 0.2384667656512069828772814968e1, 0.21170345824450282767155149946e1,
     -0.8713915837779729920678990749, 0.2240437430260788275854177165e1, 0.6315787787694688181557024929,
     -0.889903364513333108206981174e-1, 0.18148505520854727256656404962e2, -0.91946323924783554000451984436e1,
     -0.44360363875948939664310572e1},
    {0.10427508642579134603413151009e2, 0.0, 0.0, 0.0, 0.0, 0.24228349177525818288430175319e3,
     0.16520045171727028198505394887e3, -0.37454675472269020279518312152e3, -0.22113666853125306036270938578e2,
     0.77334326684722638389603898808e1, -0.30674084731089398182061213626e2, -0.93321305264302278729567221706e1,
     0.15697238121770843886131091075e2, -0.31139403219565177677282850411e2, -0.93529243588444783865713862664e1,
     0.3581684148639408375246589854e2},
    {0.19985053242002433820987653617e2, 0.0, 0.0, 0.0, 0.0, -0.38703730874935176555105901742e3,
     -0.18917813819516756882830838328e3, 0.52780815920542364900561016686e3, -0.11573902539959630126141871134e2,
     0.68812326946963000169666922661e1, -0.1000605096691083840318386098e1, 0.7777137798053443209286926574,
     -0.27782057523535084065932004339e1, -0.60196695231264120758267380846e2, 0.84320405506677161018159903784e2,
     0.1199229113618278932803513003e2},
    {-0.25693933462703749003312586129e2, 0.0, 0.0, 0.0, 0.0, -0.15418974869023643374053993627e3,
     -0.23152937917604549567536039109e3, 0.3576391179106141237828534991e3, 0.93405324183624310003907691704e2,
     -0.37458323136451633156875139351e2, 0.10409964950896230045147246184e3, 0.29840293426660503123344363579e2,
     -0.43533456590011143754432175058e2, 0.963245539591882829483949506e2, -0.39177261675615439165231486172e2,
     -0.14972683625798562581422125276e3}};
}  // namespace dop853

// State: std::array<double, N>. Anchor: the system's (detail::AnchorOf), for systems with a
// split right-hand side; its stages 1..11 start from the anchor of the step's start, and stage
// 12, whose state starts the next step, is evaluated in full and leaves the next anchor.
template <class State, class Anchor = detail::NoAnchor>
class Dop853DenseOutput {
 public:
  using state_type = State;
  using value_type = double;
  using time_type = double;
  using stepper_category = boost::numeric::odeint::dense_output_stepper_tag;
  static constexpr std::size_t N = std::tuple_size<State>::value;

  Dop853DenseOutput(double abs_tol, double rel_tol, double max_dt) : abs_(abs_tol), rel_(rel_tol), max_dt_(max_dt) {}

  void initialize(const State& x0, double t0, double dt0) {
    y_ = x0;
    t_ = t0;
    dt_ = dt0;
    have_k0_ = false;
  }

  // Steps end at t_end at the latest, so that none straddles a kink of the flow there.
  void set_time_limit(double t_end) { t_limit_ = t_end; }

  // One accepted step; returns (t_old, t_new).
  template <class System>
  std::pair<double, double> do_step(System& sys) {
    using namespace dop853;
    // The system outlives the step and its dense output (calc_state forms the latter lazily).
    sys_ = const_cast<void*>(static_cast<const void*>(std::addressof(sys)));
    rhs_ = [](void* s, const State& y, State& dy, double t) { (*static_cast<System*>(s))(y, dy, t); };
    constexpr bool split = !std::is_same_v<Anchor, detail::NoAnchor>;
    if constexpr (split) static_assert(std::is_same_v<detail::AnchorOf<System>, Anchor>);
    if (!have_k0_) {
      if constexpr (split) {
        typename System::TimePart part;
        sys.time_parts(&t_, &part, 1);
        sys.anchor_flow(y_, K_[0], t_, part, anchor_);
      } else {
        sys(y_, K_[0], t_);
      }
    }
    have_k0_ = true;
    double h = std::min({dt_, max_dt_, t_limit_ - t_});
    bool rejected = false;
    for (int fails = 0;; ++fails) {
      if (fails == 500 || !(h > 16 * std::numeric_limits<double>::epsilon() * std::abs(t_)))
        throw boost::numeric::odeint::step_adjustment_error("DOP853: no acceptable step size");
      // Stages 1..12, unrolled (the tableau's zeros drop out at compile time); stage 12 at c = 1
      // with the weights: y_new, then f. A split system's time parts are evaluated for all twelve
      // stage times first: they then wait on no stage, and no stage on them.
      std::array<double, kStages> ts;
      for (int s = 0; s < kStages; ++s) ts[s] = t_ + C[s + 1] * h;
      [[maybe_unused]] std::array<detail::TimePartOf<System>, split ? kStages : 1> parts;
      if constexpr (split) sys.time_parts(ts.data(), parts.data(), kStages);
      [&]<int... S>(std::integer_sequence<int, S...>) {
        (
            [&] {
              State ys;
              combine_stage<S + 1>(y_, K_.data(), h, ys);
              if constexpr (S + 1 == kStages) y_new_ = ys;
              if constexpr (!split)
                sys(ys, K_[S + 1], ts[S]);
              else if constexpr (S + 1 == kStages)
                sys.anchor_flow(ys, K_[S + 1], ts[S], parts[S], next_anchor_);
              else
                sys(ys, K_[S + 1], ts[S], parts[S], anchor_);
            }(),
            ...);
      }
      (std::make_integer_sequence<int, kStages>{});
      double e5 = 0.0, e3 = 0.0;
      for (std::size_t i = 0; i < N; ++i) {
        const double sk = abs_ + rel_ * std::max(std::abs(y_[i]), std::abs(y_new_[i]));
        double a5 = 0.0;
        for (int j = 0; j < kStages; ++j)
          if (E5[j] != 0.0) a5 += E5[j] * K_[j][i];
        // b − b̂3 applied to K: (y_new − y)/h less the 3rd-order weights.
        const double a3 = (y_new_[i] - y_[i]) / h - E3_hat[0] * K_[0][i] - E3_hat[1] * K_[8][i] - E3_hat[2] * K_[11][i];
        e5 += (a5 / sk) * (a5 / sk);
        e3 += (a3 / sk) * (a3 / sk);
      }
      const double den = e5 + 0.01 * e3;
      const double err = den > 0.0 ? std::abs(h) * e5 / std::sqrt(den * N) : 0.0;
      if (err <= 1.0 && std::isfinite(err)) {
        double fac = err > 0.0 ? 0.9 * std::pow(err, -1.0 / 8.0) : 10.0;
        fac = std::min(fac, rejected ? 1.0 : 10.0);
        y_old_ = y_;
        t_old_ = t_;
        h_ = h;
        y_ = y_new_;
        t_ = h == t_limit_ - t_old_ ? t_limit_ : t_old_ + h;
        K_old0_ = K_[0];
        K_[0] = K_[kStages];  // first same as last
        if constexpr (split) anchor_ = next_anchor_;
        dense_ready_ = false;
        dt_ = std::min(h * fac, max_dt_);
        return {t_old_, t_};
      }
      rejected = true;
      h *= std::isfinite(err) ? std::max(0.2, 0.9 * std::pow(err, -1.0 / 8.0)) : 0.2;
    }
  }

  // The 7th-order interpolant on the last step [t_old, t_new].
  void calc_state(double t, State& x) const {
    if (!dense_ready_) form_dense();
    const double s = (t - t_old_) / h_, s1 = 1.0 - s;
    for (std::size_t i = 0; i < N; ++i) {
      // Hairer's nested form: y_old + s (F0 + s1 (F1 + s (F2 + s1 (F3 + s (F4 + s1 (F5 + s F6)))))).
      double v = F_[6][i] * s;
      v = (v + F_[5][i]) * s1;
      v = (v + F_[4][i]) * s;
      v = (v + F_[3][i]) * s1;
      v = (v + F_[2][i]) * s;
      v = (v + F_[1][i]) * s1;
      v = (v + F_[0][i]) * s;
      x[i] = y_old_[i] + v;
    }
  }

  const State& current_state() const { return y_; }
  double current_time() const { return t_; }
  double current_time_step() const { return dt_; }

 private:
  // out = y + h Σ_{j<s} a_j K_j, skipping the tableau's zeros.
  static void combine_from(const State& y, const double* a, int s, const State* K, double h, State& out) {
    State acc{};
    for (int j = 0; j < s; ++j) {
      if (a[j] == 0.0) continue;
      for (std::size_t i = 0; i < N; ++i) acc[i] += a[j] * K[j][i];
    }
    for (std::size_t i = 0; i < N; ++i) out[i] = y[i] + h * acc[i];
  }
  // The same for stage S of the tableau, in the same order of operations.
  template <int S>
  static void combine_stage(const State& y, const State* K, double h, State& out) {
    State acc{};
    [&]<int... J>(std::integer_sequence<int, J...>) {
      (
          [&] {
            if constexpr (dop853::A[S][J] != 0.0)
              for (std::size_t i = 0; i < N; ++i) acc[i] += dop853::A[S][J] * K[J][i];
          }(),
          ...);
    }
    (std::make_integer_sequence<int, S>{});
    for (std::size_t i = 0; i < N; ++i) out[i] = y[i] + h * acc[i];
  }

  void form_dense() const {
    using namespace dop853;
    // K_ now holds the next step's K[0]; the step's own stages 1..12 are intact.
    std::array<State, kExtended> K;
    std::copy(K_.begin(), K_.end(), K.begin());
    K[0] = K_old0_;
    for (int s = kStages + 1; s < kExtended; ++s) {
      State ys;
      combine_from(y_old_, A[s], s, K.data(), h_, ys);
      rhs(ys, K[s], t_old_ + C[s] * h_);
    }
    for (std::size_t i = 0; i < N; ++i) {
      const double dy = y_[i] - y_old_[i];
      F_[0][i] = dy;
      F_[1][i] = h_ * K[0][i] - dy;
      F_[2][i] = 2.0 * dy - h_ * (K[kStages][i] + K[0][i]);
      for (int r = 0; r < 4; ++r) {
        double acc = 0.0;
        for (int j = 0; j < kExtended; ++j) acc += D[r][j] * K[j][i];
        F_[3 + r][i] = h_ * acc;
      }
    }
    dense_ready_ = true;
  }

  double abs_, rel_, max_dt_;
  State y_{}, y_new_{}, y_old_{};
  double t_ = 0.0, t_old_ = 0.0, h_ = 0.0, dt_ = 0.0;
  double t_limit_ = std::numeric_limits<double>::infinity();
  bool have_k0_ = false;
  std::array<State, dop853::kStages + 1> K_{};
  State K_old0_{};
  // The right-hand side as a plain function pointer on the system, for the dense output's extra
  // stages (calc_state does not know the system's type; do_step calls the system directly).
  void rhs(const State& y, State& dy, double t) const { rhs_(sys_, y, dy, t); }
  void* sys_ = nullptr;
  void (*rhs_)(void*, const State&, State&, double) = nullptr;
  mutable std::array<State, 7> F_{};
  mutable bool dense_ready_ = false;
  Anchor anchor_{}, next_anchor_{};  // at the step's start (y_), and at y_new_
};

}  // namespace kneewalk::sim
