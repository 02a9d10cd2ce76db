// Hostile but fair input, as a user would type it: every case asserts a one-line error naming
// the culprit, the exit code (2: usage, 1: failure) and the file system afterwards.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>
#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "temp_dir.hpp"

namespace {

using kneewalk::test_support::TempDir;
using kneewalk::testing::CommandRun;

constexpr int kUsage = 2, kFailure = 1;

// Runs the CLI from the source tree, where the default spec paths resolve.
CommandRun kw(const std::string& args) {
  return kneewalk::testing::run_command(std::string("cd ") + KNEEWALK_SOURCE_DIR + " && " + KNEEWALK_BIN + " " + args);
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n + (!s.empty() && s.back() != '\n');
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The one-line error every bad input must give.
void expect_error(const CommandRun& r, int code, const std::string& names) {
  EXPECT_EQ(r.code, code) << r.out;
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find(names), std::string::npos) << "expected the message to name '" << names << "': " << r.out;
  // Numbers in messages are printed with %g, never as a 17-digit dump.
  EXPECT_FALSE(std::regex_search(r.out, std::regex("[0-9]{12,}"))) << r.out;
}

std::string spec_with(const TempDir& dir, const std::string& id, const std::string& from, const std::string& to) {
  std::string text = slurp(std::string(KNEEWALK_SOURCE_DIR) + "/paper/specs/" + id + ".toml");
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const std::string path = dir.file(id + "_edited.toml");
  std::ofstream(path) << text;
  return path;
}

// --- 1. empty datasets ---------------------------------------------------------------------
class EmptyDataset : public ::testing::TestWithParam<const char*> {};

TEST_P(EmptyDataset, RenderSaysWhichFileAndWritesNothing) {
  const std::string id = GetParam();
  TempDir data, out;
  for (const std::string& name : {id, id + "_sticks"}) {
    std::ofstream(data.file(name + ".csv")) << "t,step\n";
    std::ofstream(data.file(name + ".csv.json")) << "{}\n";
  }
  const auto before = data.entries();
  const CommandRun r = kw("figure-render " + id + " --data " + data.path().string() + " --out " + out.file(id));
  expect_error(r, kFailure, data.file(id));
  EXPECT_NE(r.out.find("0 data rows"), std::string::npos) << r.out;
  EXPECT_TRUE(out.entries().empty());
  EXPECT_EQ(data.entries().size(), before.size());  // nothing written into the input folder
}

INSTANTIATE_TEST_SUITE_P(Figures, EmptyDataset,
                         ::testing::Values("fig01", "fig02", "fig04", "fig06", "fig07", "fig08", "fig09", "fig10",
                                           "fig11", "fig12", "fig13", "fig14", "fig15", "fig16"));

TEST(Render, WritesNothingIntoItsInputFolder) {
  TempDir data, out;
  ASSERT_EQ(kw("figure-data fig06 --out " + data.path().string()).code, 0);
  auto before = data.entries();
  const CommandRun r =
      kw("figure-render fig06 --dpi 30 --data " + data.path().string() + " --out " + out.file("fig06"));
  ASSERT_EQ(r.code, 0) << r.out;
  auto after = data.entries();
  std::sort(before.begin(), before.end());
  std::sort(after.begin(), after.end());
  EXPECT_EQ(after, before);
  auto made = out.entries();
  std::sort(made.begin(), made.end());
  EXPECT_EQ(made, (std::vector<std::string>{"fig06.pdf", "fig06.png", "fig06.svg"}));
}

// --- 2. output paths ---------------------------------------------------------------------
TEST(OutputPath, ACharacterDeviceIsRefusedAndStaysOne) {
  const CommandRun r = kw("simulate --steps 1 -o /dev/null");
  expect_error(r, kFailure, "/dev/null: it is a character device");
  struct stat st {};
  ASSERT_EQ(lstat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST(OutputPath, AFifoAndASymlinkAreRefusedAndKept) {
  TempDir dir;
  ASSERT_EQ(mkfifo(dir.file("fifo.csv").c_str(), 0644), 0);
  ASSERT_EQ(symlink("target.csv", dir.file("link.csv").c_str()), 0);
  expect_error(kw("simulate --steps 1 -o " + dir.file("fifo.csv")), kFailure, "it is a FIFO");
  expect_error(kw("simulate --steps 1 -o " + dir.file("link.csv")), kFailure, "it is a symbolic link");
  EXPECT_TRUE(std::filesystem::is_fifo(dir.file("fifo.csv")));
  EXPECT_TRUE(std::filesystem::is_symlink(dir.file("link.csv")));
  EXPECT_EQ(dir.entries().size(), 2u);
}

TEST(OutputPath, AReadOnlyFileKeepsItsMode) {
  TempDir dir;
  const std::string path = dir.file("ro.csv");
  std::ofstream(path) << "old\n";
  ASSERT_EQ(chmod(path.c_str(), 0444), 0);
  const CommandRun r = kw("simulate --steps 1 -o " + path);
  ASSERT_EQ(r.code, 0) << r.out;
  struct stat st {};
  ASSERT_EQ(stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0444u);
  EXPECT_NE(slurp(path), "old\n");
}

TEST(OutputPath, AMissingDirectorySaysWhy) {
  expect_error(kw("simulate --steps 1 -o /nonexistent-kneewalk/sim.csv"), kFailure, "No such file or directory");
}

// A path that cannot be written is a failure (1), not a usage error, on every command: "{dir}"
// stands for an existing directory (named .png, so that --poster's extension passes), "{file}"
// for an existing regular file where a folder is wanted, "{missing}" for a path in a folder that
// does not exist, "{tmp}" for the test's folder. The directory and the file stay as they were.
class UnwritablePath : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(UnwritablePath, IsAFailureNamingItAndLeavesItAlone) {
  TempDir dir;
  const auto [args, culprit] = GetParam();
  std::filesystem::create_directory(dir.file("out.png"));
  std::ofstream(dir.file("file")) << "kept\n";
  std::string command = args, named = culprit;
  for (std::string* text : {&command, &named})
    for (const auto& [token, path] :
         {std::pair{std::string("{dir}"), dir.file("out.png")}, std::pair{std::string("{file}"), dir.file("file")},
          std::pair{std::string("{missing}"), dir.file("no/such")},
          std::pair{std::string("{tmp}"), dir.path().string()}})
      for (auto at = text->find(token); at != std::string::npos; at = text->find(token))
        text->replace(at, token.size(), path);
  expect_error(kw(command), kFailure, named);
  EXPECT_TRUE(std::filesystem::is_directory(dir.file("out.png")));
  EXPECT_TRUE(std::filesystem::is_empty(dir.file("out.png")));
  EXPECT_EQ(slurp(dir.file("file")), "kept\n");
  auto left = dir.entries();
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"file", "out.png"}));
}

