#include "cli/options.hpp"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <numbers>
#include <sstream>
#include <nlohmann/json.hpp>

#include "io/atomic_file.hpp"
#include "io/stdout.hpp"
#include "model/kneed_biped.hpp"
#include "spec/knee_table_file.hpp"

namespace kneewalk::cli {

namespace {

const char* help_of(Output kind) {
  switch (kind) {
    case Output::Dataset: return help::kDataset;
    case Output::Result: return help::kResult;
    case Output::Directory: return help::kDirectory;
    case Output::Video: return help::kVideo;
    case Output::Figure: return help::kFigure;
  }
  return "";
}

std::string extension(const std::string& path) { return std::filesystem::path(path).extension().string(); }

// An empty name reads as "not given": the command would print its summary, write nothing and
// exit 0. Refused where it is typed.
const CLI::Validator kNamed(
    [](std::string& text) { return text.empty() ? std::string("an empty name: give a path") : std::string(); }, "");

}  // namespace

bool is_stdout(const std::string& path) { return io::is_stdout(path); }

std::FILE* summary_stream(const std::string& data_out) { return is_stdout(data_out) ? stderr : stdout; }

void emit(const std::string& path, std::string_view text) {
  if (path.empty() || is_stdout(path))
    io::write_stdout(text);
  else
    io::write_file_atomic(path, text);
}

void record_run_time(const std::string& out, double seconds) {
  if (out.empty() || is_stdout(out)) return;
  std::filesystem::path timing(out);
  timing.replace_extension(".timing.json");
  io::write_file_atomic(timing.string(), nlohmann::json{{"run_s", seconds}}.dump() + "\n");
}

std::string printed(const std::function<void(std::FILE*)>& print) {
  char* text = nullptr;
  std::size_t size = 0;
  std::FILE* f = open_memstream(&text, &size);
  if (!f) throw std::bad_alloc();
  print(f);
  std::fclose(f);
  std::string out(text, size);
  std::free(text);
  return out;
}

CLI::Option* add_out(CLI::App& app, std::string& out, Output kind) {
  return app.add_option("-o,--out", out, help_of(kind))->check(kNamed);
}

void require_out(const std::string& out) {
  if (out.empty()) throw CLI::RequiredError("--out");
}

void check_out(const std::string& path, Output kind, bool json, const std::string& option) {
  if (path.empty()) return;
  // An existing device, FIFO or link is the writer's to refuse, with its reason.
  std::error_code ec;
  const auto st = std::filesystem::symlink_status(path, ec);
  if (!ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st) && !is_stdout(path) &&
      kind != Output::Directory)
    return;
  const std::string ext = extension(path), named = option + " " + path + ": ";
  const bool to_stdout = is_stdout(path);
  switch (kind) {
    case Output::Dataset:
      if (!to_stdout && ext != ".csv")
        throw CLI::ValidationError(
            named + "a dataset is a .csv file (its sidecar .csv.json beside it); '-' for standard output");
      return;
    case Output::Result:
      if (!to_stdout && json && ext != ".json") throw CLI::ValidationError(named + "--json writes a .json file");
      if (!to_stdout && !json && ext == ".json") throw CLI::ValidationError(named + "a .json file needs --json");
      return;
    case Output::Directory:
      if (to_stdout) throw CLI::ValidationError(named + "a directory of files cannot go to standard output");
      return;
    case Output::Video:
      if (to_stdout) throw CLI::ValidationError(named + "an MP4 needs a seekable file, not standard output");
      if (ext != ".mp4") throw CLI::ValidationError(named + "video writes MP4 (H.264); give a .mp4 name");
      return;
    case Output::Figure:
      if (to_stdout) throw CLI::ValidationError(named + "a figure is three files, not standard output");
      if (ext == ".png" || ext == ".pdf" || ext == ".svg")
        throw CLI::ValidationError(named +
                                   "give the path without extension (PATH.png, PATH.pdf and PATH.svg are written)");
      return;
  }
}

void add_jobs(CLI::App& app, int& threads) {
  app.add_option("-j,--jobs", threads, help::kJobs)->check(in(ValueDomain::count(0, 1024)));
  add_stale_alias(app, "--threads", "-j/--jobs", threads)->check(in(ValueDomain::count(0, 1024)))->excludes("--jobs");
}

CLI::Option* add_seed(CLI::App& app, std::uint64_t& seed) {
  const CLI::Validator whole(
      [](std::string& text) -> std::string {
        std::uint64_t v = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (text.empty() || ec != std::errc{} || end != text.data() + text.size())
          return "'" + text + "' is not a whole number in [0, 2^64 - 1]";
        return "";
      },
      "");
  return app.add_option("--seed", seed, help::kSeed)->check(whole)->capture_default_str();
}

void add_quiet(CLI::App& app, bool& quiet) { app.add_flag("-q,--quiet", quiet, help::kQuiet); }

void add_json(CLI::App& app, bool& json) { app.add_flag("--json", json, help::kJson); }

CLI::Option* add_dataset_out(CLI::App& app, std::string& out) {
  CLI::Option* o = add_out(app, out, Output::Dataset);
  add_stale_alias(app, "--csv", "-o/--out", out)->check(kNamed)->excludes(o);
  return o;
}

