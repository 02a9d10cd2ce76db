// `kneewalk fixed-point --dfc-gain K [--dfc-state ...]`: the same fixed point, the augmented
// multipliers, and bad input refused in one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "run_command.hpp"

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
  EXPECT_LT(b["dfc"]["multipliers"][0].get<double>(), 1.0);
}

TEST(DfcCli, BadStateIsAOneLineErrorNamingTheOption) {
  for (const char* args : {"fixed-point --dfc-gain 1 --dfc-state knee", "fixed-point --dfc-state th1",
                           "fixed-point --dfc-gain nan"}) {
    const auto r = run(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.out.find("--dfc-"), std::string::npos) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  }
}
