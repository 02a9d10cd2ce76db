// Fig. 2: the optimal pumping cycle, drawn from its computed path.
#include <cmath>
#include <utility>
#include <nlohmann/json.hpp>

#include "draw/figure_render.hpp"

namespace kneewalk::figures {

namespace {

// A labelled point: the label's `anchor` side sits at the point (Anchor::Right puts the label
// to its left), held a few points clear of it, unless that place crosses a curve.
struct Mark {
  const char* name;
  double x, y;
  plot::Anchor anchor;
};

void mark_points(plot::Axes& ax, const std::vector<Mark>& marks) {
  std::vector<double> xs, ys;
  for (const Mark& m : marks) {
    xs.push_back(m.x);
    ys.push_back(m.y);
    ax.text(m.x, m.y, std::string("<i>") + m.name + "</i>", {.anchor = m.anchor, .avoid = true, .gap = 2.5});
  }
  ax.scatter(xs, ys, {.color = plot::palette::black, .marker = plot::Marker::Circle, .marker_size = 3.0});
}

}  // namespace

void fig02_render(const Spec& spec, const std::string& data_dir, const std::string& out_base) {
  const std::string path = dataset_path(data_dir, spec.id());
  const io::Dataset d = io::read_csv(path, 1);
  const nlohmann::json meta = io::read_sidecar(path);
  plot::Figure fig = make_figure(spec, 1, 3, meta);
  const plot::SeriesStyle line{.color = plot::palette::black, .width = 1.0};
  const plot::SeriesStyle guide{.color = plot::palette::grey, .width = 0.5, .line = plot::LineStyle::Dotted};
  const auto t = d.numbers("t"), theta = d.numbers("theta"), dtheta = d.numbers("dtheta");
  const auto x = d.numbers("x"), z = d.numbers("z"), energy = d.numbers("energy");
  const nlohmann::json& pt = meta["points"];
  auto get = [&](const char* p, const char* key) { return pt[p][key].get<double>(); };
  const double L = meta["l_long"], S = meta["l_short"];

  // (a) The path of the mass: long arc, radial shortening at the bottom, short arc, radial
  // lengthening at rest. Dotted: the rod at A and at D–E, and the circles of both lengths.
  plot::Axes& a = fig.add_panel(0, 0);
  std::vector<double> cx, cz, sx, sz;
  for (int i = 0; i <= 64; ++i) {
    const double th = -0.9 + 1.8 * i / 64;
    cx.push_back(L * std::sin(th)), cz.push_back(-L * std::cos(th));
    sx.push_back(S * std::sin(th)), sz.push_back(-S * std::cos(th));
  }
  a.plot(cx, cz, guide);
  a.plot(sx, sz, guide);
  auto rod = [&](double th) {
    const double rx[] = {0.0, L * std::sin(th)}, rz[] = {0.0, -L * std::cos(th)};
    a.plot(rx, rz, guide);
  };
  rod(get("A", "theta"));
  rod(get("D", "theta"));
  a.plot(x, z, line);
  const double pivot[] = {0.0};
  a.scatter(pivot, pivot, {.color = plot::palette::black, .marker = plot::Marker::Triangle, .marker_size = 5.0});
  auto at = [&](const char* p) {
    return std::pair{get(p, "length") * std::sin(get(p, "theta")), -get(p, "length") * std::cos(get(p, "theta"))};
  };
  const auto [xa, za] = at("A");
  const auto [xb, zb] = at("B");
  const auto [xc, zc] = at("C");
  const auto [xd, zd] = at("D");
  const auto [xe, ze] = at("E");
  mark_points(a, {{"A", xa, za, plot::Anchor::Right},
                  {"B", xb, zb, plot::Anchor::Top},
                  {"C", xc, zc, plot::Anchor::BottomRight},
                  {"D", xd, zd, plot::Anchor::BottomRight},
                  {"E", xe, ze, plot::Anchor::Left}});
  a.set_xlim(-0.85 * L, 0.85 * L).set_ylim(-1.15 * L, 0.12 * L).set_equal_aspect(true);
  a.set_xlabel("<i>x</i> [m]").set_ylabel("<i>z</i> [m]");

  // (b) Phase plane: θ̇ jumps by (l_long/l_short)² at B → C; D and E are the same point.
  plot::Axes& b = fig.add_panel(0, 1);
  b.plot(theta, dtheta, line);
  b.axhline(0.0, guide);
  mark_points(b, {{"A", get("A", "theta"), 0.0, plot::Anchor::BottomRight},
                  {"B", 0.0, get("B", "dtheta"), plot::Anchor::Left},
                  {"C", 0.0, get("C", "dtheta"), plot::Anchor::BottomRight},
                  {"D, E", get("D", "theta"), 0.0, plot::Anchor::BottomLeft}});
  // Room beside the outer points for their labels.
  const double span = get("D", "theta") - get("A", "theta");
  b.set_xlim(get("A", "theta") - 0.15 * span, get("D", "theta") + 0.25 * span).set_margin(0.08);
  b.set_xlabel("θ [rad]").set_ylabel("θ̇ [rad/s]");

  // (c) Energy: constant on each arc, up at B → C, down by less at D → E.
  plot::Axes& c = fig.add_panel(0, 2);
  c.plot(t, energy, line);
  mark_points(c, {{"A", 0.0, get("A", "energy"), plot::Anchor::BottomLeft},
                  {"B", get("B", "t"), get("B", "energy"), plot::Anchor::TopLeft},
                  {"C", get("C", "t"), get("C", "energy"), plot::Anchor::BottomRight},
                  {"D", get("D", "t"), get("D", "energy"), plot::Anchor::BottomRight},
                  {"E", get("E", "t"), get("E", "energy"), plot::Anchor::TopRight}});
  c.set_xlabel("Time [s]").set_ylabel("Total mechanical energy [J]");
  c.set_margin(0.1);
  save_all(fig, out_base);
}

}  // namespace kneewalk::figures