std::string flag_names(const std::string& symbol) {
  // The paper's symbols that are not lower-case kebab-case, and their command-line spellings.
  static const std::pair<const char*, const char*> kSpelled[] = {
      {"Am", "am"}, {"Tset", "t-set"}, {"mH", "mh"}, {"l", "leg-length"}, {"R", "foot-radius"}, {"g", "gravity"}};
  for (const auto& [paper, flag] : kSpelled)
    if (symbol == paper) return std::string("--") + flag + ",--" + paper;
  return "--" + symbol;
}

std::string flag_of(const std::string& field) {
  std::string flag = "--" + field;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

void add_model_options(CLI::App& app, ModelOptions& m) {
  for (const auto& f : reference_fields())
    app.add_option(flag_names(f.name), m.ref.*f.member, f.help)->check(in(f.range))->capture_default_str();
  for (const auto& f : biped_fields())
    app.add_option(flag_names(f.name), m.params.*f.member, f.help)->check(in(f.range))->capture_default_str();
  app.add_option("--slope", m.params.slope, "ground slope, downhill toward +x [rad]")
      ->check(in(ValueDomain::between(-0.5, 0.5)))
      ->capture_default_str();
  add_scuffing_option(app, m.scuffing);
  // One's own flexion instead of eq. (4). The callbacks run after those of the eq. (4) flags, so
  // a --delta or --t-set given beside them is kept (and must then agree with the flexion).
  CLI::Option* bezier =
      app.add_option_function<std::vector<double>>(
             "--knee-bezier",
             [&m, &app](const std::vector<double>& c) {
               m.ref.shape = c;
               if (app.count("--delta") == 0) m.ref.delta = 0.0;
             },
             "own knee flexion: the Bezier ordinates c1,...,cm [rad] (at most 12) of the curve on [0, Tset] with 0, 0 "
             "at both ends; Am is unused, delta 0")
          ->delimiter(',')
          ->expected(1, static_cast<int>(kMaxShape))
          ->check(in(ValueDomain::between(-std::numbers::pi, std::numbers::pi)));
  app.add_option_function<std::string>(
         "--knee-table",
         [&m, &app](const std::string& path) {
           m.ref = figures::with_knee_table(m.ref, figures::read_knee_table(path), app.count("--t-set") > 0,
                                            app.count("--delta") > 0);
         },
         "own knee flexion: a CSV of samples (columns t [s], angle [rad]; the first at t = 0, the last at Tset, "
         "both 0) through a periodic cubic spline; Tset is its last time, Am unused, delta 0")
      ->excludes(bezier);
}

void add_scuffing_option(CLI::App& app, sim::Scuffing& s) {
  app.add_option_function<std::string>(
         "--scuffing", [&s](const std::string& word) { s = *sim::scuffing_from_string(word); },
         "ends-step: a swing foot below the ground mid-swing ends the step; ignored: it passes "
         "through (Sections 6.2-6.3)")
      ->check(CLI::IsMember(
          {std::string(sim::to_string(sim::Scuffing::EndsStep)), std::string(sim::to_string(sim::Scuffing::Ignored))}))
      ->default_str(std::string(sim::to_string(s)));
}
CLI::Validator in(const ValueDomain& r) {
  return CLI::Validator(
      [r](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0') return "'" + text + "' is not a number";
        if (!r.contains(v)) return "value " + format_number(v) + " must be " + r.describe();
        return "";
      },
      "");
}

Vec3 parse_triple(const std::string& text, const std::string& option) {
  std::istringstream in(text);
  Vec3 v;
  char sep = 0;
  if (!(in >> v[0] >> sep) || sep != ',' || !(in >> v[1] >> sep) || sep != ',' || !(in >> v[2]) ||
      !(in >> std::ws).eof())
    throw CLI::ValidationError(option, "expected three comma-separated numbers, got '" + text + "'");
  if (!v.allFinite()) throw CLI::ValidationError(option, "the numbers must be finite, got '" + text + "'");
  return v;
}

std::optional<analysis::dfc::Control> DfcOptions::control() const {
  // K = 0 is the uncontrolled walker: the command then writes exactly what it writes without the option.
  if (!gain || *gain == 0.0) return std::nullopt;
  analysis::dfc::Control c;
  c.gain = *gain;
  c.state = *analysis::dfc::parse_feedback(state);  // the option's check admits the three names only
  return c;
}

void add_dfc_options(CLI::App& app, DfcOptions& d) {
  app.add_option("--dfc-gain", d.gain,
                 "delayed feedback control: A_m of step k is A_m + K (x_k - x_k-1), x the state of --dfc-state "
                 "after heel strikes k and k-1 (clamped to +-0.3 rad; the first step has x_-1 = x_0); it vanishes on a "
                 "period-1 gait; 0: no control")
      ->check(in(ValueDomain{}));
  app.add_option("--dfc-state", d.state, "the state the control feeds back: th1, dth1 or dth2")
      ->check(CLI::IsMember({"th1", "dth1", "dth2"}))
      ->needs(app.get_option("--dfc-gain"));
}

}  // namespace kneewalk::cli
