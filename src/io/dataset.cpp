#include "io/dataset.hpp"

#include "io/build_info.hpp"
#include "io/stdout.hpp"

#include <cerrno>
#include <iostream>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <Eigen/Core>
#include <boost/version.hpp>
#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"

namespace kneewalk::io {

Dataset::Dataset(std::vector<std::string> columns) : columns_(std::move(columns)) {}

void Dataset::add_row(std::vector<std::string> cells) {
  if (cells.size() != columns_.size())
    throw std::invalid_argument("dataset row has " + std::to_string(cells.size()) + " cells, expected " +
                                std::to_string(columns_.size()));
  cells_.push_back(std::move(cells));
}

std::size_t Dataset::index(const std::string& column) const {
  for (std::size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i] == column) return i;
  throw std::runtime_error("dataset has no column '" + column + "'");
}

std::vector<double> Dataset::numbers(const std::string& column) const {
  const std::size_t c = index(column);
  std::vector<double> out;
  out.reserve(cells_.size());
  for (std::size_t r = 0; r < cells_.size(); ++r) {
    const std::string& s = cells_[r][c];
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0')
      throw std::runtime_error("column '" + column + "' row " + std::to_string(r + 1) + ": not a number: '" + s + "'");
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> Dataset::strings(const std::string& column) const {
  const std::size_t c = index(column);
  std::vector<std::string> out;
  for (const auto& row : cells_) out.push_back(row[c]);
  return out;
}

std::string number(double v) {
  if (v == 0.0) return "0";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

namespace {

// RFC 4180 quoting, only where a cell needs it (text labels), so numeric tables keep their bytes.
std::string csv_cell(const std::string& cell) {
  if (cell.find_first_of("\n\r") != std::string::npos)
    throw std::invalid_argument("dataset cell holds a line break: '" + cell + "'");
  if (cell.find_first_of(",\"") == std::string::npos) return cell;
  std::string out = "\"";
  for (char ch : cell) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

// Splits one CSV line; nullopt on an unterminated quote.
std::optional<std::vector<std::string>> split_csv(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted) {
      if (ch != '"')
        cells.back() += ch;
      else if (i + 1 < line.size() && line[i + 1] == '"')
        cells.back() += '"', ++i;
      else
        quoted = false;
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      cells.emplace_back();
    } else {
      cells.back() += ch;
    }
  }
  if (quoted) return std::nullopt;
  return cells;
}

}  // namespace

void write_dataset(const std::string& path, const Dataset& data, nlohmann::json meta) {
  // One set, the CSV (the Makefile's target) renamed last: never a new CSV beside an old sidecar.
  FileSet set;
  add_dataset(set, path, data, std::move(meta));
  set.commit();
}

void add_dataset(FileSet& set, const std::string& path, const Dataset& data, nlohmann::json meta) {
  std::ostringstream csv;
  for (std::size_t i = 0; i < data.columns().size(); ++i) csv << (i ? "," : "") << csv_cell(data.columns()[i]);
  csv << '\n';
  for (std::size_t r = 0; r < data.rows(); ++r) {
    for (std::size_t c = 0; c < data.columns().size(); ++c) csv << (c ? "," : "") << csv_cell(data.cell(r, c));
    csv << '\n';
  }
  if (is_stdout(path)) return write_stdout(csv.str());  // the CSV alone (io/stdout.hpp)
  meta["provenance"] = provenance();
  meta["data"] = path.substr(path.find_last_of('/') + 1);
  set.add(path + ".json", meta.dump(2) + "\n");
  set.add(path, csv.str());
}

DatasetWriter::DatasetWriter(const std::string& path, const std::vector<std::string>& columns)
    : path_(path), width_(columns.size()), csv_(path) {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i) buffer_ += ',';
    buffer_ += csv_cell(columns[i]);
  }
  buffer_ += '\n';
}

void DatasetWriter::add_row(std::span<const double> values) {
  if (values.size() != width_) throw std::invalid_argument("add_row: one value per column");
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) buffer_ += ',';
    buffer_ += number(values[i]);
  }
  buffer_ += '\n';
  if (buffer_.size() > (1u << 20)) flush();
}

void DatasetWriter::flush() {
  csv_.write(buffer_);
  buffer_.clear();
}

void DatasetWriter::commit(nlohmann::json meta) {
  flush();
  if (is_stdout(path_)) return csv_.commit();  // the CSV alone (io/stdout.hpp)
  meta["provenance"] = provenance();
  meta["data"] = path_.substr(path_.find_last_of('/') + 1);
  FileSet set;
  set.add(path_ + ".json", meta.dump(2) + "\n");
  set.add(std::move(csv_));
  set.commit();
}

Dataset read_csv(const std::string& path, std::size_t min_rows) {
  std::ifstream file;  // "-": standard input
  if (path != "-") file.open(path);
  std::istream& in = path == "-" ? std::cin : file;
  if (!in) throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
  std::string line;
  // Windows line ends are accepted: the \r would otherwise stick to the last column's name.
  auto getline = [&](std::istream& is, std::string& l) -> std::istream& {
    std::getline(is, l);
    if (!l.empty() && l.back() == '\r') l.pop_back();
    return is;
  };
  auto split = [&](int n) {
    auto cells = split_csv(line);
    if (!cells) throw std::runtime_error(path + ":" + std::to_string(n) + ": unterminated quoted cell");
    return *cells;
  };
  if (!getline(in, line) || line.empty()) throw std::runtime_error(path + ": empty file, no header");
  Dataset d(split(1));
  for (int n = 2; getline(in, line); ++n) {
    if (line.empty()) continue;
    auto cells = split(n);
    if (cells.size() != d.columns().size())
      throw std::runtime_error(path + ":" + std::to_string(n) + ": " + std::to_string(cells.size()) +
                               " cells, expected " + std::to_string(d.columns().size()));
    d.add_row(std::move(cells));
  }
  if (d.rows() < min_rows)
    throw std::runtime_error(path + ": " + std::to_string(d.rows()) + " data rows, at least " +
                             std::to_string(min_rows) + " needed");
  return d;
}

nlohmann::json read_sidecar(const std::string& data_path) {
  std::ifstream in(data_path + ".json");
  if (!in) throw std::runtime_error("cannot read " + data_path + ".json: " + std::strerror(errno));
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(data_path + ".json: malformed JSON: " + e.what());
  }
}

nlohmann::json provenance() {
  return {{"commit", build::commit()},
          {"version", build::version()},
          {"compiler", std::string("g++ ") + __VERSION__},
          {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                        std::to_string(EIGEN_MINOR_VERSION)},
          {"boost", std::to_string(BOOST_VERSION / 100000) + "." + std::to_string(BOOST_VERSION / 100 % 1000)}};
}

}  // namespace kneewalk::io
