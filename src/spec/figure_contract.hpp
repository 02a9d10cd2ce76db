#pragma once
// Each figure's contract: the datasets its compute stage writes (<id>.csv, <id>_<part>.csv, each
// with its <file>.json sidecar), what each holds, and the top-level keys its sidecar publishes.
// The compute stages name the files they write through it, the renderers the files they read
// and the report the sources it links; tests/draw/contract_test.cpp checks every claim's
// dataset and field against it, so a dataset or a key is spelled in one place. It sits in the
// spec layer because compute, render and report all see that layer.
#include <string>
#include <vector>

namespace kneewalk::figures {

struct DatasetContract {
  std::string part;   // "" for <id>.csv, "_sticks" for <id>_sticks.csv
  std::string holds;  // what a row is
  // The sidecar's top-level keys, in key order, besides kWriterSidecarKeys.
  std::vector<std::string> sidecar_keys;
};

// The keys io::write_dataset adds to every sidecar: the dataset's file name and its provenance.
inline const std::vector<std::string> kWriterSidecarKeys{"data", "provenance"};

struct FigureContract {
  std::string id;
  std::string compute_source;             // the file defining its compute stage, e.g. src/compute/fig10_data.cpp
  std::string render_source;              // the file defining its render stage, e.g. render/draw/fig10.cpp
  std::vector<DatasetContract> datasets;  // the first is <id>.csv, the make target

  // Throws std::logic_error naming the figure and the part when the contract does not declare it.
  const DatasetContract& dataset(const std::string& part) const;
  // <id><part>, as claims and the report name a dataset.
  std::string dataset_name(const std::string& part) const;
};

// Every figure id (paper/specs/<id>.toml and paper/extra/<id>.toml), in id order.
const std::vector<FigureContract>& figure_contracts();
// Null for an id without a contract.
const FigureContract* find_figure_contract(const std::string& id);
// Throws std::logic_error naming the id when it has no contract.
const FigureContract& figure_contract(const std::string& id);

// <dir>/<id><part>.csv, for a part the figure's contract declares; throws std::logic_error
// otherwise, so a stage cannot write or read a dataset the contract does not name.
std::string dataset_path(const std::string& dir, const std::string& id, const std::string& part = "");

}  // namespace kneewalk::figures
