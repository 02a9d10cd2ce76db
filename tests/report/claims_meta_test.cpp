// Every claim of paper/claims.toml can fail: its verdict changes when "ours" moves by twice its
// tolerance away from the print (a close check), is reflected across its bound (less/greater)
// or flips (true/false); and a claim that does not reproduce does once "ours" is the print.
// "Ours" is the value in figures/data when `make figures` has run, else the printed value.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <nlohmann/json.hpp>

#include "report/claims.hpp"
#include "report/report.hpp"
#include "io/dataset.hpp"

namespace fs = std::filesystem;
using kneewalk::figures::Claim;
using kneewalk::figures::ClaimKind;
using kneewalk::figures::judge;
using kneewalk::figures::Verdict;
using nlohmann::json;

namespace {

const fs::path kSource = KNEEWALK_SOURCE_DIR;

std::vector<Claim> claims() { return kneewalk::figures::load_claims((kSource / "paper/claims.toml").string()); }

// The value that satisfies the claim exactly as printed.
json printed(const Claim& c) {
  if (c.check == "true" || c.check == "false") return c.check == "true";
  if (c.check == "close") return c.value.size() == 1 ? json(c.value[0]) : json(c.value);
  if (c.check == "close-any") return json::array({c.value[0]});
  return c.value[0] + (c.check == "less" ? -1.0 : 1.0) * std::max(1.0, std::abs(c.value[0]));
}

json map_numbers(const json& j, const std::function<double(double, std::size_t)>& f) {
  if (!j.is_array()) return f(j.get<double>(), 0);
  json out = json::array();
  for (std::size_t i = 0; i < j.size(); ++i) out.push_back(f(j[i].get<double>(), i));
  return out;
}

// "Ours" moved so that a reproduced claim must fail.
json away(const Claim& c, const json& ours) {
  if (ours.is_boolean()) return !ours.get<bool>();
  if (c.check == "less" || c.check == "greater")  // reflected across the bound
    return map_numbers(ours, [&](double x, std::size_t) { return 2.0 * c.value[0] - x; });
  return map_numbers(ours, [&](double x, std::size_t i) {
    const double v = c.value[c.check == "close" ? i : 0];
    return x + (x >= v ? 2.0 : -2.0) * c.tolerance;
  });
}

json ours_of(const Claim& c) {
  const auto r = kneewalk::figures::evaluate(c, (kSource / "figures/data").string());
  return r.ours ? *r.ours : printed(c);
}

}  // namespace

TEST(ClaimsCanFail, EveryClaimChangesVerdictWhenOursMoves) {
  int moved = 0;
  for (const Claim& c : claims()) {
    SCOPED_TRACE(c.id);
    const json ours = ours_of(c);
    const Verdict v = judge(c, ours).verdict;
    if (v == Verdict::Reproduced) {
      EXPECT_NE(judge(c, away(c, ours)).verdict, Verdict::Reproduced)
          << "ours " << ours.dump() << " moved to " << away(c, ours).dump();
    } else {
      // Not reproduced (or null: nothing found): the printed value must reproduce.
      EXPECT_EQ(judge(c, printed(c)).verdict, Verdict::Reproduced) << "ours " << ours.dump();
      if (!ours.is_null()) {
        EXPECT_NE(judge(c, away(c, printed(c))).verdict, Verdict::Reproduced);
      }
    }
    ++moved;
  }
  EXPECT_GE(moved, 80);
}

// A range end read from a sweep must be able to come out as "the grid ended it": then the
// field is null and the claim is not reproduced.
TEST(ClaimsCanFail, AGridEndIsNotAMatch) {
  int ends = 0;
  for (const Claim& c : claims())
    if (c.field.ends_with("/range_end")) {
      ++ends;
      EXPECT_NE(judge(c, nullptr).verdict, Verdict::Reproduced) << c.id;
    }
  EXPECT_GE(ends, 9);
}

// Every close check says where its tolerance comes from, and an "expected" verdict below
// "reproduced" is explained: load_claims enforces both, so a file without them is refused.
TEST(ClaimsCanFail, ToleranceWithoutBasisIsRefused) {
  const fs::path f = fs::temp_directory_path() / ("kneewalk_claims_" + std::to_string(::getpid()) + ".toml");
  {
    std::ofstream o(f);
    o << "[[claims]]\nid='x'\nwhere='w'\nclaim='c'\nprinted='p'\ndataset='d'\nfield='/f'\ncheck='close'\nvalue=1.0\n"
         "tolerance=0.1\n";
  }
  EXPECT_THROW(kneewalk::figures::load_claims(f.string()), std::runtime_error);
  fs::remove(f);
}