INSTANTIATE_TEST_SUITE_P(
    Commands, UnwritablePath,
    ::testing::Values(
        std::pair{"simulate --steps 1 -o {dir}", "cannot write {dir}: it is a directory"},
        std::pair{"simulate --steps 1 -o {missing}/s.csv", "cannot write {missing}/s.csv"},
        std::pair{"fixed-point -o {dir}", "cannot write {dir}: it is a directory"},
        std::pair{"sweep --param Am --from 1.1 --to 1.2 -q -o {dir}", "cannot write {dir}: it is a directory"},
        std::pair{"basin a --res 2 --max-steps 3 -q -o {dir}", "cannot write {dir}: it is a directory"},
        std::pair{"basin-ball --directions 4 -q -o {dir}", "cannot write {dir}: it is a directory"},
        std::pair{"mfpt --sigma 0.01 --walks 2 --cap 10 -q -o {dir}", "cannot write {dir}: it is a directory"},
        std::pair{"optimize --starts 1 --fix Tset --json -q -o {dir}", "cannot write {dir}: it is a directory"},
        std::pair{"gsn -o {dir}", "cannot write {dir}: it is a directory"},
        std::pair{"video --steps 1 --fps 10 --size 64x36 -q --out {dir}", "cannot write {dir}: it is a directory"},
        std::pair{"video --steps 1 --fps 10 --size 64x36 -q --out {missing}/v.mp4", "cannot write {missing}/v.mp4"},
        std::pair{"video --steps 1 --fps 10 --size 64x36 -q --out {tmp}/v.mp4 --poster {dir}",
                  "cannot write {dir}: it is a directory"},
        std::pair{"video --steps 1 --fps 10 --size 64x36 -q --out {tmp}/v.mp4 --keep-data {dir}",
                  "cannot write {dir}: it is a directory"},
        std::pair{"figure-data fig06 -q -o {file}", "{file}"}, std::pair{"report --out {file}", "{file}"}));

// --- 5, 6. spec files --------------------------------------------------------------------
struct SpecCase {
  const char *id, *from, *to, *names;
};
class BadSpec : public ::testing::TestWithParam<SpecCase> {};

TEST_P(BadSpec, IsRefusedNamingFileAndKeyBeforeAnyWork) {
  const SpecCase c = GetParam();
  TempDir dir;
  const std::string spec = spec_with(dir, c.id, c.from, c.to);
  const CommandRun r = kw(std::string("figure-data ") + c.id + " --spec " + spec + " --out " + dir.file("data"));
  expect_error(r, kFailure, c.names);
  EXPECT_NE(r.out.find(spec), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir.file("data")));
}

