#pragma once
// The compute stage of the figure pipeline: spec -> datasets under the data directory
// (<dir>/<id>.csv or <dir>/<id>_<part>.csv, each with its .json sidecar), each stage naming the
// files it writes through its figure's contract (dataset_path).
#include <functional>
#include <map>
#include <string>

#include "spec/figure_contract.hpp"
#include "spec/spec.hpp"
#include "study/progress.hpp"

namespace kneewalk::figures {

struct DataOptions {
  int threads = 0;           // 0: KNEEWALK_THREADS or all cores
  study::Progress progress;  // the studies' phases; empty: nobody listens (figure-data -q)
};

using DataFn = std::function<void(const Spec&, const std::string& data_dir, const DataOptions&)>;

// Per-figure compute functions (one source file each).
// Figs. 6, 7, 8 share the double-pendulum computation; each spec picks its window.
void double_pendulum_data(const Spec&, const std::string&, const DataOptions&);
void fig02_data(const Spec&, const std::string&, const DataOptions&);  // optimal pumping cycle
void fig04_data(const Spec&, const std::string&, const DataOptions&);  // telescopic gait (+ fig04_sticks)
void fig09_data(const Spec&, const std::string&, const DataOptions&);
void optimize_data(const Spec&, const std::string&, const DataOptions&);  // optimisation (paper/extra)
void fig15_data(const Spec&, const std::string&, const DataOptions&);     // basin of attraction
void basin3d_data(const Spec&, const std::string&, const DataOptions&);   // make basin3d
// Beyond the paper: orbit diagrams with the Newton cascade (orbit_am, orbit_delta), the
// delayed-feedback stability region and the controlled-versus-uncontrolled walk.
void orbit_data(const Spec&, const std::string&, const DataOptions&);
void dfc_region_data(const Spec&, const std::string&, const DataOptions&);
void dfc_compare_data(const Spec&, const std::string&, const DataOptions&);
void dfc_basin_data(const Spec&, const std::string&, const DataOptions&);  // the controlled basin, slice (b)
void gsn_data(const Spec&, const std::string&, const DataOptions&);        // rough ground
void mfpt_data(const Spec&, const std::string&, const DataOptions&);       // rough ground
void fig10_data(const Spec&, const std::string&, const DataOptions&);
void fig11_data(const Spec&, const std::string&, const DataOptions&);
void speed_radius_data(const Spec&, const std::string&, const DataOptions&);  // beyond the paper
// Schematics drawn from the models' kinematics (figures/schematic.hpp).
void fig01_data(const Spec&, const std::string&, const DataOptions&);  // kneed biped
void fig03_data(const Spec&, const std::string&, const DataOptions&);  // telescopic-leg biped
void fig05_data(const Spec&, const std::string&, const DataOptions&);  // double pendulum, one-link model
void fig16_data(const Spec&, const std::string&, const DataOptions&);  // geometry at heel strike
void fig12_data(const Spec&, const std::string&, const DataOptions&),
    fig13_data(const Spec&, const std::string&, const DataOptions&),
    fig14_data(const Spec&, const std::string&, const DataOptions&);

}  // namespace kneewalk::figures
