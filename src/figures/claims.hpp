#pragma once
// The paper's claims (paper/claims.toml) evaluated against our datasets. The same code serves
// the number tests and the report, so the two cannot disagree.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace kneewalk::figures {

enum class Verdict { Reproduced, DiffersExplained, NotReproduced, NotComputed };
std::string to_string(Verdict v);

struct Claim {
  std::string id, where, claim, printed, dataset, field, check, explanation;
  std::vector<double> value;  // printed value (close) or bound (less, greater)
  double tolerance = 0.0;
  Verdict expected = Verdict::Reproduced;  // CI fails when a claim does worse than this
};

struct ClaimResult {
  Claim claim;
  std::optional<nlohmann::json> ours;  // the measured value, when the dataset exists
  std::string ours_text, difference;
  Verdict verdict = Verdict::NotComputed;
};

// Throws std::runtime_error naming the file and claim on malformed entries.
std::vector<Claim> load_claims(const std::string& path);

// Reads <data_dir>/<dataset>.csv.json and the field (a JSON pointer, e.g. /fixed_point_state).
ClaimResult evaluate(const Claim& c, const std::string& data_dir);

}  // namespace kneewalk::figures
