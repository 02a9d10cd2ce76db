#pragma once
// The render stage of the figure pipeline: reads datasets written by the compute stage and
// writes <out_base>.png, .pdf and .svg. Renderers never call the simulator: they open their
// datasets through the figure's contract (dataset_path) and read what the compute stage found
// from the sidecars, the spec only for their own [plot] table.
#include <functional>
#include <map>
#include <string>

#include "spec/figure_contract.hpp"
#include "spec/spec.hpp"
#include "io/dataset.hpp"
#include "plot/figure.hpp"

namespace kneewalk::figures {

using RenderFn = std::function<void(const Spec&, const std::string& data_dir, const std::string& out_base)>;

// Figure sized by the spec's plot.size_mm, provenance (figure id, parameters, commit) attached.
plot::Figure make_figure(const Spec& spec, int rows, int cols, const nlohmann::json& sidecar);
// Writes out_base + .png/.pdf/.svg.
void save_all(const plot::Figure& fig, const std::string& out_base);
// The spec's plot.legend: a pinned place, "outside", or (absent, "best") where it covers no data.
plot::LegendLoc legend_loc(const Spec& spec);
// Called with every figure save_all writes, before it is written (tests read its geometry).
void set_figure_observer(std::function<void(const std::string& out_base, const plot::Figure&)> observer);
// "solid", "dashed", "dashdot", "dotted"; throws naming the spec on anything else.
plot::LineStyle line_style(const Spec& spec, const std::string& name);
// Plots y(t) one step at a time (rows grouped by `step`): the legs are exchanged at heel strike,
// so the curves must not be joined across it. The label goes to the legend once.
void plot_by_step(plot::Axes& ax, const std::vector<double>& t, const std::vector<double>& y,
                  const std::vector<double>& step, plot::SeriesStyle style);

void schematic_render(const Spec&, const std::string&, const std::string&);        // figs. 1, 3, 5, 16
void double_pendulum_render(const Spec&, const std::string&, const std::string&);  // figs. 6–8
void fig02_render(const Spec&, const std::string&, const std::string&);            // optimal pumping cycle
void fig04_render(const Spec&, const std::string&, const std::string&);            // telescopic gait
void fig09_render(const Spec&, const std::string&, const std::string&);
void fig15_render(const Spec&, const std::string&, const std::string&);     // + fig15_classes
void optimize_render(const Spec&, const std::string&, const std::string&);  // optimisation (paper/extra)
void gsn_render(const Spec&, const std::string&, const std::string&);       // rough ground
void mfpt_render(const Spec&, const std::string&, const std::string&);      // rough ground
void basin3d_render(const Spec&, const std::string&, const std::string&);   // make basin3d
// Beyond the paper: bifurcations and delayed feedback control.
void orbit_render(const Spec&, const std::string&, const std::string&);  // orbit_am, orbit_delta
void dfc_region_render(const Spec&, const std::string&, const std::string&);
void dfc_compare_render(const Spec&, const std::string&, const std::string&);
void dfc_basin_render(const Spec&, const std::string&, const std::string&);
void fig10_render(const Spec&, const std::string&, const std::string&);
void fig11_render(const Spec&, const std::string&, const std::string&);
void speed_radius_render(const Spec&, const std::string&, const std::string&);  // beyond the paper
void fig12_render(const Spec&, const std::string&, const std::string&),
    fig13_render(const Spec&, const std::string&, const std::string&),
    fig14_render(const Spec&, const std::string&, const std::string&);

}  // namespace kneewalk::figures
