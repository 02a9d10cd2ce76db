// The command-line conventions, read from what a user sees: every subcommand's --help, the
// outputs that go to standard output, the default specs found from any working directory, and
// the deprecated spellings that still work but warn.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "temp_dir.hpp"

namespace {

using kneewalk::test_support::TempDir;
using kneewalk::testing::CommandRun;

const std::string kBin = KNEEWALK_BIN;

CommandRun kw(const std::string& args) { return kneewalk::testing::run_command(kBin + " " + args); }
// Runs in `dir` (outside the checkout), standard error apart from standard output.
struct SplitRun {
  int code;
  std::string out, err;
};
std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
SplitRun kw_in(const TempDir& dir, const std::string& args, const std::string& pipe = "") {
  const std::string err = dir.path().parent_path() / (dir.path().filename().string() + ".stderr");
  // Braces: run_command's own redirections then reach the group, not the pipe's last command.
  const CommandRun r = kneewalk::testing::run_command("{ cd " + dir.path().string() + " && " + kBin + " " + args +
                                                      " 2>" + err + pipe + "; }");
  SplitRun s{r.code, r.out, slurp(err)};
  std::filesystem::remove(err);
  return s;
}

struct Flag {
  std::vector<std::string> names;  // "-o", "--out"
  std::string group, help;
};

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// CLI11's layout: "  NAMES TYPE [default]" padded to column 30, then the description (on the
// next line, from column 30, when the names are longer); a heading "Group:" starts each group.
std::vector<Flag> flags_of(const std::string& help) {
  constexpr std::size_t kColumn = 30;
  const auto lines = lines_of(help);
  std::vector<Flag> flags;
  std::string group;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (!l.empty() && l[0] != ' ' && l.back() == ':') group = l.substr(0, l.size() - 1);
    if (l.rfind("  -", 0) != 0) continue;
    Flag f;
    f.group = group;
    std::string left;
    const bool wrapped =
        i + 1 < lines.size() && lines[i + 1].size() > kColumn && lines[i + 1].find_first_not_of(' ') == kColumn;
    if (wrapped) {
      left = l;
      f.help = lines[i + 1].substr(kColumn);
    } else {
      left = l.substr(0, std::min(kColumn, l.size()));
      f.help = l.size() > kColumn ? l.substr(kColumn) : "";
    }
    const std::string names = left.substr(2, left.find(' ', 2) - 2);
    std::istringstream in(names);
    for (std::string n; std::getline(in, n, ',');) f.names.push_back(n);
    flags.push_back(f);
  }
  return flags;
}

std::vector<std::string> subcommands() {
  const CommandRun r = kw("--help");
  EXPECT_EQ(r.code, 0) << r.out;
  std::vector<std::string> out;
  bool in_list = false;
  for (const auto& l : lines_of(r.out)) {
    if (l == "Subcommands:") {
      in_list = true;
      continue;
    }
    if (in_list && l.rfind("  ", 0) == 0 && l.size() > 2 && l[2] != ' ')
      out.push_back(l.substr(2, l.find(' ', 2) - 2));
    else if (in_list && !l.empty() && l[0] != ' ')
      in_list = false;
  }
  return out;
}

bool has(const std::vector<Flag>& flags, const std::string& name) {
  return std::any_of(flags.begin(), flags.end(),
                     [&](const Flag& f) { return std::find(f.names.begin(), f.names.end(), name) != f.names.end(); });
}

// The paper's symbols, kept as silent aliases of the kebab-case flags.
const std::set<std::string> kPaperSymbols = {"--Am", "--Tset", "--mH", "--R", "--l", "--g"};
const std::set<std::string> kWritesFiles = {"fixed-point", "simulate",      "sweep", "basin", "basin-merge",
                                            "basin-ball",  "optimize",      "gsn",   "mfpt",  "mfpt-merge",
                                            "figure-data", "figure-render", "video", "report"};
const std::set<std::string> kQuiet = {"sweep", "basin", "basin-ball", "optimize", "mfpt", "video", "figure-data"};
const std::set<std::string> kJobs = {"sweep", "basin", "basin-ball", "optimize", "gsn", "mfpt", "figure-data"};
const std::set<std::string> kJson = {"fixed-point", "sweep", "basin",      "basin-ball", "optimize",
                                     "gsn",         "mfpt",  "mfpt-merge", "report"};

}  // namespace

