// `--dfc-gain K [--dfc-state ...]` on fixed-point (the same fixed point, the augmented
// multipliers), simulate, sweep, basin and video (K = 0 is no control; the control recorded in
// each sidecar; bad input refused in one line; a controlled walk beyond the flip).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "temp_dir.hpp"

namespace {
kneewalk::testing::CommandRun run(const std::string& args) {
  return kneewalk::testing::run_command(std::string(KNEEWALK_BIN) + " " + args);
}
}  // namespace

TEST(DfcCli, ControlStabilisesTheSameFixedPointBeyondTheFlip) {
  const auto plain = run("fixed-point --Am 1.35 --scuffing ignored --json");
  const auto ctl = run("fixed-point --Am 1.35 --scuffing ignored --json --dfc-gain 2 --dfc-state th1");
  ASSERT_EQ(plain.code, 0) << plain.out;
  ASSERT_EQ(ctl.code, 0) << ctl.out;
  const auto a = nlohmann::json::parse(plain.out), b = nlohmann::json::parse(ctl.out);
  EXPECT_EQ(a["state"], b["state"]);  // the control vanishes on the period-1 orbit
  EXPECT_FALSE(b["stable"].get<bool>());
  ASSERT_TRUE(b.contains("dfc"));
  EXPECT_EQ(b["dfc"]["multipliers"].size(), 6u);
  EXPECT_TRUE(b["dfc"]["stable"].get<bool>());
  EXPECT_LT(b["dfc"]["multiplier_moduli"][0].get<double>(), 1.0);
}

TEST(DfcCli, BadStateIsAOneLineErrorNamingTheOption) {
  for (const char* args :
       {"fixed-point --dfc-gain 1 --dfc-state knee", "fixed-point --dfc-state th1", "fixed-point --dfc-gain nan"}) {
    const auto r = run(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.out.find("--dfc-"), std::string::npos) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
}

// ---------------------------------------------------------------------------------------------
// The same option on simulate, sweep, basin and video.
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The start time of each step in a simulate CSV: the time of its first sample (to 1 / rate).
std::vector<double> step_starts(const std::string& csv) {
  std::istringstream in(slurp(csv));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("t,step,", 0), 0u) << line;
  std::vector<double> starts;
  while (std::getline(in, line)) {
    std::istringstream cells(line);
    std::string t, step;
    std::getline(cells, t, ',');
    std::getline(cells, step, ',');
    const auto k = static_cast<std::size_t>(std::stoi(step));
    if (k == starts.size()) starts.push_back(std::stod(t));
  }
  return starts;
}

using kneewalk::test_support::TempDir;

// Each command, writing its dataset to `csv` (a few cheap steps or points).
const std::vector<std::pair<std::string, std::string>> kCommands{
    {"simulate", "simulate --steps 3 --rate 50 -o "},
    {"sweep", "sweep --param Am --from 1.2 --to 1.21 --step 0.01 --R 0.5 --max-steps 60 -j 1 -q -o "},
    {"basin", "basin b --res 3 --max-steps 20 -j 1 -o "},
};

}  // namespace

TEST(DfcCli, ZeroGainWritesExactlyWhatNoOptionWrites) {
  TempDir dir;
  for (const auto& [name, args] : kCommands) {
    const std::string a = dir.file(name + "_plain.csv"), b = dir.file(name + "_zero.csv");
    const auto plain = run(args + a), zero = run(args + b + " --dfc-gain 0 --dfc-state dth1");
    ASSERT_EQ(plain.code, 0) << name << ": " << plain.out;
    ASSERT_EQ(zero.code, 0) << name << ": " << zero.out;
    EXPECT_EQ(slurp(a), slurp(b)) << name;
    // The sidecars differ in their provenance (time of the run) only: no "dfc" without a control.
    EXPECT_EQ(slurp(b + ".json").find("\"dfc\""), std::string::npos) << name;
  }
}

