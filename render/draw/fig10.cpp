// Figs. 10 and 11: the steady gait's time histories and its stick diagram.
#include <algorithm>
#include <cstdio>
#include <span>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "draw/figure_render.hpp"
#include "io/pose_table.hpp"
#include "plot/stick.hpp"

namespace kneewalk::figures {

void fig10_render(const Spec& spec, const std::string& data_dir, const std::string& out_base) {
  const std::string path = dataset_path(data_dir, spec.id());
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
  a.set_ylabel("Angle [rad]").legend();

  plot::Axes& b = panel(0, 1);
  for (int i = 0; i < 3; ++i)
    plot_by_step(b, t, d.numbers("dtheta" + std::to_string(i + 1)), step,
                 black(styles[i], "θ̇<sub>" + std::to_string(i + 1) + "</sub>"));
  b.set_ylabel("Angular velocity [rad/s]").legend();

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
      ax.set_title(
          "Knee angle: flexion θ<sub>3</sub> − θ<sub>2</sub> ≥ 0 (printed as θ<sub>2</sub> − θ<sub>3</sub> in the paper)");
  }
  save_all(fig, out_base);
}

void fig11_render(const Spec& spec, const std::string& data_dir, const std::string& out_base) {
  const std::string path = dataset_path(data_dir, spec.id());
  const io::Dataset d = io::read_csv(path, 1);
  std::vector<WalkerPose> poses = io::read_poses(d);
  if (poses.empty()) throw std::runtime_error(path + ": no postures");
  // Soles a little shorter than Fig. 1's (±0.35 rad about the shank's line): R = 0.5 m feet are
  // as wide as a step, and whole ones would make each posture twice as wide.
  const plot::StickStyle base{.line_width = 0.7,
                              .show_masses = false,
                              .mass_size = 2.2,
                              .sole_only = true,
                              .sole_half_span = 0.35,
                              .hip_path = true};
  // Postures side by side at one spacing, in time order, wrapped onto plot.stick_rows rows: none
  // overprints the next and each keeps its place in time. plot.stick_shift sets the spacing.
  const double dx =
      spec.has("plot.stick_shift") ? spec.number("plot.stick_shift") : plot::spacing_apart(poses, 0.05, base);
  const std::size_t n_rows = std::min<std::size_t>(spec.integer("plot.stick_rows", 2), poses.size());
  const std::size_t per_row = (poses.size() + n_rows - 1) / n_rows;
  double width = 0.0, height = 0.0;
  std::vector<std::vector<WalkerPose>> rows;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (i % per_row == 0) rows.emplace_back();
    rows.back().push_back(poses[i]);
  }
  for (auto& row : rows) {
    const double x0 = plot::pose_extent(row.front(), base).lo;
    for (std::size_t k = 0; k < row.size(); ++k)
      for (auto& l : row[k].legs) {
        for (Vec2* v : {&l.hip, &l.knee, &l.foot_centre}) v->x += dx * static_cast<double>(k) - x0;
        height = std::max(height, l.hip.z);
      }
    width = std::max(width, plot::pose_extent(row.back(), base).hi);
  }
  plot::Figure fig = make_figure(spec, static_cast<int>(rows.size()), 1, io::read_sidecar(path));
  fig.set_panel_labels(plot::PanelLabels::None);
  const double t0 = poses.front().t;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    plot::Axes& ax = fig.add_panel(static_cast<int>(r), 0);
    // One stick artist per step in the row: the hip path breaks at heel strike, where the
    // legs exchange (the dashed support leg becomes the solid swing leg).
    for (std::size_t from = 0; from < rows[r].size();) {
      std::size_t to = from;
      while (to < rows[r].size() && rows[r][to].step == rows[r][from].step) ++to;
      plot::StickStyle style = base;
      style.show_ground = from == 0;
      plot::draw_sticks(ax, std::span(rows[r]).subspan(from, to - from), style);
      from = to;
    }
    // Every row at one scale from the left edge; room below the ground for the times.
    ax.set_equal_aspect(true, plot::Anchor::BottomLeft);
    ax.set_xlim(-0.01 * width, 1.01 * width).set_ylim(-0.22 * height, 1.03 * height);
    ax.show_xaxis(false).show_yaxis(false).set_frame(plot::Frame::None);
    // Each posture's time after the first, under it.
    for (const WalkerPose& p : rows[r]) {
      char when[16];
      std::snprintf(when, sizeof when, "%.1f", p.t - t0);
      ax.text(p.legs[0].hip.x, 0.0, when,
              {.size = 5.5, .color = plot::palette::grey, .anchor = plot::Anchor::Top, .avoid = true, .gap = 1.5});
    }
  }
  save_all(fig, out_base);
}

}  // namespace kneewalk::figures
