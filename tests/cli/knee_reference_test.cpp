// One's own knee flexion from the command line and from a spec: a sampled table (--knee-table,
// [reference] table) and Bézier ordinates (--knee-bezier, [reference] bezier), with the errors
// that name the file and the sample.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <string>

#include <nlohmann/json.hpp>

#include "run_command.hpp"
#include "temp_dir.hpp"

// Named, not anonymous: the suite builds as one unity file beside others with the same helpers.
namespace knee_reference_cli {

using kneewalk::test_support::TempDir;

const std::string kBin = KNEEWALK_BIN;

kneewalk::testing::CommandRun kw(const std::string& args) { return kneewalk::testing::run_command(kBin + " " + args); }

// Eq. (4) of the paper's reference (A_m 1.2, T_set 0.8, δ 0.2) sampled at n times over [0, 0.8].
std::string write_eq4_table(const TempDir& dir, int n, const std::string& name = "knee.csv") {
  const std::string path = (dir.path() / name).string();
  std::ofstream out(path);
  out.precision(17);
  out << "t,angle\n";
  for (int i = 0; i < n; ++i) {
    const double t = 0.8 * i / (n - 1);
    const double f = i == n - 1 || t < 0.2 ? 0.0 : 1.2 * std::pow(std::sin(std::numbers::pi / 0.6 * (t - 0.2)), 3);
    out << (i == n - 1 ? 0.8 : t) << "," << f << "\n";
  }
  return path;
}

nlohmann::json json_of(const std::string& out) { return nlohmann::json::parse(out.substr(out.find('{'))); }

TEST(KneeReferenceCli, SampledEq4WalksToThePapersGait) {
  const TempDir dir;
  const auto r = kw("fixed-point --json --knee-table " + write_eq4_table(dir, 161));
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = json_of(r.out);
  const double printed[3] = {-0.2548, 1.0992, 0.9299};
  const int index[3] = {0, 3, 4};  // theta1, dtheta1, dtheta2 in `state`
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(j["state"][index[i]].get<double>(), printed[i], 5e-5) << i;
}

// A dataset's sidecar records the flexion it was made with: T_set the table's period, δ 0.
TEST(KneeReferenceCli, SidecarsRecordTheFlexion) {
  const TempDir dir;
  const std::string out = (dir.path() / "walk.csv").string();
  auto r = kw("simulate --steps 2 -o " + out + " --knee-table " + write_eq4_table(dir, 41));
  ASSERT_EQ(r.code, 0) << r.out;
  auto j = nlohmann::json::parse(std::ifstream(out + ".json"));
  EXPECT_EQ(j["reference"]["Tset"], 0.8);
  EXPECT_EQ(j["reference"]["delta"], 0.0);
  EXPECT_EQ(j["reference"]["table"]["t"].size(), 41u);
  r = kw("simulate --steps 2 -o " + out + " --knee-bezier 0,0.4,1.4,1.2,0.2");
  ASSERT_EQ(r.code, 0) << r.out;
  j = nlohmann::json::parse(std::ifstream(out + ".json"));
  EXPECT_EQ(j["reference"]["bezier"].size(), 5u);
  EXPECT_EQ(j["reference"]["delta"], 0.0);
}

TEST(KneeReferenceCli, BadTablesNameTheFileAndSample) {
  const TempDir dir;
  const std::string path = (dir.path() / "bad.csv").string();
  std::ofstream(path) << "t,angle\n0,0\n0.2,0.5\n0.2,0.7\n0.4,0.3\n0.8,0\n";
  auto r = kw("fixed-point --knee-table " + path);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find(path + ": invalid knee table: sample 2 (t = 0.2): times must increase"), std::string::npos)
      << r.out;
  std::ofstream(path) << "time,angle\n0,0\n";
  r = kw("fixed-point --knee-table " + path);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find(path), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("'t'"), std::string::npos) << r.out;
  r = kw("fixed-point --knee-table " + (dir.path() / "missing.csv").string());
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.out.find("missing.csv"), std::string::npos) << r.out;
  // A T_set that disagrees with the table's period is an impossible value (usage error).
  r = kw("fixed-point --t-set 0.7 --knee-table " + write_eq4_table(dir, 41));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("Tset = 0.7"), std::string::npos) << r.out;
  r = kw("fixed-point --knee-bezier 0.5 --knee-table " + write_eq4_table(dir, 41));
  EXPECT_EQ(r.code, 2) << r.out;
  r = kw("fixed-point --knee-bezier 0.5,4");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--knee-bezier"), std::string::npos) << r.out;
}

// A spec's [reference] table names a CSV beside the spec; figure-data computes with it and the
// sidecar records it.
TEST(KneeReferenceCli, SpecTableFeedsTheFigure) {
  const TempDir dir;
  write_eq4_table(dir, 81);
  const std::string spec = (dir.path() / "fig11.toml").string();
  {
    std::ifstream in(std::string(KNEEWALK_SOURCE_DIR) + "/paper/specs/fig11.toml");
    std::ofstream out(spec);
    bool in_reference = false;  // eq. (4)'s values give way to the table
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line[0] == '[') in_reference = line == "[reference]";
      if (in_reference && line.find(" = ") != std::string::npos) continue;
      out << line << "\n";
      if (line == "[reference]") out << "table = \"knee.csv\"\n";
    }
  }
  const auto r = kw("figure-data fig11 -q --spec " + spec + " -o " + (dir.path() / "data").string());
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream sidecar(dir.path() / "data" / "fig11.csv.json");
  ASSERT_TRUE(sidecar) << r.out;
  const auto j = nlohmann::json::parse(sidecar);
  EXPECT_NE(j.dump().find("\"table\""), std::string::npos);
}

}  // namespace knee_reference_cli
