// Schematic figures (1, 3, 5, 16) are drawn from the models: their datasets must carry the
// models' own lengths, angles and masses, and follow a change of parameters. Also the CSV
// quoting that lets a dataset hold text labels.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <map>
#include <nlohmann/json.hpp>

#include "figure_test_data.hpp"
#include "spec/schematic.hpp"
#include "model/kneed_biped.hpp"

using namespace kneewalk;
using namespace kneewalk::figures::testing;
using figures::Mark;
namespace fs = std::filesystem;

namespace {

// Data of a modified spec go to their own directory, away from the paper figures' cache.
fs::path scratch() {
  static const fs::path dir = work_dir() / "modified";
  fs::create_directories(dir);
  return dir;
}

figures::Schematic schematic_of(const std::string& spec_path) {
  const figures::Spec spec = figures::Spec::load(spec_path);
  pipeline::figure_stages(spec.id()).data(spec, scratch().string(), {});
  return figures::Schematic::from_dataset(io::read_csv((scratch() / (spec.id() + ".csv")).string()));
}
figures::Schematic paper_schematic(const std::string& id, nlohmann::json* meta = nullptr) {
  if (meta) *meta = sidecar(id);
  return figures::Schematic::from_dataset(dataset(id));
}

double length(const figures::SchematicMark& m) { return std::hypot(m.b.x - m.a.x, m.b.z - m.a.z); }

std::map<std::string, const figures::SchematicMark*> by_label(const figures::Schematic& s, Mark kind) {
  std::map<std::string, const figures::SchematicMark*> out;
  for (const auto& m : s.marks())
    if (m.mark == kind) out[m.label] = &m;
  return out;
}

std::vector<const figures::SchematicMark*> all(const figures::Schematic& s, Mark kind) {
  std::vector<const figures::SchematicMark*> out;
  for (const auto& m : s.marks())
    if (m.mark == kind) out.push_back(&m);
  return out;
}

// The kneed robot's lengths by their labels in Figs. 1 and 16.
std::map<std::string, double> kneed_lengths(const BipedParams& p) {
  return {{"<i>l</i>", p.l},
          {"<i>r</i><sub>1</sub>", p.r1()},
          {"<i>R</i>", p.R},
          {"<i>a</i><sub>2</sub>", p.a2},
          {"<i>a</i><sub>3</sub>", p.a3},
          {"<i>r</i><sub>2</sub>", p.r2},
          {"<i>r</i><sub>3</sub>", p.r3},
          {"<i>a</i><sub>3</sub> − <i>R</i>", p.a3 - p.R}};
}

void expect_fig01_true_to(const figures::Schematic& s, const BipedParams& p, const std::vector<double>& posture) {
  const auto lengths = kneed_lengths(p);
  const auto dims = all(s, Mark::Dimension);
  ASSERT_EQ(dims.size(), 7u);
  for (const auto* d : dims) {
    ASSERT_TRUE(lengths.count(d->label)) << d->label;
    EXPECT_NEAR(length(*d), lengths.at(d->label), 1e-12) << d->label;
  }
  const auto angles = by_label(s, Mark::Angle);
  for (int i = 0; i < 3; ++i) {
    const std::string name = "θ<sub>" + std::to_string(i + 1) + "</sub>";
    ASSERT_TRUE(angles.count(name)) << name;
    EXPECT_NEAR(angles.at(name)->b.z - angles.at(name)->b.x, posture[i], 1e-12) << name;
  }
  double total = 0;
  for (const auto* m : all(s, Mark::Mass)) total += m->value;
  EXPECT_NEAR(total, p.m1() + p.mH + p.m2 + p.m3, 1e-12);
  // Both feet: an arc of radius R.
  const auto arcs = all(s, Mark::Arc);
  ASSERT_EQ(arcs.size(), 2u);
  for (const auto* a : arcs) EXPECT_DOUBLE_EQ(a->value, p.R);
}

}  // namespace

TEST(DatasetCsv, TextCellsWithCommasAndQuotesRoundTrip) {
  io::Dataset d({"label", "value"});
  d.add_row({"(<i>x</i>, <i>z</i>)", "1"});
  d.add_row({"say \"hi\"", "2"});
  d.add_row({"plain", "3"});
  const std::string path = (scratch() / "quoted.csv").string();
  io::write_dataset(path, d, {});
  const io::Dataset back = io::read_csv(path);
  ASSERT_EQ(back.rows(), 3u);
  EXPECT_EQ(back.strings("label"), (std::vector<std::string>{"(<i>x</i>, <i>z</i>)", "say \"hi\"", "plain"}));
  EXPECT_EQ(back.numbers("value"), (std::vector<double>{1, 2, 3}));
}

