// Any thread count gives the same bytes: every command that takes -j writes, at -j 1 and at -j 3,
// the same datasets, sidecars and JSON. Only a run's wall-clock time may differ (basin-ball's
// "seconds", the timing files beside optimize's, mfpt's and a figure stage's outputs).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "temp_dir.hpp"

namespace thread_count {

namespace fs = std::filesystem;
using kneewalk::test_support::TempDir;

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The file's bytes, or for JSON its value without the wall-clock fields.
std::string comparable(const fs::path& p) {
  if (p.extension() != ".json") return bytes(p);
  nlohmann::json j = nlohmann::json::parse(bytes(p));
  j.erase("seconds");
  return j.dump();
}

// Runs `args` (with OUT standing for the output folder) at -j 1 and -j 3 and compares every
// file the two runs wrote but the timing files: byte for byte where `exact`, else as comparable.
void expect_same_outputs(const std::string& args, bool exact = false) {
  TempDir dir;
  for (const char* j : {"1", "3"}) {
    const fs::path out = dir.path() / j;
    fs::create_directories(out);
    std::string cmd = args;
    for (auto at = cmd.find("OUT"); at != std::string::npos; at = cmd.find("OUT", at)) cmd.replace(at, 3, out.string());
    const auto r = kneewalk::testing::run_command(std::string(KNEEWALK_BIN) + " " + cmd + " -j " + j);
    ASSERT_EQ(r.code, 0) << cmd << "\n" << r.out;
  }
  int compared = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir.path() / "1")) {
    if (!e.is_regular_file() || e.path().string().ends_with(".timing.json")) continue;
    const fs::path other = dir.path() / "3" / fs::relative(e.path(), dir.path() / "1");
    ASSERT_TRUE(fs::exists(other)) << other;
    if (exact)
      EXPECT_EQ(bytes(e.path()), bytes(other)) << args << ": " << e.path().filename();
    else
      EXPECT_EQ(comparable(e.path()), comparable(other)) << args << ": " << e.path().filename();
    ++compared;
  }
  EXPECT_GT(compared, 0) << args;
}

TEST(ThreadCount, SweepBasinAndBallAreTheSameBytes) {
  expect_same_outputs("sweep --param delta --from 0.15 --to 0.3 --step 0.05 -q -o OUT/sweep.csv");
  expect_same_outputs("basin c --res 9 --scuffing ignored -q -o OUT/basin.csv");
  expect_same_outputs("basin-ball --directions 12 --scuffing ignored -q -o OUT/ball.csv");
}

TEST(ThreadCount, RoughGroundStudiesAreTheSameBytes) {
  expect_same_outputs("mfpt --sigma 0.01 --walks 24 --cap 150 -q -o OUT/mfpt.csv", /*exact=*/true);
  expect_same_outputs("gsn --json --check-sigma 0.0005 --check-walks 6 -o OUT/gsn.json");
}

// The run's wall-clock time is in the timing file beside the output, never in the output.
TEST(ThreadCount, OptimizeAndMfptTimeGoesBesideTheirOutput) {
  TempDir dir;
  for (const std::string& args : {"optimize --starts 1 --fix Tset --json -q -o " + (dir.path() / "opt.json").string(),
                                  "mfpt --sigma 0.01 --walks 4 --cap 20 -q -o " + (dir.path() / "mfpt.csv").string()}) {
    const auto r = kneewalk::testing::run_command(std::string(KNEEWALK_BIN) + " " + args);
    ASSERT_EQ(r.code, 0) << args << "\n" << r.out;
  }
  for (const char* name : {"opt", "mfpt"}) {
    const nlohmann::json t = nlohmann::json::parse(bytes(dir.path() / (std::string(name) + ".timing.json")));
    EXPECT_EQ(t.size(), 1u) << t;
    EXPECT_GE(t.at("run_s").get<double>(), 0.0) << t;
  }
  EXPECT_FALSE(nlohmann::json::parse(bytes(dir.path() / "opt.json")).contains("seconds"));
}

TEST(ThreadCount, OptimizeAndAFigureStageAreTheSameBytes) {
  expect_same_outputs("optimize --starts 2 --fix Tset --json -q -o OUT/optimize.json", /*exact=*/true);
  expect_same_outputs("figure-data orbit_delta --ci -q -o OUT");
}

}  // namespace thread_count