TEST(Conventions, EverySubcommandsHelpFollowsThem) {
  const auto commands = subcommands();
  ASSERT_GE(commands.size(), 14u);
  for (const auto& c : kWritesFiles) EXPECT_NE(std::find(commands.begin(), commands.end(), c), commands.end()) << c;
  const std::regex kebab("--[a-z][a-z0-9]*(-[a-z0-9]+)*");
  std::map<std::string, std::pair<std::string, std::string>> described;  // flag -> (help, first command)
  std::set<std::string> out_helps;
  for (const auto& c : commands) {
    const CommandRun r = kw(c + " --help");
    ASSERT_EQ(r.code, 0) << c << ": " << r.out;
    const auto flags = flags_of(r.out);
    ASSERT_FALSE(flags.empty()) << c;
    EXPECT_EQ(has(flags, "-o") && has(flags, "--out"), kWritesFiles.count(c) == 1) << c << " -o/--out";
    EXPECT_EQ(has(flags, "-q") && has(flags, "--quiet"), kQuiet.count(c) == 1) << c << " -q/--quiet";
    EXPECT_EQ(has(flags, "-j") && has(flags, "--jobs"), kJobs.count(c) == 1) << c << " -j/--jobs";
    EXPECT_EQ(has(flags, "--json"), kJson.count(c) == 1) << c << " --json";
    for (const Flag& f : flags) {
      const bool deprecated = f.group == "Deprecated aliases";
      if (deprecated) {
        EXPECT_EQ(f.help.rfind("deprecated alias of ", 0), 0u) << c << " " << f.names[0] << ": " << f.help;
        continue;
      }
      for (const auto& n : f.names) {
        if (n.rfind("--", 0) != 0) continue;
        if (kPaperSymbols.count(n)) {
          EXPECT_GE(f.names.size(), 2u) << c << " " << n << " is an alias: it needs its kebab-case name beside it";
          continue;
        }
        EXPECT_TRUE(std::regex_match(n, kebab) && n.size() >= 4) << c << ": " << n << " is not lower-case kebab-case";
        if (n == "--help") continue;
        if (n == "--out") {  // its words name what the command writes: one of a few kinds
          out_helps.insert(f.help);
          continue;
        }
        const auto [at, fresh] = described.try_emplace(n, f.help, c);
        if (!fresh) {
          EXPECT_EQ(at->second.first, f.help)
              << n << " is described two ways: in " << at->second.second << " and " << c;
        }
      }
    }
  }
  EXPECT_LE(out_helps.size(), 5u) << "-o/--out has more than its five kinds of words";
}

TEST(Conventions, DatasetsAndJsonGoToStandardOutputAndCreateNoFile) {
  TempDir dir;
  for (const char* out : {"-o -", "--out /dev/stdout", "-o /proc/self/fd/1"}) {
    const SplitRun r = kw_in(dir, std::string("simulate --steps 2 --rate 50 ") + out, " | head -n 3");
    EXPECT_EQ(r.code, 0) << out << ": " << r.err;
    const auto lines = lines_of(r.out);
    ASSERT_EQ(lines.size(), 3u) << out << ": " << r.out;
    EXPECT_EQ(lines[0].rfind("t,step,phase,theta1", 0), 0u) << lines[0];
    EXPECT_EQ(std::count(lines[1].begin(), lines[1].end(), ','), std::count(lines[0].begin(), lines[0].end(), ','));
  }
  const SplitRun j = kw_in(dir, "fixed-point --json -o -");
  ASSERT_EQ(j.code, 0) << j.err;
  const auto g = nlohmann::json::parse(j.out);
  EXPECT_EQ(g["multipliers"].size(), 3u);
  EXPECT_EQ(g["multipliers"][0].size(), 2u);  // [re, im]
  EXPECT_TRUE(dir.entries().empty()) << "a file appeared: " << dir.entries().front();
  // A dataset on standard output leaves the summary to standard error.
  const SplitRun b = kw_in(dir, "basin a --res 3 --max-steps 2 -q -o -");
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(b.out.rfind("grid,", 0), 0u) << b.out;
  EXPECT_NE(b.err.find("points in"), std::string::npos) << b.err;
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Conventions, AFailedWriteToStandardOutputFails) {
  for (const char* args : {"simulate --steps 2 -o -", "fixed-point --json", "fixed-point"}) {
    const CommandRun r = kneewalk::testing::run_command("{ " + kBin + " " + args + " >/dev/full; }");
    EXPECT_EQ(r.code, 1) << args << ": " << r.out;
    EXPECT_NE(r.out.find("standard output"), std::string::npos) << args << ": " << r.out;
  }
}