TEST(DatasetCsv, NumericTablesAreWrittenWithoutQuotes) {
  io::Dataset d({"t", "x"});
  d.add_row({io::number(0.5), io::number(-1.25)});
  const std::string path = (scratch() / "plain.csv").string();
  io::write_dataset(path, d, {});
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(text, "t,x\n0.5,-1.25\n");
}

TEST(DatasetCsv, UnterminatedQuoteNamesFileAndLine) {
  const std::string path = (scratch() / "broken.csv").string();
  std::ofstream(path) << "a,b\n1,2\n\"open,3\n";
  try {
    io::read_csv(path);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":3: unterminated"), std::string::npos) << e.what();
  }
}

TEST(DatasetCsv, LineBreakInACellIsRefused) {
  io::Dataset d({"label"});
  d.add_row({"two\nlines"});
  EXPECT_THROW(io::write_dataset((scratch() / "nl.csv").string(), d, {}), std::invalid_argument);
  EXPECT_FALSE(fs::exists(scratch() / "nl.csv"));
}

TEST(Schematic, RoundTripsThroughItsDataset) {
  figures::Schematic s;
  s.panel(0, "first").add(Mark::Link, {0, 0}, {0.1, 0.9});
  s.panel(1, "second").dimension({0, 0}, {1, 0}, 0.1, "(<i>a</i>, <i>b</i>)", "s");
  s.angle_from_vertical({0, 0}, 0.3, 0.2, "θ", false);
  const figures::Schematic back = figures::Schematic::from_dataset(s.dataset());
  ASSERT_EQ(back.marks().size(), s.marks().size());
  EXPECT_EQ(back.panels(), 2);
  for (std::size_t i = 0; i < s.marks().size(); ++i) {
    const auto &a = s.marks()[i], &b = back.marks()[i];
    EXPECT_EQ(a.mark, b.mark);
    EXPECT_EQ(a.panel, b.panel);
    EXPECT_EQ(a.label, b.label);
    EXPECT_EQ(a.place, b.place);
    EXPECT_EQ(a.a.x, b.a.x);
    EXPECT_EQ(a.b.z, b.b.z);
    EXPECT_EQ(a.value, b.value);
  }
  // The hanging angle is measured from the downward vertical.
  EXPECT_NEAR(back.marks().back().b.x, std::numbers::pi, 1e-15);
}

TEST(Schematic, UnknownMarkOrPlaceNamesTheRow) {
  figures::Schematic s;
  s.add(Mark::Link, {0, 0}, {1, 1});
  io::Dataset d = s.dataset();
  io::Dataset bad(d.columns());
  std::vector<std::string> row;
  for (std::size_t c = 0; c < d.columns().size(); ++c) row.push_back(d.cell(0, c));
  row[d.index("mark")] = "spline";
  bad.add_row(row);
  EXPECT_THROW(
      {
        try {
          figures::Schematic::from_dataset(bad);
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("row 1: unknown mark 'spline'"), std::string::npos) << e.what();
          throw;
        }
      },
      std::runtime_error);
}

TEST(SchematicFigures, Fig01CarriesTableOneAndThePosture) {
  nlohmann::json meta;
  const figures::Schematic s = paper_schematic("fig01", &meta);
  const figures::Spec spec = paper_spec("fig01");
  expect_fig01_true_to(s, spec.biped(), spec.numbers("schematic.posture"));
}

TEST(SchematicFigures, Fig01FollowsAChangeOfParameters) {
  // Another robot of the Section 6.1 family: a2 + a3 = 1 m, r2 = a2/2, r3 = a3/2, a bigger foot.
  const std::string path = (scratch() / "fig01.toml").string();
  std::ofstream(path) << "id = \"fig01\"\n[model]\na2 = 0.45\na3 = 0.55\nr2 = 0.225\nr3 = 0.275\nR = 0.55\n"
                         "[schematic]\nposture = [0.1, -0.3, 0.4]\n";
  const figures::Schematic s = schematic_of(path);
  BipedParams p;
  p.a2 = 0.45, p.a3 = 0.55, p.r2 = 0.225, p.r3 = 0.275, p.R = 0.55;
  expect_fig01_true_to(s, p, {0.1, -0.3, 0.4});
}

