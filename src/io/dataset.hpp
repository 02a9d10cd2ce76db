#pragma once
// Datasets: the hand-off between computation and rendering. A CSV table plus a JSON sidecar
// (<file>.json) with the parameters that made it and provenance (commit, versions).
// Numbers are written with 17 significant digits so the bytes depend on the values only.
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "io/atomic_file.hpp"

namespace kneewalk::io {

class Dataset {
 public:
  Dataset() = default;
  explicit Dataset(std::vector<std::string> columns);

  void add_row(std::vector<std::string> cells);  // throws std::invalid_argument on a width mismatch
  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return cells_.size(); }
  const std::string& cell(std::size_t row, std::size_t col) const { return cells_[row][col]; }

  // Column by name; throws std::runtime_error naming the column when absent or not numeric.
  std::size_t index(const std::string& column) const;
  std::vector<double> numbers(const std::string& column) const;
  std::vector<std::string> strings(const std::string& column) const;

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<std::string>> cells_;
};

std::string number(double v);  // shortest round-trip text: "%.17g", with -0 written as 0

// Writes path (CSV) and path + ".json" (meta plus "provenance"), each atomically.
void write_dataset(const std::string& path, const Dataset& data, nlohmann::json meta);
// The same two files, written to temporaries of `set` and renamed with the rest of it (the CSV
// after the sidecar); standard output gets the CSV alone, at once.
void add_dataset(FileSet& set, const std::string& path, const Dataset& data, nlohmann::json meta);

// A numeric dataset too large to hold as text (a long trajectory): rows stream into the CSV's
// temporary as they come; commit() writes the sidecar and renames both as write_dataset does.
// Uncommitted, nothing is left behind.
class DatasetWriter {
 public:
  DatasetWriter(const std::string& path, const std::vector<std::string>& columns);
  void add_row(std::span<const double> values);  // one number per column
  void commit(nlohmann::json meta);

 private:
  void flush();
  std::string path_;
  std::size_t width_;
  TempFile csv_;
  std::string buffer_;
};
// Throws std::runtime_error naming the file (and line) when unreadable or malformed, or when
// it holds fewer than `min_rows` data rows (renderers ask for what they index).
Dataset read_csv(const std::string& path, std::size_t min_rows = 0);
nlohmann::json read_sidecar(const std::string& data_path);

nlohmann::json provenance();  // commit, version, compiler, library versions

}  // namespace kneewalk::io
