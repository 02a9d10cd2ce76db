// Beyond the paper : the optimal knee flexions, the Pareto front and the optimal gait.
#include "draw/figure_render.hpp"

#include <nlohmann/json.hpp>

namespace kneewalk::figures {

void optimize_render(const Spec& spec, const std::string& data_dir, const std::string& out_base) {
  const std::string path = dataset_path(data_dir, spec.id()), pareto = dataset_path(data_dir, spec.id(), "_pareto");
  const io::Dataset prof = io::read_csv(path, 1);
  const io::Dataset gait = io::read_csv(dataset_path(data_dir, spec.id(), "_gait"), 2);
  const io::Dataset front = io::read_csv(pareto, 1);
  const nlohmann::json side = io::read_sidecar(path);
  const nlohmann::json pareto_side = io::read_sidecar(pareto);
  plot::Figure fig = make_figure(spec, 3, 2, side);
  auto black = [](plot::LineStyle ls, std::string label = {}) {
    return plot::SeriesStyle{.color = plot::palette::black, .width = 0.9, .line = ls, .label = std::move(label)};
  };

  plot::Axes& a = fig.add_panel(0, 0);
  const auto t = prof.numbers("t");
  a.plot(t, prof.numbers("fig9_optimal"),
         {.color = plot::palette::grey, .width = 1.0, .line = plot::LineStyle::DashDot, .label = "optimal (Fig. 9)"});
  a.plot(t, prof.numbers("nominal"), black(plot::LineStyle::Dashed, "eq. (4), paper"));
  a.plot(t, prof.numbers("eq4"), black(plot::LineStyle::Solid, "eq. (4), least μ"));
  a.plot(
      t, prof.numbers("spline"),
      {.color = plot::palette::vermillion, .width = 1.1, .line = plot::LineStyle::Solid, .label = "Bézier, least μ"});
  a.set_xlim(t.front(), t.back()).set_xlabel("Time [s]").set_ylabel("Flexion θ<sub>3</sub> − θ<sub>2</sub> [rad]");
  a.legend();

  plot::Axes& b = fig.add_panel(0, 1);
  std::vector<double> fv, fm;  // the front's feasible points (a least speed may be out of reach)
  const auto speed = front.numbers("speed"), mu = front.numbers("mu"), feasible = front.numbers("feasible");
  for (std::size_t i = 0; i < speed.size(); ++i)
    if (feasible[i] == 1.0) fv.push_back(speed[i]), fm.push_back(mu[i]);
  b.plot(fv, fm,
         {.color = plot::palette::black,
          .width = 0.9,
          .marker = plot::Marker::Circle,
          .label = "least μ at V̄ ≥ V<sub>min</sub>"});
  const std::vector<double> vx{pareto_side.at("optimum_speed").get<double>()},
      vy{pareto_side.at("optimum_mu").get<double>()};
  b.scatter(vx, vy,
            {.color = plot::palette::vermillion,
             .marker = plot::Marker::Diamond,
             .marker_size = 6.0,
             .label = "least μ, no speed limit"});
  b.set_xlabel("Walking speed V̄ [m/s]").set_ylabel("Specific resistance μ").legend();

  const auto tg = gait.numbers("t"), step = gait.numbers("step");
  const plot::LineStyle styles[3] = {plot::LineStyle::Solid, plot::LineStyle::Dashed, plot::LineStyle::Dotted};
  auto panel = [&](int r, int c) -> plot::Axes& {
    plot::Axes& ax = fig.add_panel(r, c);
    ax.set_xlim(tg.front(), tg.back()).set_xlabel("Time [s]");
    return ax;
  };
  plot::Axes& c = panel(1, 0);
  for (int i = 0; i < 3; ++i)
    plot_by_step(c, tg, gait.numbers("theta" + std::to_string(i + 1)), step,
                 black(styles[i], "θ<sub>" + std::to_string(i + 1) + "</sub>"));
  c.set_ylabel("Angle [rad]").legend();
  plot::Axes& d = panel(1, 1);
  for (int i = 0; i < 3; ++i)
    plot_by_step(d, tg, gait.numbers("dtheta" + std::to_string(i + 1)), step,
                 black(styles[i], "θ̇<sub>" + std::to_string(i + 1) + "</sub>"));
  d.set_ylabel("Angular velocity [rad/s]").legend();
  plot::Axes& e = panel(2, 0);
  plot_by_step(e, tg, gait.numbers("torque"), step, black(plot::LineStyle::Solid));
  e.set_ylabel("Knee torque <i>u</i><sub>K</sub> [N·m]");
  plot::Axes& f = panel(2, 1);
  plot_by_step(f, tg, gait.numbers("clearance"), step, black(plot::LineStyle::Solid));
  f.axhline(0.0, black(plot::LineStyle::Dotted));
  f.set_ylabel("Foot clearance [m]");
  save_all(fig, out_base);
}

}  // namespace kneewalk::figures
