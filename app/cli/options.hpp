#pragma once
// Command-line options shared by the subcommands: the conventions every command follows (where
// the output goes, threads, quiet, JSON, deprecated spellings), and the model and reference
// parameters.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "analysis/dfc.hpp"
#include "io/stdout.hpp"
#include "model/fields.hpp"
#include "model/params.hpp"
#include "sim/walker.hpp"

namespace kneewalk::cli {

using ModelOptions = sim::WalkerInputs;

// ---- Conventions ----
// The help words of the flags many commands share, written once: a flag reads the same on
// every command that has it (tests/cli/conventions_test.cpp checks every --help).
namespace help {
inline constexpr const char* kJobs = "worker threads (0 or absent: $KNEEWALK_THREADS, else all cores)";
inline constexpr const char* kQuiet = "no progress bar (one is drawn only when standard error is a terminal)";
inline constexpr const char* kJson = "print the result as one JSON object (schemas in docs/schemas/)";
inline constexpr const char* kDataset =
    "output dataset, a .csv file with its .json sidecar beside it; '-' or /dev/stdout: the CSV alone "
    "on standard output (no sidecar; the summary then goes to standard error)";
inline constexpr const char* kResult =
    "write what the command prints to this file instead (a .json name with --json); '-': standard output";
inline constexpr const char* kDirectory = "output directory";
inline constexpr const char* kVideo = "output video file, .mp4 (H.264)";
inline constexpr const char* kFigure = "output path without extension: writes PATH.png, PATH.pdf and PATH.svg";
inline constexpr const char* kSpec =
    "spec file (TOML), relative to the working directory; default: the project's own (see above)";
inline constexpr const char* kDataDir = "data directory (datasets with their sidecars)";
inline constexpr const char* kCi = "apply the spec's [ci] table: the reduced resolutions CI runs";
inline constexpr const char* kSteps = "number of steps to walk";
inline constexpr const char* kInit = "post-impact start th1,dth1,dth2 (default: the gait's fixed point)";
inline constexpr const char* kSeed = "seed of the random numbers (terrain heights; optimize: its starts)";
inline constexpr const char* kShard =
    "I/N: compute only items i with i mod N = I (0-based; grid points or walks), merged later by basin-merge or "
    "mfpt-merge";
inline constexpr const char* kMaxSteps = "the most steps walked from a start before it counts as not settling";
inline constexpr const char* kCaptureTol = "relative distance to the fixed point that counts as converged";
}  // namespace help

// What a command's -o/--out names; its check refuses a name of another kind in one line.
enum class Output { Dataset, Result, Directory, Video, Figure };

// -o,--out with the help words of its kind. Not marked required: a deprecated alias may give
// the value instead, so commands that need it call require_out().
CLI::Option* add_out(CLI::App& app, std::string& out, Output kind);
void require_out(const std::string& out);  // throws CLI::RequiredError("--out") when empty
// Checks `path` against what the command writes ("video --out t.gif" is refused): `json` is
// the --json flag for Output::Result. Throws CLI::ValidationError naming the option.
void check_out(const std::string& path, Output kind, bool json = false, const std::string& option = "--out");

// -j,--jobs (0 to 1024), with --threads kept as a deprecated alias.
void add_jobs(CLI::App& app, int& threads);
// --seed: exactly the unsigned 64-bit integers, so that -1, 2^64 or 1e23 are refused rather
// than saturated into another seed.
CLI::Option* add_seed(CLI::App& app, std::uint64_t& seed);
// -q,--quiet and --json, in the shared words.
void add_quiet(CLI::App& app, bool& quiet);
void add_json(CLI::App& app, bool& json);

// An old spelling kept for one release: stores into `target` like the new option, and warns on
// standard error "kneewalk: warning: OLD is deprecated, use NEW" when given. Listed in --help
// under "Deprecated aliases".
template <class T>
CLI::Option* add_stale_alias(CLI::App& app, const std::string& old_name, const std::string& new_name, T& target) {
  const std::string warning = "kneewalk: warning: " + old_name + " is deprecated, use " + new_name + "\n";
  return app.add_option(old_name, target, "deprecated alias of " + new_name)
      ->group("Deprecated aliases")
      ->each([warning](const std::string&) { std::fputs(warning.c_str(), stderr); });
}
// -o,--out plus the stale --csv alias (the dataset commands' old spelling).
CLI::Option* add_dataset_out(CLI::App& app, std::string& out);

// '-', /dev/stdout, /proc/self/fd/1, /dev/fd/1: the output goes to standard output.
bool is_stdout(const std::string& path);
// Where a command's human summary goes: standard error when its data goes to standard output.
std::FILE* summary_stream(const std::string& data_out);
// `text` to `path` ('-', empty and the like: standard output), checked: a failed write throws.
void emit(const std::string& path, std::string_view text);
// What `print` writes to its stream, as a string (for emit).
std::string printed(const std::function<void(std::FILE*)>& print);
// {"run_s": seconds} to PATH.timing.json beside the file `out` names (PATH: `out` without its
// extension), as a figure stage's timing file: the results themselves carry no wall-clock time,
// so two runs write the same bytes. Nothing for standard output or no output.
void record_run_time(const std::string& out, double seconds);

// Adds a flag per field of the model's tables (--am --t-set --delta, --m2 ... --gravity, the
// paper's symbols --Am --Tset ... --R --l --g as silent aliases) and --scuffing.
void add_model_options(CLI::App& app, ModelOptions& m);
// --scuffing ends-step|ignored, the one spelling of the switch on every command; its default
// is ends-step everywhere.
void add_scuffing_option(CLI::App& app, sim::Scuffing& s);
// The flag names of a field (fields.hpp names it by the paper's symbol): lower-case kebab-case
// first, the symbol after as a silent alias where it differs ("--foot-radius,--R", "--delta").
std::string flag_names(const std::string& symbol);
// The flag a study's config field is set by (study::FieldError names the field): "shard" ->
// "--shard", "max_steps" -> "--max-steps".
std::string flag_of(const std::string& field);

// --dfc-gain K [--dfc-state th1|dth1|dth2]: step-to-step delayed feedback control of A_m
// (analysis/dfc.hpp); absent or zero gain: no control.
struct DfcOptions {
  std::optional<double> gain;
  std::string state = "th1";
  std::optional<analysis::dfc::Control> control() const;
};
void add_dfc_options(CLI::App& app, DfcOptions& d);

// Checks an option's text against a ValueDomain (NaN and infinities are refused): the same words as
// the model's own validation and the spec files'.
CLI::Validator in(const ValueDomain& r);

// Exit status, the same for every command: 0 done, 1 the work failed, 2 a usage error.
inline constexpr int kExitFailure = 1, kExitUsage = 2;
inline constexpr const char* kExitFooter =
    "Exit status: 0 on success; 2 for a usage error (unknown command or option, an impossible "
    "option value); 1 when the work fails (a bad input file, I/O, a failed simulation).\n"
    "Outputs: -o/--out names where the output goes; '-' is standard output.\n"
    "Names: the paper's symbols (--Am --Tset --mH --R --l --g) are silent aliases of the kebab-case flags "
    "(--am --t-set --mh --foot-radius --leg-length --gravity); the spellings under 'Deprecated aliases' "
    "still work, warn, and go in the next release.";

// Parses "a,b,c" into three numbers (throws CLI::ValidationError naming the option).
Vec3 parse_triple(const std::string& text, const std::string& option);

}  // namespace kneewalk::cli
