#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace {

using CliRun = kneewalk::testing::CommandRun;

CliRun run(const std::string& args) { return kneewalk::testing::run_command(std::string(KNEEWALK_BIN) + " " + args); }

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("kneewalk_cli_" + name)).string();
}

}  // namespace

TEST(Cli, FixedPointJsonHasTheDocumentedKeys) {
  const CliRun r = run("fixed-point --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"state", "multipliers", "multiplier_moduli", "stable", "step_period", "step_length", "speed",
                          "specific_resistance", "clearance"})
    EXPECT_TRUE(j.contains(key)) << key;
  ASSERT_EQ(j["state"].size(), 6u);
  const double printed[6] = {-0.2548, 0.2548, 0.2548, 1.0992, 0.9299, 0.9299};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(j["state"][i].get<double>(), printed[i], 5e-4);
  EXPECT_TRUE(j["stable"].get<bool>());
  EXPECT_GE(j["multiplier_moduli"][0].get<double>(), j["multiplier_moduli"][1].get<double>());
  // Multipliers are [re, im] pairs, their moduli beside them.
  for (int i = 0; i < 3; ++i)
    EXPECT_DOUBLE_EQ(std::hypot(j["multipliers"][i][0].get<double>(), j["multipliers"][i][1].get<double>()),
                     j["multiplier_moduli"][i].get<double>());
}

TEST(Cli, NoGaitExitsNonZeroNamingTheOutcome) {
  const CliRun r = run("fixed-point --Am 0.3 --settle 20");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("no gait"), std::string::npos) << r.out;
}

TEST(Cli, BadInputIsAOneLineErrorNamingTheCulprit) {
  struct Case {
    const char* args;
    const char* culprit;
  } cases[] = {{"fixed-point --bogus 1", "--bogus"},
               {"fixed-point --Am abc", "--am"},  // a paper symbol's error names the kebab-case flag
               {"fixed-point --foot-radius -0.5", "--foot-radius"},
               {"fixed-point --a2 0.5", "l"},
               {"fixed-point --guess 1,2", "--guess"},
               {"simulate --steps 2", "--out"},
               {"frobnicate", "frobnicate"}};
  for (const auto& c : cases) {
    const CliRun r = run(c.args);
    EXPECT_NE(r.code, 0) << c.args;
    EXPECT_NE(r.out.find(c.culprit), std::string::npos) << c.args << " -> " << r.out;
    EXPECT_LE(std::count(r.out.begin(), r.out.end(), '\n'), 1) << c.args << " -> " << r.out;
  }
}

TEST(Cli, HelpOnEveryCommand) {
  for (const char* cmd : {"", "fixed-point", "simulate", "figure-data", "figure-render"}) {
    const CliRun r = run(std::string(cmd) + " --help");
    EXPECT_EQ(r.code, 0) << cmd;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << cmd;
  }
}

TEST(Cli, SimulateWritesSampledTrajectory) {
  const std::string csv = temp_path("sim.csv");
  const CliRun r = run("simulate --steps 2 --rate 100 -o " + csv);
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("t,step,phase,theta1,theta2,theta3,dtheta1,dtheta2,dtheta3,energy,torque,clearance", 0), 0u);
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_NEAR(rows, 175, 2);  // two steps of 0.872 s at 100 Hz
  std::filesystem::remove(csv);
}

TEST(Cli, UnwritableOutputFailsAndLeavesNothing) {
  const CliRun r = run("simulate --steps 1 -o /nonexistent-dir/x.csv");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.out.find("/nonexistent-dir/x.csv"), std::string::npos) << r.out;
}

TEST(Cli, FailedWalkLeavesNoPartialFile) {
  const std::string csv = temp_path("fail.csv");
  std::filesystem::remove(csv);
  const CliRun r = run("simulate --steps 3 --init -0.2548,0.3,0.9 -o " + csv);  // stance leg turns back
  EXPECT_NE(r.code, 0);
  EXPECT_FALSE(std::filesystem::exists(csv));
}