INSTANTIATE_TEST_SUITE_P(
    Specs, BadSpec,
    ::testing::Values(SpecCase{"fig06", "[reference]", "[refernce]", "unknown table [refernce]"},
                      SpecCase{"fig06", "Tset = 1.0", "Tsett = 1.0", "reference.Tsett': unknown key"},
                      SpecCase{"fig12", "legend = \"upper-right\"", "legend = \"middle\"", "'middle' is not one of"},
                      SpecCase{"fig12", "scuffing = \"ends-step\"", "scuffing = \"sometimes\"", "sweep.scuffing"},
                      SpecCase{"fig15", "res = 101", "res = 4294967298", "basin.res"},
                      SpecCase{"fig15", "capture_tol = 1e-4", "capture_tol = -1", "basin.capture_tol"},
                      SpecCase{"fig15", "capture_tol = 1e-4", "capture_tol = nan", "basin.capture_tol"},
                      SpecCase{"fig15", "res = 101", "res = 10.5", "basin.res"},
                      SpecCase{"fig06", "dt = 0.002", "dt = 0", "simulation.dt"},
                      SpecCase{"fig06", "dt = 0.002", "dt = -0.01", "simulation.dt"},
                      SpecCase{"fig06", "t_end = 3.0", "t_end = inf", "simulation.t_end"},
                      SpecCase{"fig06", "dt = 0.002", "dt = 1e-9", "samples, over the limit"},
                      SpecCase{"fig06", "Am = 1.2", "Am = \"big\"", "reference.Am': must be a number"},
                      SpecCase{"fig06", "Tset = 1.0", "Tset = 1.0\nm2 = -1", "unknown key"},
                      SpecCase{"fig13", "step = 0.01", "step = 0.01\nbogus = 1", "sweep.bogus"}));

TEST(BadSpec, ModelValuesUseTheParameterRanges) {
  TempDir dir;
  const std::string spec = spec_with(dir, "fig06", "[reference]", "[model]\nm2 = nan\n\n[reference]");
  expect_error(kw("figure-data fig06 --spec " + spec + " --out " + dir.file("data")), kFailure,
               "key 'model.m2': nan must be a finite number in (0, 1e+06]");
  // The same words as the command line's --m2.
  expect_error(kw("fixed-point --m2 nan"), kUsage, "value nan must be a finite number in (0, 1e+06]");
  const std::string cross = spec_with(dir, "fig06", "delta = 0.0", "delta = 1.5");
  expect_error(kw("figure-data fig06 --spec " + cross + " --out " + dir.file("data")), kFailure,
               cross + ": invalid parameter delta = 1.5");
}

// An empty list of sigmas would write a dataset of headers alone and succeed; the override is
// refused under either profile, as every bad [ci] value.
TEST(BadSpec, AnEmptyArrayIsRefused) {
  TempDir dir;
  std::string text = slurp(std::string(KNEEWALK_SOURCE_DIR) + "/paper/extra/mfpt.toml");
  const std::string from = "[ci.mfpt]\nsigmas = [0.002, 0.003]";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "[ci.mfpt]\nsigmas = []");
  std::ofstream(dir.file("mfpt.toml")) << text;
  for (const char* profile : {"", "--ci "}) {
    const CommandRun r = kw(std::string("figure-data mfpt ") + profile + "--spec " + dir.file("mfpt.toml") + " --out " +
                            dir.file("data"));
    expect_error(r, kFailure, "key 'mfpt.sigmas': must be a non-empty array of numbers");
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("data")));
}

TEST(BadSpec, AMalformedFileNamesItsLine) {
  TempDir dir;
  std::ofstream(dir.file("bad.toml")) << "id = \"fig06\"\n[reference\nAm = 1\n";
  expect_error(kw("figure-data fig06 --spec " + dir.file("bad.toml") + " --out " + dir.file("d")), kFailure,
               dir.file("bad.toml") + ":2");
}

// A [ci] table overrides its keys only under --ci; a bad override is refused under either
// profile, naming [ci], so a full run cannot hide what CI will meet.
TEST(CiProfile, OverridesApplyOnlyUnderCiAndABadOneIsRefusedEitherWay) {
  TempDir dir;
  const std::string spec = spec_with(dir, "fig06", "[reference]", "[ci.simulation]\nt_end = 0.5\n\n[reference]");
  ASSERT_EQ(kw("figure-data fig06 --spec " + spec + " --out " + dir.file("full")).code, 0);
  ASSERT_EQ(kw("figure-data fig06 --ci --spec " + spec + " --out " + dir.file("ci")).code, 0);
  const std::string full = slurp(dir.file("full") + "/fig06.csv"), ci = slurp(dir.file("ci") + "/fig06.csv");
  EXPECT_LT(ci.size() * 3, full.size()) << "t_end 0.5 of 3.0 should write a sixth of the rows";
  EXPECT_EQ(slurp(dir.file("full") + "/fig06.timing.json").find("profile"), std::string::npos);
  EXPECT_NE(slurp(dir.file("ci") + "/fig06.timing.json").find("\"profile\":\"ci\""), std::string::npos);

  const std::string bad = spec_with(dir, "fig06", "[reference]", "[ci.simulation]\nt_end = -1\n\n[reference]");
  for (const char* profile : {"", "--ci "}) {
    const CommandRun r =
        kw(std::string("figure-data fig06 ") + profile + "--spec " + bad + " --out " + dir.file("bad"));
    expect_error(r, kFailure, "[ci]: key 'simulation.t_end'");
  }
  const std::string not_table = spec_with(dir, "fig06", "[reference]", "[ci]\nsimulation = 3\n\n[reference]");
  expect_error(kw("figure-data fig06 --spec " + not_table + " --out " + dir.file("bad")), kFailure, "ci.simulation");
  EXPECT_FALSE(std::filesystem::exists(dir.file("bad")));
}

