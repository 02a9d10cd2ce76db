// An explanation's numbers are read from the data: a placeholder the loader cannot read is
// refused, a pointer a built sidecar lacks is an error, and a dataset not built leaves the
// claim not computed.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "report/claims.hpp"
#include "io/dataset.hpp"

namespace fs = std::filesystem;
using kneewalk::figures::Claim;
using kneewalk::figures::evaluate;
using kneewalk::figures::load_claims_file;
using kneewalk::figures::placeholders;
using kneewalk::figures::Verdict;
using nlohmann::json;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("kneewalk_explain_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A one-row dataset d in dir whose sidecar holds `meta`.
void write_d(const fs::path& dir, const json& meta) {
  kneewalk::io::Dataset d({"x"});
  d.add_row({"1"});
  kneewalk::io::write_dataset((dir / "d.csv").string(), d, meta);
}

Claim explained(const std::string& explanation) {
  Claim c;
  c.id = "x";
  c.dataset = "d";
  c.field = "/a";
  c.check = "less";
  c.value = {0.0};
  c.explanation = explanation;
  c.expected = Verdict::DiffersExplained;
  return c;
}

// The message load_claims_file throws for a file holding one claim with this explanation.
std::string load_error(const std::string& explanation) {
  const fs::path dir = scratch("load");
  std::ofstream(dir / "claims.toml") << "[[claims]]\nid='bad-one'\nwhere='w'\nclaim='c'\nprinted='p'\ndataset='d'\n"
                                        "field='/a'\ncheck='true'\nexpected='differs-explained'\nexplanation='"
                                     << explanation << "'\n";
  std::string what;
  try {
    load_claims_file((dir / "claims.toml").string());
  } catch (const std::runtime_error& e) {
    what = e.what();
  }
  fs::remove_all(dir);
  return what;
}

}  // namespace

TEST(Explanation, ReadsTheSyntax) {
  const auto ps = placeholders("at {/a} and {fig14:/b/0|dist 0.31:.2}, then {/c:.3}.");
  ASSERT_EQ(ps.size(), 3u);
  EXPECT_EQ(ps[0].dataset, "");
  EXPECT_EQ(ps[0].pointer, "/a");
  EXPECT_FALSE(ps[0].distance_from);
  EXPECT_EQ(ps[0].decimals, -1);
  EXPECT_EQ(ps[1].dataset, "fig14");
  EXPECT_EQ(ps[1].pointer, "/b/0");
  EXPECT_EQ(ps[1].distance_from, 0.31);
  EXPECT_EQ(ps[1].decimals, 2);
  EXPECT_EQ(ps[2].decimals, 3);
  EXPECT_TRUE(placeholders("no placeholder, 0.31 m").empty());
}

TEST(Explanation, MalformedPlaceholdersAreRefusedNamingTheClaim) {
  for (const char* bad : {"ends at {/a", "ends at /a}", "ends at {a}", "ends at {/a|plus 1}", "ends at {/a:.x}",
                          "ends at {/a {/b}}", "ends at {fig12:}", "ends at {/a:.2|dist 1}", "ends at {/a~2}"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW(placeholders(bad), std::invalid_argument);
    const std::string what = load_error(bad);
    EXPECT_NE(what.find("claim bad-one"), std::string::npos) << what;
    EXPECT_NE(what.find("explanation"), std::string::npos) << what;
  }
  EXPECT_EQ(load_error("ends at {/a:.2}"), "");
}

TEST(Explanation, AnAbsentPointerIsAnErrorNamingFilePointerAndClaim) {
  const fs::path dir = scratch("absent");
  write_d(dir, {{"a", 1.0}, {"label", "text"}});
  for (const char* pointer : {"/missing", "/label"}) {
    SCOPED_TRACE(pointer);
    try {
      evaluate(explained(std::string("ours is {") + pointer + "}"), dir.string());
      ADD_FAILURE() << "no error";
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find((dir / "d.csv.json").string()), std::string::npos) << what;
      EXPECT_NE(what.find(pointer), std::string::npos) << what;
      EXPECT_NE(what.find("claim x"), std::string::npos) << what;
    }
  }
  fs::remove_all(dir);
}

TEST(Explanation, ADatasetNotBuiltLeavesTheClaimNotComputed) {
  const fs::path dir = scratch("unbuilt");
  write_d(dir, {{"a", 1.0}});
  const auto own = evaluate(explained("ours is {/a}, {/a|dist 0.25:.2} from the print"), dir.string());
  EXPECT_EQ(own.verdict, Verdict::DiffersExplained);
  EXPECT_EQ(own.explanation, "ours is 1, 0.75 from the print");
  const auto other = evaluate(explained("ours is {/a}, the other {other:/a}"), dir.string());
  EXPECT_EQ(other.verdict, Verdict::NotComputed);
  EXPECT_EQ(other.explanation, "ours is –, the other –");
  fs::remove_all(dir);
  const auto none = evaluate(explained("ours is {/a}"), dir.string());
  EXPECT_EQ(none.verdict, Verdict::NotComputed);
  EXPECT_EQ(none.explanation, "ours is –");
}
