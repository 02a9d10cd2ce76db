// An explanation's numbers are read from the data: a value that moves moves the text, a
// placeholder the loader cannot read is refused, and every placeholder of the claims files
// resolves against figures/data once it is built. A decimal number an explanation writes out
// must be one the file declares literal, so that a new static number cannot slip in.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <nlohmann/json.hpp>

#include "report/claims.hpp"
#include "io/dataset.hpp"

namespace fs = std::filesystem;
using kneewalk::figures::Claim;
using kneewalk::figures::ClaimsFile;
using kneewalk::figures::evaluate;
using kneewalk::figures::format;
using kneewalk::figures::load_claims_file;
using kneewalk::figures::placeholders;
using kneewalk::figures::Verdict;
using nlohmann::json;

namespace {

const fs::path kRoot = KNEEWALK_SOURCE_DIR;
const fs::path kData = kRoot / "figures/data";

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("kneewalk_explain_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Every claims file the report reads: the paper's and those of the studies beyond it.
std::vector<fs::path> claims_files() {
  std::vector<fs::path> files{kRoot / "paper/claims.toml"};
  for (const auto& e : fs::directory_iterator(kRoot / "paper/extra/claims"))
    if (e.path().extension() == ".toml") files.push_back(e.path());
  return files;
}

Claim claim_named(const std::string& id) {
  for (const Claim& c : load_claims_file((kRoot / "paper/claims.toml").string()).claims)
    if (c.id == id) return c;
  throw std::runtime_error("no claim " + id);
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

// a2-lower-0.45 reads its lower end, the end's distance to the print (0.31 m) and the three
// radii's ends from fig12's sidecar: moved there, they move in the text.
TEST(Explanation, FollowsTheValueInTheSidecar) {
  if (!fs::exists(kData / "fig12.csv.json")) GTEST_SKIP() << "fig12 is not built (make figures)";
  const Claim c = claim_named("a2-lower-0.45");
  const fs::path dir = scratch("follows");
  fs::copy_file(kData / "fig12.csv.json", dir / "fig12.csv.json");
  const json::json_pointer end("/summary/0/lower/range_end");
  json side = kneewalk::io::read_sidecar((dir / "fig12.csv").string());
  const double before = side.at(end).get<double>();
  auto distance = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", std::abs(v - 0.31));
    return std::string(buf);
  };

  const auto original = evaluate(c, dir.string());
  EXPECT_NE(original.explanation.find("down to a2 = " + format(before) + " m"), std::string::npos)
      << original.explanation;
  EXPECT_NE(original.explanation.find(", " + distance(before) + " m below the print"), std::string::npos)
      << original.explanation;

  const double after = before + 0.05;
  side[end] = after;
  std::ofstream(dir / "fig12.csv.json") << side.dump(2);
  const auto moved = evaluate(c, dir.string());
  EXPECT_NE(moved.explanation.find("down to a2 = " + format(after) + " m"), std::string::npos) << moved.explanation;
  EXPECT_NE(moved.explanation.find(", " + distance(after) + " m below the print"), std::string::npos)
      << moved.explanation;
  EXPECT_NE(moved.explanation.find("(" + format(after) + " / "), std::string::npos) << moved.explanation;
  EXPECT_EQ(moved.explanation.find("down to a2 = " + format(before) + " m"), std::string::npos) << moved.explanation;
  fs::remove_all(dir);
}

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

// Evaluation throws on a pointer a built sidecar lacks; a claim whose datasets are all built is
// computed and carries no placeholder left unfilled.
TEST(Explanation, EveryPlaceholderResolvesAgainstTheBuiltData) {
  if (!fs::is_directory(kData)) GTEST_SKIP() << "figures/data is not built (make figures)";
  int resolved = 0;
  for (const fs::path& file : claims_files())
    for (const Claim& c : load_claims_file(file.string()).claims) {
      SCOPED_TRACE(c.id);
      const auto ps = placeholders(c.explanation);
      bool built = fs::exists(kData / (c.dataset + ".csv.json"));
      for (const auto& p : ps)
        built = built && fs::exists(kData / ((p.dataset.empty() ? c.dataset : p.dataset) + ".csv.json"));
      if (ps.empty() || !built) continue;
      const auto r = evaluate(c, kData.string());
      EXPECT_NE(r.verdict, Verdict::NotComputed);
      EXPECT_EQ(r.explanation.find_first_of("{}"), std::string::npos) << r.explanation;
      ++resolved;
    }
  if (resolved == 0) GTEST_SKIP() << "no claim's datasets are built (make figures)";
}

// The rule: in the explanation of a differs-explained claim, every decimal number outside a
// placeholder (digits, a point, digits) is one of the file's explanation_literals, and every
// literal declared is used. Whole numbers ("crosses −1", "the 6-D state") are not numbers ours
// gives and are not checked.
TEST(Explanation, NoStaticDecimalBeyondTheDeclaredLiterals) {
  static const std::regex decimal(R"(\d+\.\d+)");
  for (const fs::path& file : claims_files()) {
    SCOPED_TRACE(file.string());
    const ClaimsFile f = load_claims_file(file.string());
    const std::set<std::string> declared(f.explanation_literals.begin(), f.explanation_literals.end());
    std::set<std::string> used;
    for (const Claim& c : f.claims) {
      if (c.expected != Verdict::DiffersExplained) continue;
      std::string outside;
      std::size_t at = 0;
      for (const auto& p : placeholders(c.explanation)) {
        outside += c.explanation.substr(at, p.begin - at) + " ";
        at = p.begin + p.length;
      }
      outside += c.explanation.substr(at);
      for (std::sregex_iterator it(outside.begin(), outside.end(), decimal), end; it != end; ++it) {
        EXPECT_TRUE(declared.count(it->str()))
            << c.id << ": " << it->str() << " is neither a placeholder nor in explanation_literals";
        used.insert(it->str());
      }
    }
    for (const std::string& l : declared)
      EXPECT_TRUE(used.count(l)) << l << " is declared literal but no explanation uses it";
  }
}