TEST(SchematicFigures, Fig03CarriesTheTelescopicParameters) {
  nlohmann::json meta;
  const figures::Schematic s = paper_schematic("fig03", &meta);
  const double l = meta["model"]["l"], b1 = meta["model"]["b1"], Am = meta["reference"]["Am"];
  const auto dims = by_label(s, Mark::Dimension);
  ASSERT_EQ(dims.size(), 3u);
  EXPECT_NEAR(length(*dims.at("<i>l</i>")), l, 1e-12);
  EXPECT_NEAR(length(*dims.at("<i>b</i><sub>1</sub>")), b1, 1e-12);
  // Half the settling time into the step eq. (2) has the mass at its highest, b2 = b1 − A_m.
  EXPECT_NEAR(meta["time"].get<double>(), meta["reference"]["Tset"].get<double>() / 2, 1e-12);
  EXPECT_NEAR(length(*dims.at("<i>b</i><sub>2</sub>")), b1 - Am, 1e-12);
  const auto angles = by_label(s, Mark::Angle);
  const auto posture = meta["posture"].get<std::vector<double>>();
  EXPECT_NEAR(angles.at("θ<sub>1</sub>")->b.z, posture[0], 1e-12);
  EXPECT_NEAR(angles.at("θ<sub>2</sub>")->b.z, posture[1], 1e-12);
  // The stance foot on the ground, the shortened swing leg's foot above it.
  const auto legs = all(s, Mark::Link);
  ASSERT_EQ(legs.size(), 2u);
  EXPECT_NEAR(legs[0]->a.z, 0.0, 1e-12);
  EXPECT_GT(legs[1]->b.z, 0.0);
}

TEST(SchematicFigures, Fig05VirtualPendulumReachesTheCentreOfMass) {
  nlohmann::json meta;
  const figures::Schematic s = paper_schematic("fig05", &meta);
  const auto virt = all(s, Mark::Virtual);
  ASSERT_EQ(virt.size(), 1u);
  EXPECT_NEAR(length(*virt[0]), meta["pivot_to_com_model"].get<double>(), 1e-12);
  // The one-link model carries the whole mass at the same distance.
  const auto masses = all(s, Mark::Mass);
  ASSERT_EQ(masses.size(), 3u);
  const BipedParams p;
  EXPECT_NEAR(masses.back()->value, p.m2 + p.m3, 1e-12);
  EXPECT_NEAR(std::hypot(masses.back()->a.x, masses.back()->a.z), meta["pivot_to_com"].get<double>(), 1e-12);
  EXPECT_NEAR(meta["pivot_to_com"].get<double>(), meta["pivot_to_com_model"].get<double>(), 1e-12);
  EXPECT_EQ(s.panels(), 2);
}

TEST(SchematicFigures, Fig16ShowsAConsistentHeelStrike) {
  nlohmann::json meta;
  const figures::Schematic s = paper_schematic("fig16", &meta);
  const BipedParams p;
  // Both feet on the ground, knees straight, legs symmetric (θ1 + θ2 = 0 at the strike).
  const auto q = meta["extended_q"].get<std::vector<double>>();
  ASSERT_EQ(q.size(), 8u);
  EXPECT_NEAR(q[1], p.R, 1e-9);
  EXPECT_NEAR(q[5], p.R, 1e-9);
  EXPECT_NEAR(q[2], q[3], 1e-12);
  EXPECT_NEAR(q[6], q[7], 1e-12);
  EXPECT_NEAR(q[2], -q[6], 1e-8);
  EXPECT_GT(q[4], q[0]);  // leg 2 strikes ahead
  // Eq. (23): the hip reached along either leg is the same point.
  const auto h1 = meta["hip_from_leg1"].get<std::vector<double>>(),
             h2 = meta["hip_from_leg2"].get<std::vector<double>>();
  EXPECT_NEAR(h1[0], h2[0], 1e-12);
  EXPECT_NEAR(h1[1], h2[1], 1e-12);
  for (const auto* d : all(s, Mark::Dimension))
    EXPECT_NEAR(length(*d), kneed_lengths(p).at(d->label), 1e-9) << d->label;
  const auto centres = all(s, Mark::Centre);
  ASSERT_EQ(centres.size(), 2u);
  for (const auto* c : centres) EXPECT_NEAR(c->a.z, p.R, 1e-9);
}

// One registry: every spec of the paper and of the extras has both stages, and nothing else is
// registered.
TEST(FigureRegistry, HoldsExactlyTheSpecs) {
  std::set<std::string> specs;
  for (const char* dir : {"/paper/specs", "/paper/extra"})
    for (const auto& f : std::filesystem::directory_iterator(kneewalk::figures::testing::kSource + dir))
      if (f.path().extension() == ".toml") specs.insert(kneewalk::figures::Spec::load(f.path().string()).id());
  std::set<std::string> registered;
  for (const auto& [id, stages] : kneewalk::pipeline::figure_registry()) {
    registered.insert(id);
    EXPECT_TRUE(stages.data && stages.render) << id;
  }
  EXPECT_EQ(registered, specs);
}