TEST(Cli, FixedPointSensitivitiesHaveAColumnPerParameter) {
  const CliRun r = run("fixed-point --json --sensitivities");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out)["sensitivities"];
  EXPECT_EQ(j["parameters"], nlohmann::json({"Am", "Tset", "delta"}));
  ASSERT_EQ(j["fixed_point"].size(), 3u);
  for (const char* key : {"step_period", "step_length", "speed", "specific_resistance", "clearance"})
    ASSERT_EQ(j[key].size(), 3u) << key;
  // A later settling time lengthens the step.
  EXPECT_GT(j["step_period"][1].get<double>(), 0.0);
}

// One switch, one spelling: every command that walks takes --scuffing ends-step|ignored (and no
// other scuffing flag), rejects any other word naming the option, and records the choice in its
// sidecar under the same word.
TEST(Cli, ScuffingIsOneOptionSpelledTheSameEverywhere) {
  for (const char* cmd : {"fixed-point", "simulate", "sweep", "basin", "video"}) {
    const CliRun help = run(std::string(cmd) + " --help");
    ASSERT_EQ(help.code, 0) << cmd;
    EXPECT_NE(help.out.find("--scuffing"), std::string::npos) << cmd;
    for (const char* old : {"--ignore-scuffing", "--count-scuffing"})
      EXPECT_EQ(help.out.find(old), std::string::npos) << cmd << " still offers " << old;
  }
  const CliRun bad = run("fixed-point --scuffing sometimes");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("--scuffing"), std::string::npos) << bad.out;

  const std::string sweep_csv = temp_path("scuffing_sweep.csv"), basin_csv = temp_path("scuffing_basin.csv");
  ASSERT_EQ(
      run("sweep --param Am --from 1.2 --to 1.2 --R 0.5 --no-fixed-points -q --scuffing ignored -o " + sweep_csv).code,
      0);
  ASSERT_EQ(run("basin b --res 2 --scuffing ends-step -o " + basin_csv).code, 0);
  for (const auto& [csv, word] : {std::pair{sweep_csv, "ignored"}, std::pair{basin_csv, "ends-step"}}) {
    std::ifstream in(csv + ".json");
    const auto meta = nlohmann::json::parse(in);
    EXPECT_EQ(meta.value("scuffing", ""), word) << csv;
    EXPECT_FALSE(meta.contains("scuffing_ends_step")) << csv;
    std::filesystem::remove(csv);
    std::filesystem::remove(csv + ".json");
  }
}

// `kneewalk optimize` on the reduced problem of T_set fixed: the JSON carries both
// solvers' optima, their constraint values and the 100-step verification; μ falls below the
// paper's gait.
TEST(Cli, OptimizeJsonReportsBothSolversAndTheirChecks) {
  const CliRun r = run("optimize --family eq4 --objective mu --fix Tset --starts 1 --json -q");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  const double mu0 = j["paper"]["specific_resistance"].get<double>();
  for (const char* solver : {"SLSQP", "COBYLA"}) {
    const auto& b = j["best"][solver];
    ASSERT_TRUE(b.is_object()) << solver;
    EXPECT_LT(b["optimum"]["specific_resistance"].get<double>(), mu0) << solver;
    EXPECT_EQ(b["optimum"]["Tset"].get<double>(), 0.8) << solver;
    for (const auto& [name, value] : b["optimum"]["constraints"].items()) EXPECT_LE(value.get<double>(), 1e-6) << name;
    EXPECT_TRUE(b["verification"]["holds"].get<bool>()) << solver;
  }
}

TEST(Cli, OptimizeBadInputNamesTheOption) {
  for (const auto& [args, culprit] :
       {std::pair{"optimize --family bogus", "--family"}, std::pair{"optimize --family spline --fix Am", "--fix"},
        std::pair{"optimize --starts 0", "--starts"}, std::pair{"optimize --pareto 0.5,x", "--pareto"}}) {
    const CliRun r = run(args);
    EXPECT_NE(r.code, 0) << args;
    EXPECT_NE(r.out.find(culprit), std::string::npos) << args << " -> " << r.out;
    EXPECT_LE(std::count(r.out.begin(), r.out.end(), '\n'), 1) << args << " -> " << r.out;
  }
}