// kneewalk hands the drawing commands to kneewalk-draw: the same arguments, the same errors.
TEST(DrawCommands, ForwardToKneewalkDrawWithTheirErrors) {
  TempDir dir;
  expect_error(kw("figure-render fig06 --data " + dir.path().string() + " --out " + dir.file("f") + " --bogus"), kUsage,
               "--bogus");
  expect_error(kw("video --view 4d --out " + dir.file("v.mp4")), kUsage, "--view");
  const CommandRun help = kw("--help");
  EXPECT_NE(help.out.find("figure-render"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("video"), std::string::npos) << help.out;
  EXPECT_TRUE(dir.entries().empty());
}

// --- 7. NaN and infinities on the command line ---------------------------------------------
class BadFlag : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(BadFlag, IsAUsageErrorNamingTheOption) {
  TempDir dir;
  const auto [args, names] = GetParam();
  std::string command = args;  // "{out}" stands for an output file in a fresh directory
  if (const auto at = command.find("{out}"); at != std::string::npos) command.replace(at, 5, dir.file("out.csv"));
  expect_error(kw(command), kUsage, names);
  EXPECT_TRUE(dir.entries().empty());
}

INSTANTIATE_TEST_SUITE_P(
    Flags, BadFlag,
    ::testing::Values(
        std::pair{"simulate --rate nan -o {out}", "--rate"}, std::pair{"simulate --rate inf -o {out}", "--rate"},
        std::pair{"basin a --capture-tol nan -o {out}", "--capture-tol"},
        std::pair{"basin a --cycle-tol nan -o {out}", "--cycle-tol"},
        std::pair{"basin a --res 100000 -o {out}", "over the limit"}, std::pair{"basin a --res 1 -o {out}", "--res"},
        std::pair{"sweep --param Am --from nan --to 1", "--from"},
        std::pair{"sweep --param Am --from 1.2 --to 1.1", "--to 1.1 is below --from 1.2"},
        std::pair{"fixed-point --Am nan", "--am"}, std::pair{"fixed-point --mh 5.5e40", "--mh"},
        std::pair{"fixed-point --a2 4e19 --a3 6e19 --l 1e20", "--a2"},
        std::pair{"simulate --rate 1e5 --steps 1000 -o {out}", "rows, over the limit"},
        std::pair{"simulate --init 1,nan,2 -o {out}", "--init"}, std::pair{"simulate --bogus -o {out}", "--bogus"},
        std::pair{"basin-ball --march 1e-10 -o {out}", "--march 1e-10 = 6e+09 marches per direction"},
        std::pair{"basin-ball --tolerance 1e-17 -o {out}", "--tolerance 1e-17 is finer than a double"},
        std::pair{"mfpt --sigma 0.01 --walks 1000000000 -o {out}", "--walks 1000000000: about 200 GB"},
        std::pair{"basin all --res 4472 -o {out}", "3 slices at --res 4472 hold 5.99964e+07 points"},
        // The basin study's FieldError, named "shard", in the flag's words.
        std::pair{"basin a --res 2 --shard 3/2 -o {out}",
                  "kneewalk: --shard 3/2: the shard index I must lie in 0..1 (0-based)\n"},
        std::pair{"gsn --check-sigma 0.01 --check-walks 1000000 --check-steps 10000000",
                  "--check-walks 1000000 x --check-steps 10000000 = 1e+13 steps"},
        std::pair{"simulate --steps 1 --terrain-sigma 0.001 --seed -1 -o {out}", "--seed"},
        std::pair{"simulate --steps 1 --terrain-sigma 0.001 --seed 1e23 -o {out}", "--seed"},
        std::pair{"simulate --steps 1 --terrain-sigma 0.001 --seed 12x -o {out}", "--seed"},
        // A flag that does nothing without its partner is refused, naming both.
        std::pair{"simulate --steps 1 --seed 3 -o {out}", "--seed requires --terrain-sigma"},
        std::pair{"gsn --check-walks 5", "--check-walks requires --check-sigma"},
        std::pair{"gsn --check-steps 100", "--check-steps requires --check-sigma"},
        std::pair{"gsn --seed 3", "--seed requires --check-sigma"},
        std::pair{"basin a --res 2 --max-steps 3 -o ''", "--out: an empty name"},
        std::pair{"fixed-point -o ''", "--out: an empty name"}));

// The stale --csv spelling is refused the same way (after its deprecation warning).
TEST(BadFlag, AnEmptyCsvNameIsRefused) {
  const CommandRun r = kw("basin a --res 2 --max-steps 3 --csv ''");
  EXPECT_EQ(r.code, kUsage) << r.out;
  EXPECT_NE(r.out.find("--csv: an empty name"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("points in"), std::string::npos) << "the basin ran: " << r.out;
}

// 2^64 is one past the largest seed: refused, not saturated (its digits are the input's, so
// expect_error's rule on long numbers does not apply).
TEST(BadFlag, ASeedPastTwoToThe64IsRefused) {
  TempDir dir;
  const CommandRun r =
      kw("simulate --steps 1 --terrain-sigma 0.001 --seed 18446744073709551616 -o " + dir.file("out.csv"));
  EXPECT_EQ(r.code, kUsage) << r.out;
  EXPECT_EQ(lines(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("--seed"), std::string::npos) << r.out;
  EXPECT_TRUE(dir.entries().empty());
  EXPECT_EQ(kw("simulate --steps 1 --terrain-sigma 0.001 --seed 18446744073709551615 -o " + dir.file("out.csv")).code,
            0);
}

// KNEEWALK_THREADS is read in one place, before any work: a whole number from 1 to 1024.
TEST(BadEnvironment, KneewalkThreadsIsAUsageErrorNamingIt) {
  for (const char* value : {"99999", "abc", "-1", "2x", "0"}) {
    TempDir dir;
    const CommandRun r =
        kneewalk::testing::run_command(std::string("cd ") + KNEEWALK_SOURCE_DIR + " && KNEEWALK_THREADS=" + value +
                                       " " + KNEEWALK_BIN + " basin a --res 2 --max-steps 3 -o " + dir.file("out.csv"));
    expect_error(r, kUsage,
                 std::string("KNEEWALK_THREADS=") + value + ": expected a whole number of threads from 1 to 1024");
    EXPECT_TRUE(dir.entries().empty());
  }
}

// What goes to standard output must arrive: a full device or a closed descriptor fails the run,
// whichever way the command prints (a JSON object, a summary, a dataset).
TEST(StandardOutput, AFailedWriteIsAFailureWithItsReason) {
  const std::pair<const char*, const char*> sinks[] = {{">/dev/full", "No space left on device"},
                                                       {">&-", "Bad file descriptor"}};
  for (const char* args :
       {"--help", "--version", "basin --help", "fixed-point --json", "fixed-point", "basin a --res 2 --max-steps 3",
        "basin a --res 2 --max-steps 3 --json", "basin a --res 2 --max-steps 3 -o -",
        "mfpt --sigma 0.01 --walks 2 --cap 10 --json", "mfpt --sigma 0.01 --walks 2 --cap 10"})
    for (const auto& [sink, reason] : sinks) {
      const CommandRun r = kneewalk::testing::run_command(std::string("cd ") + KNEEWALK_SOURCE_DIR + " && { " +
                                                          KNEEWALK_BIN + " " + args + " " + sink + "; }");
      SCOPED_TRACE(std::string(args) + " " + sink);
      expect_error(r, kFailure, std::string("cannot write standard output: ") + reason);
    }
}

// An abrupt knee flexion (δ 10 ns before T_set) used to hang the stepper; the integrator's work is
// bounded now and the physics answers: the kick throws the stance leg back. T_set is 0.3 s, so the
// kick comes before mid-swing: with T_set 0.8 the knee stays locked until then and the straight
// swing leg grazes the ground at 0.43 s (3 µm deep, where it passes the stance foot), an outcome
// that depends on the step sizes (max_dt) in every version.
TEST(BoundedWork, AnAbruptFlexionEndsPromptlyWithItsOutcome) {
  const auto t0 = std::chrono::steady_clock::now();
  expect_error(kw("fixed-point --Tset 0.3 --delta 0.29999999"), kFailure, "no gait for these parameters: stepped-back");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 20.0);
}

// A run that finds no reference within the limits fails, naming the limit its closest optimum
// misses, after writing its results: which limit bit is worth reading.
TEST(OptimizeCommand, NoFeasibleReferenceIsAFailureAfterItsResults) {
  TempDir dir;
  const std::string json = dir.file("opt.json");
  const CommandRun r = kw("optimize --starts 1 --fix Am,Tset --max-torque 0.001 --json -q -o " + json);
  expect_error(r, kFailure, "no feasible reference from 1 start: the closest optimum (");
  EXPECT_NE(r.out.find("violates the torque limit (constraint "), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(slurp(json));
  EXPECT_EQ(j["free"], nlohmann::json({false, false, true}));
  EXPECT_TRUE(j["best"]["SLSQP"].is_null() && j["best"]["COBYLA"].is_null()) << j["best"];
  auto written = dir.entries();
  std::sort(written.begin(), written.end());
  EXPECT_EQ(written, (std::vector<std::string>{"opt.json", "opt.timing.json"}));
}

// --fix takes a comma list as well as the flag repeated, and refuses an unknown name in either.
TEST(OptimizeCommand, FixTakesACommaListOrRepeatedFlags) {
  TempDir dir;
  const std::string list = dir.file("list.json"), repeated = dir.file("repeated.json");
  ASSERT_EQ(kw("optimize --starts 1 --fix Tset,delta --json -q -o " + list).code, 0);
  ASSERT_EQ(kw("optimize --starts 1 --fix Tset --fix delta --json -q -o " + repeated).code, 0);
  EXPECT_EQ(nlohmann::json::parse(slurp(list))["free"], nlohmann::json({true, false, false}));
  EXPECT_EQ(nlohmann::json::parse(slurp(list))["runs"], nlohmann::json::parse(slurp(repeated))["runs"]);
  expect_error(kw("optimize --starts 1 --fix Tset,Tsett --json -q -o " + dir.file("bad.json")), kUsage, "Tsett");
  EXPECT_FALSE(std::filesystem::exists(dir.file("bad.json")));
}

TEST(BadFlag, RenderDpi) {
  TempDir dir;
  expect_error(kw("figure-render fig06 --data " + dir.path().string() + " --out " + dir.file("f") + " --dpi nan"),
               kUsage, "--dpi");
}

TEST(BadFlag, VideoFrameCountsAreBoundedAndBlameTheRightOption) {
  TempDir dir;
  const std::string out = " --out " + dir.file("v.mp4");
  expect_error(kw("video --fps 1e-9" + out), kUsage, "--fps 1e-09");
  expect_error(kw("video --steps 100000" + out), kUsage, "frames, over the limit");
  expect_error(kw("video --steps 1e9" + out), kUsage, "--steps");
  EXPECT_TRUE(dir.entries().empty());
}

TEST(ExitCodes, UsageIsTwoAndTheHelpSaysSo) {
  EXPECT_EQ(kw("no-such-command").code, kUsage);
  TempDir dir;
  expect_error(kw("figure-data fig99 -o " + dir.file("data")), kUsage, "unknown figure 'fig99'");
  EXPECT_TRUE(dir.entries().empty());
  EXPECT_EQ(kw("fixed-point --no-such-option").code, kUsage);
  const CommandRun help = kw("--help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("Exit status"), std::string::npos) << help.out;
}

// --- basin-merge inputs --------------------------------------------------------------------
class MergeInput : public ::testing::Test {
 protected:
  void SetUp() override {
    const CommandRun r = kw("basin a --res 2 --max-steps 3 --shard 0/1 -o " + part());
    ASSERT_EQ(r.code, 0) << r.out;
  }
  std::string part() const { return dir.file("part.csv"); }
  // Replaces one cell of the first data row.
  void corrupt(const std::string& column, const std::string& value) {
    std::istringstream in(slurp(part()));
    std::string header, row, rest, line;
    std::getline(in, header);
    std::getline(in, row);
    while (std::getline(in, line)) rest += line + "\n";
    std::vector<std::string> names, cells;
    for (std::stringstream h(header); std::getline(h, line, ',');) names.push_back(line);
    for (std::stringstream c(row); std::getline(c, line, ',');) cells.push_back(line);
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == column) cells[i] = value;
    std::string joined;
    for (const auto& c : cells) joined += (joined.empty() ? "" : ",") + c;
    std::ofstream(part()) << header << "\n" << joined << "\n" << rest;
  }
  CommandRun merge() { return kw("basin-merge " + part() + " -o " + dir.file("merged.csv")); }
  TempDir dir;
};

TEST_F(MergeInput, AcceptsAGoodPart) { EXPECT_EQ(merge().code, 0); }
TEST_F(MergeInput, RefusesANaNCoordinate) {
  corrupt("theta1", "nan");
  expect_error(merge(), kFailure, "row 1, theta1 = nan");
}
TEST_F(MergeInput, RefusesAnUnknownClass) {
  corrupt("class", "teleported");
  expect_error(merge(), kFailure, "unknown class 'teleported'");
}
TEST_F(MergeInput, RefusesANegativeStepCount) {
  corrupt("steps", "-3");
  expect_error(merge(), kFailure, "row 1, steps = -3");
  EXPECT_FALSE(std::filesystem::exists(dir.file("merged.csv")));
}

TEST_F(MergeInput, RefusesACoordinateOffTheGrid) {
  corrupt("theta1", "0.5");
  expect_error(merge(), kFailure, "part.csv: row 1, theta1 = 0.5: point 0 of grid a has theta1 = ");
  EXPECT_FALSE(std::filesystem::exists(dir.file("merged.csv")));
}
TEST_F(MergeInput, RefusesAnIndexPastTheGridsAxis) {
  corrupt("ix", "50");
  expect_error(merge(), kFailure, "part.csv: row 1, ix = 50: point 0 of grid a has ix = 0");
}
TEST_F(MergeInput, RefusesAPointPastTheGrid) {
  corrupt("i", "99999");
  expect_error(merge(), kFailure, "part.csv: row 1, i = 99999: grid a has 4 points");
}

// --- mfpt-merge inputs ---------------------------------------------------------------------
class MfptMergeInput : public ::testing::Test {
 protected:
  void SetUp() override {
    for (int k = 0; k < 2; ++k) {
      const CommandRun r =
          kw("mfpt --sigma 0.01 --walks 4 --cap 20 -q --shard " + std::to_string(k) + "/2 -o " + part(k));
      ASSERT_EQ(r.code, 0) << r.out;
    }
  }
  std::string part(int k) const { return dir.file("part" + std::to_string(k) + ".csv"); }
  // Replaces cell `column` (0 walk, 1 steps, 2 fell) of part 0's first data row.
  void corrupt(int column, const std::string& value) {
    std::istringstream in(slurp(part(0)));
    std::string header, row, rest, line;
    std::getline(in, header);
    std::getline(in, row);
    while (std::getline(in, line)) rest += line + "\n";
    std::vector<std::string> cells;
    for (std::stringstream c(row); std::getline(c, line, ',');) cells.push_back(line);
    cells[static_cast<std::size_t>(column)] = value;
    std::ofstream(part(0)) << header << "\n" << cells[0] << "," << cells[1] << "," << cells[2] << "\n" << rest;
  }
  CommandRun merge() { return kw("mfpt-merge " + part(0) + " " + part(1) + " -o " + dir.file("merged.csv")); }
  TempDir dir;
};

TEST_F(MfptMergeInput, AcceptsGoodParts) { EXPECT_EQ(merge().code, 0) << merge().out; }
TEST_F(MfptMergeInput, RefusesBadRowsNamingFileAndRow) {
  const struct {
    int column;
    const char *value, *names;
  } cases[] = {{1, "nan", "part0.csv: row 1, steps = nan"},
               {1, "-4", "part0.csv: row 1, steps = -4"},
               {1, "21", "part0.csv: row 1, steps = 21: must be a whole number in [0, 20] (the cap)"},
               {1, "2.5", "part0.csv: row 1, steps = 2.5"},
               {2, "7", "part0.csv: row 1, fell = 7: must be 0 or 1"},
               {0, "4", "part0.csv: row 1, walk = 4: must be a whole number in [0, 3]"},
               {0, "nan", "part0.csv: row 1, walk = nan"}};
  const std::string good = slurp(part(0));
  for (const auto& c : cases) {
    std::ofstream(part(0)) << good;
    corrupt(c.column, c.value);
    SCOPED_TRACE(c.value);
    expect_error(merge(), kFailure, c.names);
    EXPECT_FALSE(std::filesystem::exists(dir.file("merged.csv")));
  }
}

// --- 9. signals ----------------------------------------------------------------------------
TEST(Signals, TermAndIntLeaveNoTemporary) {
  for (int sig : {SIGTERM, SIGINT}) {
    TempDir dir;
    const std::string csv = dir.file("sim.csv");
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ASSERT_EQ(chdir(KNEEWALK_SOURCE_DIR), 0);
      execl(KNEEWALK_BIN, KNEEWALK_BIN, "simulate", "--steps", "20000", "--rate", "100", "-o", csv.c_str(),
            static_cast<char*>(nullptr));
      _exit(127);
    }
    // Wait until the temporary exists, so the signal arrives mid-write.
    bool writing = false;
    for (int i = 0; i < 500 && !writing; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      writing = !dir.entries().empty();
    }
    EXPECT_TRUE(writing) << "the temporary never appeared";
    kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "status " << status;
    EXPECT_TRUE(dir.entries().empty()) << "left " << (dir.entries().empty() ? "" : dir.entries()[0]);
  }
}

// --- 3, 4. a full disk ---------------------------------------------------------------------
// A small tmpfs, filled up to `free_bytes`; skipped where the sandbox cannot mount one.
class FullDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    if (mount("tmpfs", dir.path().c_str(), "tmpfs", 0, "size=4m") != 0)
      GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno) << "); full-disk cases skipped";
    mounted = true;
  }
  void TearDown() override {
    if (mounted) umount(dir.path().c_str());
  }
  void fill_leaving(std::size_t free_bytes) {
    const std::string filler = dir.file("filler");
    std::ofstream f(filler, std::ios::binary);
    const std::string block(4096, 'x');
    while (f.write(block.data(), block.size())) f.flush();
    f.close();
    // Give back what the test wants free (tmpfs counts whole pages).
    const auto size = std::filesystem::file_size(filler);
    std::filesystem::resize_file(filler, size > free_bytes ? size - free_bytes : 0);
  }
  TempDir dir;
  bool mounted = false;
};