TEST(ClaimsCanFail, ConsistencyChecksAreCountedApart) {
  int consistency = 0, reproduction = 0;
  for (const Claim& c : claims()) (c.kind == ClaimKind::Consistency ? consistency : reproduction)++;
  EXPECT_GE(consistency, 8);
  EXPECT_GE(reproduction, 60);
}

// The report counts consistency checks apart and lists every shortfall in "Not reproduced".
TEST(Report, ShortfallsHaveTheirSectionAndConsistencyIsCountedApart) {
  const fs::path dir = fs::temp_directory_path() / ("kneewalk_report_unit_" + std::to_string(::getpid()));
  fs::create_directories(dir / "specs");
  fs::create_directories(dir / "data");
  kneewalk::io::Dataset d({"x"});
  d.add_row({"1"});
  kneewalk::io::write_dataset((dir / "data/d.csv").string(), d, {{"a", 1.0}, {"b", 2.0}, {"ok", true}});
  {
    std::ofstream o(dir / "claims.toml");
    auto claim = [&](const char* id, const char* field, double value, const char* extra) {
      o << "[[claims]]\nid='" << id << "'\nwhere='w'\nclaim='c'\nprinted='p'\ndataset='d'\nfield='" << field
        << "'\ncheck='close'\nvalue=" << value << "\ntolerance=0.1\ntolerance_basis='printed digits'\n"
        << extra << "\n";
    };
    claim("same", "/a", 1.0, "");
    claim("off", "/b", 1.0, "explanation='ours is 2'\nexpected='differs-explained'");
    o << "[[claims]]\nid='identity'\nwhere='w'\nclaim='c'\nprinted='p'\ndataset='d'\nfield='/ok'\ncheck='true'\n"
         "kind='consistency'\n";
  }
  kneewalk::figures::ReportInputs in;
  in.claims = (dir / "claims.toml").string();
  in.specs_dir = (dir / "specs").string();
  in.data_dir = (dir / "data").string();
  in.out_dir = dir.string();
  const auto sum = kneewalk::figures::write_report(in);
  EXPECT_EQ(sum.totals(),
            "1 reproduced, 1 differ (explained), 0 not reproduced, 0 not computed, of 2 claims; consistency checks "
            "(not counted as reproductions): 1 hold, 0 fail, 0 not computed, of 1");
  std::stringstream md;
  md << std::ifstream(dir / "REPORT.md").rdbuf();
  const std::string text = md.str();
  const auto section = text.find("## Not reproduced");
  ASSERT_NE(section, std::string::npos);
  EXPECT_NE(text.find("[off](#claim-off)", section), std::string::npos);
  EXPECT_EQ(text.find("[same](#claim-same)", section), std::string::npos);
  EXPECT_NE(text.find("## Consistency checks"), std::string::npos);
  EXPECT_TRUE(sum.problems().empty());
  fs::remove_all(dir);
}

TEST(Report, NoShortfallNoSection) {
  const fs::path dir = fs::temp_directory_path() / ("kneewalk_report_unit2_" + std::to_string(::getpid()));
  fs::create_directories(dir / "specs");
  fs::create_directories(dir / "data");
  kneewalk::io::Dataset d({"x"});
  d.add_row({"1"});
  kneewalk::io::write_dataset((dir / "data/d.csv").string(), d, {{"a", 1.0}});
  std::ofstream(dir / "claims.toml") << "[[claims]]\nid='same'\nwhere='w'\nclaim='c'\nprinted='p'\ndataset='d'\n"
                                        "field='/a'\ncheck='less'\nvalue=2.0\n";
  kneewalk::figures::ReportInputs in{(dir / "claims.toml").string(), (dir / "specs").string(), (dir / "data").string(),
                                     dir.string()};
  kneewalk::figures::write_report(in);
  std::stringstream md;
  md << std::ifstream(dir / "REPORT.md").rdbuf();
  EXPECT_EQ(md.str().find("## Not reproduced"), std::string::npos);
  fs::remove_all(dir);
}
