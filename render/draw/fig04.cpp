// Fig. 4: the telescopic-leg biped's gait, its energy and a stick diagram.
#include <algorithm>
#include <nlohmann/json.hpp>

#include "draw/figure_render.hpp"
#include "io/pose_table.hpp"
#include "plot/stick.hpp"

namespace kneewalk::figures {

void fig04_render(const Spec& spec, const std::string& data_dir, const std::string& out_base) {
  const std::string path = dataset_path(data_dir, spec.id());
  const io::Dataset d = io::read_csv(path, 2);
  const nlohmann::json meta = io::read_sidecar(path);
  plot::Figure fig = make_figure(spec, 4, 2, meta);
  fig.set_height_ratios({1.0, 1.0, 1.0, 0.8});
  const auto t = d.numbers("t"), step = d.numbers("step"), energy = d.numbers("energy");
  auto black = [](plot::LineStyle ls, std::string label = {}) {
    return plot::SeriesStyle{.color = plot::palette::black, .width = 0.9, .line = ls, .label = std::move(label)};
  };
  // Heel strikes: where a step's last row meets the next step's first, at the same time.
  std::vector<double> strikes;
  for (std::size_t i = 1; i < t.size(); ++i)
    if (step[i] != step[i - 1]) strikes.push_back(t[i]);
  auto panel = [&](int r, int c) -> plot::Axes& {
    plot::Axes& ax = fig.add_panel(r, c);
    ax.set_xlim(t.front(), t.back()).set_xlabel("Time [s]");
    for (double ts : strikes)
      ax.axvline(ts, {.color = plot::palette::grey, .width = 0.5, .line = plot::LineStyle::Dotted});
    return ax;
  };

  plot::Axes& a = panel(0, 0);
  const auto th1 = d.numbers("theta1"), th2 = d.numbers("theta2");
  plot_by_step(a, t, th1, step, black(plot::LineStyle::Solid, "θ<sub>1</sub>"));
  plot_by_step(a, t, th2, step, black(plot::LineStyle::Dashed, "θ<sub>2</sub>"));
  // Room below the curves for the legend.
  const auto [lo, hi] =
      std::minmax({*std::min_element(th1.begin(), th1.end()), *std::min_element(th2.begin(), th2.end()),
                   *std::max_element(th1.begin(), th1.end()), *std::max_element(th2.begin(), th2.end())});
  a.set_ylim(lo - 0.5 * (hi - lo), hi + 0.05 * (hi - lo));
  a.set_ylabel("Angle [rad]").legend();

  plot::Axes& b = panel(0, 1);
  b.plot(t, d.numbers("b2"), black(plot::LineStyle::Solid));
  b.set_ylabel("<i>b</i><sub>2</sub> [m]");

  // Energy as one curve: it rises while the mass moves up, falls while it goes back down, and
  // the heel strike takes the rest (the vertical drops, magnified in (d)).
  plot::Axes& c = panel(1, 0);
  c.plot(t, energy, black(plot::LineStyle::Solid));
  c.set_ylabel("Total mech. energy [J]");

  plot::Axes& z = panel(1, 1);
  const double e0 = energy.front(), loss = meta["impact_loss"];
  std::vector<double> rel;
  for (double e : energy) rel.push_back(e - e0);
  z.plot(t, rel, black(plot::LineStyle::Solid));
  z.axhline(0.0, {.color = plot::palette::grey, .width = 0.5, .line = plot::LineStyle::Dotted});
  z.set_ylim(-0.6 * loss, 2.2 * loss);
  z.set_ylabel("<i>E</i> − <i>E</i><sub>0</sub> [J]");
  z.set_title("Magnified: gain per step = heel-strike loss");

  plot::Axes& f = panel(2, 0);
  plot_by_step(f, t, d.numbers("force"), step, black(plot::LineStyle::Solid));
  f.set_ylabel("Actuator force <i>u</i> [N]");

  plot::Axes& g = panel(2, 1);
  plot_by_step(g, t, d.numbers("clearance"), step, black(plot::LineStyle::Solid));
  g.axhline(0.0, {.color = plot::palette::grey, .width = 0.5, .line = plot::LineStyle::Dotted});
  g.set_ylabel("Foot clearance [m]");

  plot::Axes& s = fig.add_panel(3, 0, 1, 2);
  std::vector<WalkerPose> poses = io::read_poses(io::read_csv(dataset_path(data_dir, spec.id(), "_sticks"), 1));
  // Start the diagram at x = 0 (the transient has walked some metres before).
  const double x0 = poses.front().legs[0].foot_centre.x;
  for (auto& p : poses)
    for (auto& l : p.legs)
      for (Vec2* v : {&l.hip, &l.knee, &l.foot_centre}) v->x -= x0;
  // Shifted apart pose by pose, as the walk itself advances only a leg's width per step.
  const double shift = spec.number("plot.stick_shift");
  plot::draw_sticks(s, poses, {.line_width = 0.5, .show_masses = false, .dx = shift});
  // The masses: the hip and, on each telescopic leg, the point telescopic_pose puts at its mass.
  std::vector<double> mx, mz;
  for (std::size_t i = 0; i < poses.size(); ++i)
    for (const Vec2& v : {poses[i].legs[0].hip, poses[i].legs[0].knee, poses[i].legs[1].knee})
      mx.push_back(v.x + i * shift), mz.push_back(v.z);
  s.scatter(mx, mz, {.color = plot::palette::black, .marker = plot::Marker::Circle, .marker_size = 1.8});
  s.set_xlabel("<i>x</i> [m]").set_ylabel("<i>z</i> [m]").set_margin(0.02);
  save_all(fig, out_base);
}

}  // namespace kneewalk::figures