TEST_F(FullDisk, AFigureSetIsWholeOrAbsent) {
  std::filesystem::create_directory(dir.file("data"));
  ASSERT_EQ(kw("figure-data fig06 --out " + dir.file("data")).code, 0);
  const auto data_before = std::filesystem::directory_iterator(dir.file("data"));
  fill_leaving(40 * 1024);  // room for the PDF, not for all three files
  const CommandRun r = kw("figure-render fig06 --data " + dir.file("data") + " --out " + dir.file("fig06"));
  expect_error(r, kFailure, "No space left on device");
  for (const char* ext : {".png", ".pdf", ".svg"})
    EXPECT_FALSE(std::filesystem::exists(dir.file(std::string("fig06") + ext)));
  std::vector<std::string> left = dir.entries();
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"data", "filler"}));
  std::filesystem::remove(dir.file("filler"));
  EXPECT_EQ(kw("figure-render fig06 --data " + dir.file("data") + " --out " + dir.file("fig06")).code, 0);
  for (const char* ext : {".png", ".pdf", ".svg"})
    EXPECT_TRUE(std::filesystem::exists(dir.file(std::string("fig06") + ext)));
}

TEST_F(FullDisk, AnOldDatasetPairSurvivesAFailedRewrite) {
  ASSERT_EQ(kw("figure-data fig06 --out " + dir.path().string()).code, 0);
  const std::string csv = slurp(dir.file("fig06.csv")), side = slurp(dir.file("fig06.csv.json"));
  fill_leaving(8 * 1024);
  TempDir spec_dir;
  const std::string spec = spec_with(spec_dir, "fig06", "Am = 1.2", "Am = 1.1");
  const CommandRun r = kw("figure-data fig06 --spec " + spec + " --out " + dir.path().string());
  expect_error(r, kFailure, "No space left on device");
  EXPECT_EQ(slurp(dir.file("fig06.csv")), csv);
  EXPECT_EQ(slurp(dir.file("fig06.csv.json")), side);
  for (const auto& e : dir.entries()) EXPECT_EQ(e.find(".tmp"), std::string::npos) << e;
}

