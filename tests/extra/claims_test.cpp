// paper/extra/claims/bifurcation.toml: well formed, every claim beyond the paper, read from one of
// this extras, and able to fail.
#include <gtest/gtest.h>

#include <set>
#include <nlohmann/json.hpp>

#include "report/claims.hpp"

using namespace kneewalk::figures;

TEST(BifurcationClaims, LoadAndEachCanFail) {
  const ClaimsFile f = load_claims_file(std::string(KNEEWALK_SOURCE_DIR) + "/paper/extra/claims/bifurcation.toml");
  ASSERT_FALSE(f.claims.empty());
  const std::set<std::string> datasets{"orbit_am", "orbit_delta", "dfc_region", "dfc_compare", "dfc_basin"};
  for (const Claim& c : f.claims) {
    EXPECT_TRUE(c.where.starts_with("Beyond the paper:")) << c.id;
    EXPECT_TRUE(datasets.count(c.dataset)) << c.id;
    // A value on the wrong side of the check is not reproduced.
    nlohmann::json wrong;
    if (c.check == "close")
      wrong = c.value[0] + 2 * c.tolerance + 1e-12;
    else if (c.check == "less")
      wrong = c.value[0] + std::abs(c.value[0]) + 1.0;
    else if (c.check == "greater")
      wrong = c.value[0] - std::abs(c.value[0]) - 1.0;
    else
      wrong = c.check == "false";
    EXPECT_NE(judge(c, wrong).verdict, Verdict::Reproduced) << c.id;
  }
  for (const ReportTable& t : f.tables) EXPECT_TRUE(datasets.count(t.dataset)) << t.id;
}