TEST(DfcCli, EachCommandRecordsTheControlInItsSidecar) {
  TempDir dir;
  for (const auto& [name, args] : kCommands) {
    const std::string csv = dir.file(name + ".csv");
    const auto r = run(args + csv + " --dfc-gain 0.5 --dfc-state th1");
    ASSERT_EQ(r.code, 0) << name << ": " << r.out;
    const auto meta = nlohmann::json::parse(slurp(csv + ".json"));
    ASSERT_TRUE(meta.contains("dfc")) << name;
    EXPECT_EQ(meta["dfc"]["gain"].get<double>(), 0.5) << name;
    EXPECT_EQ(meta["dfc"]["state"].get<std::string>(), "th1") << name;
  }
  const std::string video = dir.file("walk.mp4"), data = dir.file("walk.csv");
  const auto v = run("video --steps 1 --fps 10 --size 64x36 --dfc-gain 0.5 --out " + video + " --keep-data " + data);
  ASSERT_EQ(v.code, 0) << v.out;
  EXPECT_TRUE(std::filesystem::exists(video));
  EXPECT_TRUE(nlohmann::json::parse(slurp(data + ".json")).contains("dfc"));
}

TEST(DfcCli, BadControlOnEachCommandIsAOneLineUsageError) {
  TempDir dir;
  const std::string csv = " -o " + dir.file("x.csv");
  for (const std::string& cmd :
       {"simulate" + csv, "sweep --param Am --from 1.2 --to 1.2" + csv, "basin b" + csv,
        "video --out " + dir.file("x.mp4"), "video --subject pendulum --out " + dir.file("p.mp4")}) {
    for (const char* bad :
         {" --dfc-gain nan", " --dfc-gain inf", " --dfc-gain 1 --dfc-state knee", " --dfc-state th1"}) {
      if (cmd.find("pendulum") != std::string::npos && std::string(bad) != " --dfc-gain nan") continue;
      const auto r = run(cmd + bad);
      EXPECT_EQ(r.code, 2) << cmd << bad << ": " << r.out;
      EXPECT_NE(r.out.find("--dfc-"), std::string::npos) << cmd << bad << ": " << r.out;
      EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << cmd << bad << ": " << r.out;
    }
  }
  const auto pendulum = run("video --subject pendulum --dfc-gain 2 --out " + dir.file("p.mp4"));
  EXPECT_EQ(pendulum.code, 2) << pendulum.out;
  EXPECT_NE(pendulum.out.find("--dfc-gain"), std::string::npos) << pendulum.out;
  EXPECT_EQ(dir.entries(), std::vector<std::string>{});  // nothing written
}

// Beyond the flip (A_m = 1.35, R = 0.50) the walk from the paper's gait doubles its period; with
// K = 2 on θ1 it converges to the period-1 fixed point: its last steps last the fixed point's
// step period. Step durations are read to 1 / rate from the samples.
TEST(DfcCli, SimulateConvergesToThePeriodOneGaitWhereTheWalkerAlternates) {
  TempDir dir;
  const std::string model = " --Am 1.35 --R 0.5 --scuffing ignored";
  const auto fp = run("fixed-point --json" + model);
  ASSERT_EQ(fp.code, 0) << fp.out;
  const double T = nlohmann::json::parse(fp.out)["step_period"].get<double>();
  const double rate = 1000.0, tol = 2.0 / rate;
  const std::string plain = dir.file("plain.csv"), ctl = dir.file("ctl.csv");
  const std::string walk = "simulate --steps 80 --rate 1000" + model + " -o ";
  ASSERT_EQ(run(walk + plain).code, 0);
  ASSERT_EQ(run(walk + ctl + " --dfc-gain 2 --dfc-state th1").code, 0);
  const auto a = step_starts(plain), b = step_starts(ctl);
  ASSERT_EQ(a.size(), 80u);
  ASSERT_EQ(b.size(), 80u);
  // Durations of steps 77 and 78 (the last whole ones between first samples).
  const double a1 = a[78] - a[77], a2 = a[79] - a[78], b1 = b[78] - b[77], b2 = b[79] - b[78];
  EXPECT_GT(std::abs(a1 - a2), 0.05);   // period 2: 0.849 s and 0.926 s
  EXPECT_NEAR(a2, a[77] - a[76], tol);  // the orbit repeats after two steps
  EXPECT_NEAR(b1, T, tol);
  EXPECT_NEAR(b2, T, tol);
}