TEST(Conventions, AnOutputOfTheWrongKindIsAOneLineUsageError) {
  for (const auto& [args, culprit] : std::vector<std::pair<std::string, std::string>>{
           {"video --out t.gif", "--out t.gif"},
           {"simulate --steps 1 -o sim.txt", "--out sim.txt"},
           {"fixed-point --json -o fp.txt", "--out fp.txt"},
           {"figure-render fig06 --data . -o fig06.png", "--out fig06.png"},
           {"figure-data fig06 -o -", "--out -"}}) {
    const CommandRun r = kw(args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.out;
    EXPECT_NE(r.out.find(culprit), std::string::npos) << args << ": " << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << args << ": " << r.out;
  }
}

TEST(Conventions, FigureDataAndReportRunOutsideTheCheckout) {
  TempDir dir;
  const SplitRun d = kw_in(dir, "figure-data fig06 -o data");
  ASSERT_EQ(d.code, 0) << d.err;
  EXPECT_TRUE(std::filesystem::exists(dir.file("data/fig06.csv")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("data/fig06.csv.json")));
  // A spec given on the command line is relative to where it was typed.
  std::filesystem::copy_file(std::string(KNEEWALK_SOURCE_DIR) + "/paper/specs/fig06.toml", dir.file("mine.toml"));
  const SplitRun s = kw_in(dir, "figure-data fig06 --spec mine.toml -o mine");
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_EQ(slurp(dir.file("mine/fig06.csv")), slurp(dir.file("data/fig06.csv")));
  const SplitRun missing = kw_in(dir, "figure-data fig06 --spec paper/specs/fig06.toml -o x");
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.err.find("paper/specs/fig06.toml"), std::string::npos) << missing.err;
  // The report reads the project's claims and specs, whatever the working directory.
  const SplitRun r = kw_in(dir, "report --data data -o out");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("claims:"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir.file("out/index.html")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("out/REPORT.md")));
}

TEST(Conventions, AStaleAliasWarnsAndStillWorks) {
  TempDir dir;
  const SplitRun r = kw_in(dir, "simulate --steps 1 --rate 50 --csv old.csv");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "kneewalk: warning: --csv is deprecated, use -o/--out\n");
  const SplitRun n = kw_in(dir, "simulate --steps 1 --rate 50 -o new.csv");
  ASSERT_EQ(n.code, 0) << n.err;
  EXPECT_EQ(n.err, "");
  EXPECT_EQ(slurp(dir.file("old.csv")), slurp(dir.file("new.csv")));
  // From stdin-less pipes too: '--csv -' is the same as '-o -'.
  const SplitRun p = kw_in(dir, "simulate --steps 1 --rate 50 --csv -", " | head -n 2");
  EXPECT_EQ(p.code, 0);
  EXPECT_EQ(lines_of(p.out).size(), 2u);
  EXPECT_NE(p.err.find("--csv is deprecated"), std::string::npos);
  const SplitRun t =
      kw_in(dir, "sweep --param Am --from 1.2 --to 1.2 --foot-radii 0.5 --threads 1 -q --no-fixed-points");
  ASSERT_EQ(t.code, 0) << t.err;
  EXPECT_EQ(t.err, "kneewalk: warning: --threads is deprecated, use -j/--jobs\n");
  // The paper's symbols are aliases that stay silent: the same numbers, no warning.
  const SplitRun a = kw_in(dir, "fixed-point --json --Am 1.25 --R 0.45 --Tset 0.8");
  const SplitRun b = kw_in(dir, "fixed-point --json --am 1.25 --foot-radius 0.45 --t-set 0.8");
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_EQ(a.err, "");
  EXPECT_EQ(a.out, b.out);
}
