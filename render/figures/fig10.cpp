// Figs. 10 and 11: the steady gait's time histories and its stick diagram.
#include <cstdio>

#include "figures/figure_render.hpp"
#include "io/pose_table.hpp"
#include "plot/stick.hpp"

namespace kneewalk::figures {

void fig10_render(const Spec& spec, const std::string& data_dir, const std::string& out_base) {
  const std::string path = data_dir + "/" + spec.id() + ".csv";
  const io::Dataset d = io::read_csv(path, 2);
  plot::Figure fig = make_figure(spec, 4, 2, io::read_sidecar(path));
  const auto t = d.numbers("t"), step = d.numbers("step");
  const plot::LineStyle styles[3] = {plot::LineStyle::Solid, plot::LineStyle::Dashed, plot::LineStyle::Dotted};
  auto black = [](plot::LineStyle ls, std::string label = {}) {
    return plot::SeriesStyle{.color = plot::palette::black, .width = 0.9, .line = ls, .label = std::move(label)};
  };
  auto panel = [&](int r, int c, int cspan = 1) -> plot::Axes& {
    plot::Axes& ax = fig.add_panel(r, c, 1, cspan);
    ax.set_xlim(t.front(), t.back()).set_xlabel("Time [s]");
    return ax;
  };

  plot::Axes& a = panel(0, 0);
  for (int i = 0; i < 3; ++i)
    plot_by_step(a, t, d.numbers("theta" + std::to_string(i + 1)), step,
                 black(styles[i], "θ<sub>" + std::to_string(i + 1) + "</sub>"));
  a.set_ylabel("Angle [rad]").legend(plot::LegendLoc::UpperRight);

  plot::Axes& b = panel(0, 1);
  for (int i = 0; i < 3; ++i)
    plot_by_step(b, t, d.numbers("dtheta" + std::to_string(i + 1)), step,
                 black(styles[i], "θ̇<sub>" + std::to_string(i + 1) + "</sub>"));
  b.set_ylabel("Angular velocity [rad/s]").legend(plot::LegendLoc::UpperRight);

  const struct {
    const char* column;
    const char* label;
    int row, col, span;
  } singles[] = {{"energy", "Energy [J]", 1, 0, 1},
                 {"torque", "Knee torque <i>u</i><sub>K</sub> [N·m]", 1, 1, 1},
                 {"clearance", "Foot clearance [m]", 2, 0, 1},
                 {"hip_swing_com", "Hip–swing COM [m]", 2, 1, 1},
                 {"knee_angle", "θ<sub>3</sub> − θ<sub>2</sub> [rad]", 3, 0, 2}};
  for (const auto& s : singles) {
    plot::Axes& ax = panel(s.row, s.col, s.span);
    plot_by_step(ax, t, d.numbers(s.column), step, black(plot::LineStyle::Solid));
    ax.set_ylabel(s.label);
    if (std::string(s.column) == "clearance") ax.axhline(0.0, black(plot::LineStyle::Dotted));
    if (std::string(s.column) == "knee_angle")
      ax.set_title("Knee angle: flexion θ<sub>3</sub> − θ<sub>2</sub> ≥ 0 (printed as θ<sub>2</sub> − θ<sub>3</sub> in the paper)");
  }
  save_all(fig, out_base);
}

void fig11_render(const Spec& spec, const std::string& data_dir, const std::string& out_base) {
  const std::string path = data_dir + "/" + spec.id() + ".csv";
  const io::Dataset d = io::read_csv(path, 1);
  plot::Figure fig = make_figure(spec, 1, 1, io::read_sidecar(path));
  fig.set_panel_labels(plot::PanelLabels::None);
  plot::Axes& ax = fig.add_panel(0, 0);
  std::vector<WalkerPose> poses = io::read_poses(d);
  // Start the diagram at x = 0: the walk has travelled some 60 m by then.
  const double x0 = poses.front().legs[0].foot_centre.x;
  for (auto& p : poses)
    for (auto& l : p.legs)
      for (Vec2* v : {&l.hip, &l.knee, &l.foot_centre}) v->x -= x0;
  plot::draw_sticks(ax, poses, {.line_width = 0.5, .show_masses = false});
  ax.set_xlabel("<i>x</i> [m]").set_ylabel("<i>z</i> [m]").set_margin(0.02);
  save_all(fig, out_base);
}

}  // namespace kneewalk::figures
