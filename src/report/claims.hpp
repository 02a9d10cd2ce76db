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

// A reproduction compares a printed statement with an independent computation; a consistency
// check holds by construction (a quantity computed from the printed value itself, an identity
// of the model) and shows only that the machinery is sound. The report counts them apart.
enum class ClaimKind { Reproduction, Consistency };

struct Claim {
  std::string id, where, claim, printed, dataset, field, check, explanation;
  ClaimKind kind = ClaimKind::Reproduction;
  std::vector<double> value;  // printed value (close) or bound (less, greater)
  double tolerance = 0.0;
  std::string tolerance_basis;             // why the tolerance is what it is (required for close)
  Verdict expected = Verdict::Reproduced;  // CI fails when a claim does worse than this
};

struct ClaimResult {
  Claim claim;
  std::optional<nlohmann::json> ours;  // the measured value, when the dataset exists
  std::string ours_text, difference;
  Verdict verdict = Verdict::NotComputed;
  // The claim's explanation with each placeholder filled from the data ("–" where a sidecar it
  // reads is not built); `judge`, which sees no sidecar, carries the text as written.
  std::string explanation;
};

// A number an explanation reads from the data, so that the text follows the data it explains:
//   {/pointer}            the value at a JSON pointer into the claim's own dataset's sidecar
//   {fig13:/pointer}      the same in another dataset's sidecar
//   {/pointer|dist 0.31}  the distance |value − 0.31| (e.g. to the printed value)
//   {/pointer:.2}         printed with two decimals (without it, as `format` prints numbers)
// `|dist` comes before `:.N` when a placeholder has both.
struct Placeholder {
  std::size_t begin = 0, length = 0;  // where it stands in the text, braces included
  std::string dataset;                // empty: the claim's own
  std::string pointer;
  std::optional<double> distance_from;
  int decimals = -1;  // -1: as `format` prints numbers
};

// The placeholders of a text in order. Throws std::invalid_argument naming the malformed one
// (an unclosed or stray brace, an unknown operation, a pointer that does not start with '/').
std::vector<Placeholder> placeholders(const std::string& text);

// A table the report shows beside the claims (e.g. the basin ball under each reading): the
// rows are the objects of a JSON array in a dataset's sidecar, the columns their keys.
struct ReportTable {
  std::string id, title, note, dataset, field;
  std::vector<std::string> columns, headers;
};

struct ClaimsFile {
  std::vector<Claim> claims;
  std::vector<ReportTable> tables;
  // The decimal numbers an explanation may write out rather than read from the data (printed
  // values, the setup's parameters), exactly as written: a new static number is caught by test.
  std::vector<std::string> explanation_literals;
};

// Throws std::runtime_error naming the file and claim on malformed entries.
ClaimsFile load_claims_file(const std::string& path);
std::vector<Claim> load_claims(const std::string& path);

// The verdict on a given value of "ours" (the JSON the claim's field holds; null: none found).
ClaimResult judge(const Claim& c, const nlohmann::json& ours);

// Reads <data_dir>/<dataset>.csv.json and the field (a JSON pointer, e.g. /fixed_point_state),
// and fills the explanation's placeholders from the sidecars they name. Not computed when any
// of those sidecars is not built; throws std::runtime_error naming the file, the pointer and the
// claim when a built sidecar lacks the field or a placeholder's value.
ClaimResult evaluate(const Claim& c, const std::string& data_dir);

// Short text of a JSON value as the report prints it (numbers to 5 significant digits).
std::string format(const nlohmann::json& j);

}  // namespace kneewalk::figures
