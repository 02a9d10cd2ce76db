// Rough ground: the gait sensitivity norm to the ground height along the A_m and δ
// families, and log10 MFPT versus σ (Monte Carlo with its 95 % interval, Markov chain as lines),
// each for the three foot radii.
#include <cmath>
#include <cstdio>
#include <limits>

#include <nlohmann/json.hpp>

#include "draw/figure_render.hpp"

namespace kneewalk::figures {

namespace {
const plot::Color kRadiusColor[] = {plot::palette::blue, plot::palette::vermillion, plot::palette::green};

std::string radius_label(double R) {
  char s[48];
  std::snprintf(s, sizeof s, "<i>R</i> = %.2f m", R);
  return s;
}
}  // namespace

void gsn_render(const Spec& spec, const std::string& data_dir, const std::string& out_base) {
  const std::string path = dataset_path(data_dir, spec.id());
  const io::Dataset d = io::read_csv(path, 1);
  const nlohmann::json side = io::read_sidecar(path);
  plot::Figure fig = make_figure(spec, 1, 2, side);
  const auto R = d.numbers("R"), value = d.numbers("value"), gsn = d.numbers("gsn_h"), ok = d.numbers("converged");
  const auto family = d.strings("family");
  const auto radii = side.at("radii").get<std::vector<double>>();
  const char* names[] = {"Am", "delta"};
  const char* xlabels[] = {"<i>A</i><sub>m</sub> [rad]", "δ [s]"};
  for (int p = 0; p < 2; ++p) {
    plot::Axes& ax = fig.add_panel(0, p);
    for (std::size_t k = 0; k < radii.size() && k < 3; ++k) {
      std::vector<double> x, y;
      for (std::size_t r = 0; r < d.rows(); ++r)
        if (family[r] == names[p] && R[r] == radii[k] && ok[r] == 1.0) {
          x.push_back(value[r]);
          y.push_back(gsn[r]);
        }
      ax.plot(x, y,
              {.color = kRadiusColor[k],
               .width = 1.0,
               .marker = plot::Marker::Circle,
               .marker_size = 3.0,
               .label = p == 0 ? radius_label(radii[k]) : ""});
    }
    ax.set_xlabel(xlabels[p]);
    if (p == 0) {
      ax.set_ylabel("GSN to ground height [per m]");
      ax.legend(legend_loc(spec));
    }
  }
  save_all(fig, out_base);
}

void mfpt_render(const Spec& spec, const std::string& data_dir, const std::string& out_base) {
  const std::string path = dataset_path(data_dir, spec.id());
  const io::Dataset d = io::read_csv(path, 1);
  const nlohmann::json side = io::read_sidecar(path);
  plot::Figure fig = make_figure(spec, 1, 2, side);
  plot::Axes& ax = fig.add_panel(0, 0);
  const auto R = d.numbers("R"), sigma = d.numbers("sigma"), mfpt = d.numbers("mfpt"), lo = d.numbers("lo"),
             hi = d.numbers("hi"), markov = d.numbers("markov_from_gait"), qsd = d.numbers("markov_mfpt"),
             falls = d.numbers("falls");
  const auto radii = side.at("radii").get<std::vector<double>>();
  for (std::size_t k = 0; k < radii.size() && k < 3; ++k) {
    std::vector<double> x, y, xm, ym, xq, yq;
    for (std::size_t r = 0; r < d.rows(); ++r) {
      if (R[r] != radii[k]) continue;
      const double s_mm = 1e3 * sigma[r];
      if (falls[r] > 0) {
        x.push_back(s_mm);
        y.push_back(std::log10(mfpt[r]));
        const double top = std::isfinite(hi[r]) ? hi[r] : mfpt[r];
        const double bar_x[] = {s_mm, s_mm}, bar_y[] = {std::log10(lo[r]), std::log10(top)};
        ax.plot(bar_x, bar_y, {.color = kRadiusColor[k], .width = 0.8});
      }
      if (std::isfinite(markov[r]) && markov[r] > 0) {
        xm.push_back(s_mm);
        ym.push_back(std::log10(markov[r]));
      }
      if (std::isfinite(qsd[r]) && qsd[r] > 0) {
        xq.push_back(s_mm);
        yq.push_back(std::log10(qsd[r]));
      }
    }
    ax.scatter(x, y,
               {.color = kRadiusColor[k],
                .marker = plot::Marker::Circle,
                .marker_size = 4.0,
                .label = radius_label(radii[k])});
    // The chain's two lines are named once: their colour is the radius's.
    ax.plot(xm, ym,
            {.color = kRadiusColor[k],
             .width = 1.0,
             .line = plot::LineStyle::Dashed,
             .label = k == 0 ? "chain, from the gait" : ""});
    ax.plot(xq, yq,
            {.color = kRadiusColor[k],
             .width = 0.8,
             .line = plot::LineStyle::Dotted,
             .label = k == 0 ? "chain, 1/(1 − λ<sub>2</sub>)" : ""});
  }
  ax.set_xlabel("Terrain σ [mm]").set_ylabel("log<sub>10</sub> MFPT [steps]");
  ax.legend(legend_loc(spec));

  // (b) The nominal gait against the one of least specific resistance, Monte Carlo.
  const io::Dataset t = io::read_csv(dataset_path(data_dir, spec.id(), "_tradeoff"), 1);
  plot::Axes& bx = fig.add_panel(0, 1);
  const auto ts = t.numbers("sigma"), tm = t.numbers("mfpt"), tlo = t.numbers("lo"), thi = t.numbers("hi"),
             tmu = t.numbers("mu"), tfalls = t.numbers("falls");
  const char* names[] = {"nominal", "optimal"};
  const char* titles[] = {"nominal gait", "least-μ gait"};
  for (int k = 0; k < 2; ++k) {
    std::vector<double> x, y;
    double mu = 0.0;
    for (std::size_t r = 0; r < t.rows(); ++r) {
      if (t.cell(r, 0) != names[k]) continue;
      mu = tmu[r];
      if (!(tfalls[r] > 0)) continue;
      const double s_mm = 1e3 * ts[r];
      x.push_back(s_mm);
      y.push_back(std::log10(tm[r]));
      const double top = std::isfinite(thi[r]) ? thi[r] : tm[r];
      const double bar_x[] = {s_mm, s_mm}, bar_y[] = {std::log10(tlo[r]), std::log10(top)};
      bx.plot(bar_x, bar_y, {.color = kRadiusColor[2 * k], .width = 0.8});
    }
    char label[96];
    std::snprintf(label, sizeof label, "%s, μ = %.4f", titles[k], mu);
    bx.plot(x, y,
            {.color = kRadiusColor[2 * k],
             .width = 1.0,
             .marker = plot::Marker::Circle,
             .marker_size = 3.0,
             .label = label});
  }
  bx.set_xlabel("Terrain σ [mm]").set_ylabel("log<sub>10</sub> MFPT [steps]");
  bx.legend(legend_loc(spec));
  save_all(fig, out_base);
}

}  // namespace kneewalk::figures