// A video's outputs (the MP4, the --keep-data dataset and sidecar, the --poster) are one set:
// room for the dataset and the poster but not the MP4 leaves none of them.
TEST_F(FullDisk, AVideoSetIsWholeOrAbsent) {
  fill_leaving(64 * 1024);  // the dataset (32 kB) and the poster (20 kB) fit, the MP4 (160 kB) not
  const std::string args = "video --seconds 2 --fps 30 --size 640x360 -q --out " + dir.file("v.mp4") + " --keep-data " +
                           dir.file("v.csv") + " --poster " + dir.file("v.png");
  expect_error(kw(args), kFailure, "No space left on device");
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"filler"}));
  std::filesystem::remove(dir.file("filler"));
  ASSERT_EQ(kw(args).code, 0);
  std::vector<std::string> made = dir.entries();
  std::sort(made.begin(), made.end());
  EXPECT_EQ(made, (std::vector<std::string>{"v.csv", "v.csv.json", "v.mp4", "v.png"}));
}

}  // namespace

namespace {

// --- claims.toml -----------------------------------------------------------------------------
class BadClaims : public ::testing::Test {
 protected:
  CommandRun report_with(const std::string& claims_text) {
    std::ofstream(dir.file("claims.toml")) << claims_text;
    return kw("report --claims " + dir.file("claims.toml") + " --out " + dir.file("out"));
  }
  std::string claims() { return slurp(std::string(KNEEWALK_SOURCE_DIR) + "/paper/claims.toml"); }
  TempDir dir;
};

TEST_F(BadClaims, AnUnknownKeyIsRefused) {
  std::string text = claims();
  text.replace(text.find("\nwhere ="), 8, "\nwehre =");
  expect_error(report_with(text), kFailure, "unknown key 'wehre'");
  EXPECT_FALSE(std::filesystem::exists(dir.file("out")));
}

TEST_F(BadClaims, ARepeatedIdIsRefused) {
  std::string text = claims();
  const auto first = text.find("[[claims]]"), second = text.find("[[claims]]", first + 1);
  text += "\n" + text.substr(first, second - first);
  expect_error(report_with(text), kFailure, "repeated");
}

TEST_F(BadClaims, ANonNumericValueIsRefused) {
  std::string text = claims();
  const auto at = text.find("\nvalue = ");
  text.replace(at, 9, "\nvalue = \"x\" #");
  expect_error(report_with(text), kFailure, "'value' must hold numbers");
}

}  // namespace
