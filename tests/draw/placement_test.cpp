// Every paper figure keeps its legends off the data and its labels off the lines. Checked on the
// plot's own geometry (plot::Figure::geometry: where the legend and each label went, and every
// sample and line piece drawn), not on pixels, so a failure names the panel, the box and what
// it covers. Also: the PDFs embed their fonts (pdffonts) and are byte-deterministic.
//
// Datasets: the build's own (figures/data, written by `make figures` before `make test` runs
// the tests) where present; otherwise computed here, the parameter studies and the basin at a
// coarser grid (the placement rule is the same at any resolution; the test stays fast).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "figure_test_data.hpp"
#include "draw/figure_render.hpp"

using namespace kneewalk;
using namespace kneewalk::figures::testing;
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kAll = {"fig01", "fig02", "fig03", "fig04", "fig05", "fig06", "fig07", "fig08",
                                       "fig09", "fig10", "fig11", "fig12", "fig13", "fig14", "fig15", "fig16"};

// The paper spec with its grids coarsened: sweeps 5 times coarser, no readings table (four more
// sweeps), a small basin and ball.
figures::Spec coarse_spec(const std::string& id) {
  toml::table t = toml::parse_file(kSource + "/paper/specs/" + id + ".toml");
  if (auto* sweep = t["sweep"].as_table()) sweep->insert_or_assign("step", 5 * t["sweep"]["step"].value_or(0.01));
  t.erase("readings");
  if (auto* basin = t["basin"].as_table()) basin->insert_or_assign("res", 13);
  if (auto* ball = t["ball"].as_table()) ball->insert_or_assign("directions", 6);
  const fs::path dir = work_dir() / "coarse";
  fs::create_directories(dir);
  const fs::path path = dir / (id + ".toml");
  std::ofstream(path) << t;
  return figures::Spec::load(path.string());
}

bool heavy(const std::string& id) { return id == "fig12" || id == "fig13" || id == "fig14" || id == "fig15"; }

struct Rendered {
  std::string data_dir;
  std::vector<std::pair<std::string, std::vector<plot::PanelGeometry>>> figures;  // out_base, panels
  std::vector<std::string> pdf_twice;  // the first figure's PDF, rendered twice
};

// Renders a paper figure from its datasets, collecting what each saved figure drew.
Rendered render(const std::string& id) {
  Rendered r;
  const fs::path built = fs::path(kSource) / "figures/data" / (id + ".csv");
  figures::Spec spec = paper_spec(id);
  if (fs::exists(built)) {
    r.data_dir = built.parent_path().string();
  } else if (heavy(id)) {
    spec = coarse_spec(id);
    r.data_dir = (work_dir() / "coarse").string();
    pipeline::figure_stages(id).data(spec, r.data_dir, {});
  } else {
    r.data_dir = data_of(id).parent_path().string();
  }
  figures::set_figure_observer([&](const std::string& out, const plot::Figure& fig) {
    r.figures.emplace_back(out, fig.geometry());
    if (r.pdf_twice.empty()) r.pdf_twice = {fig.render(plot::Format::Pdf), fig.render(plot::Format::Pdf)};
  });
  const fs::path out_dir = work_dir() / "placement";
  fs::create_directories(out_dir);
  // The geometry is in points; the PNG only has to be written.
  pipeline::figure_stages(id).render(spec.with_dpi(20), r.data_dir, (out_dir / id).string());
  figures::set_figure_observer({});
  return r;
}

std::string box_text(const plot::Rect& b) {
  char s[96];
  std::snprintf(s, sizeof s, "[%.1f, %.1f  %.1f x %.1f pt]", b.x, b.y, b.w, b.h);
  return s;
}

class FigurePlacement : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(FigurePlacement, LegendsCoverNoDataAndLabelsCrossNoLine) {
  const Rendered r = render(GetParam());
  ASSERT_FALSE(r.figures.empty());
  for (const auto& [out, panels] : r.figures) {
    for (std::size_t p = 0; p < panels.size(); ++p) {
      const plot::PanelGeometry& g = panels[p];
      const std::string where = fs::path(out).filename().string() + " panel " + std::to_string(p + 1);
      if (g.legend) {
        int covered = 0, crossed = 0;
        for (const plot::Point& s : g.samples) covered += plot::inside(s, *g.legend);
        for (const plot::Segment& s : g.lines) crossed += plot::crosses(s, *g.legend);
        EXPECT_EQ(covered, 0) << where << ": the legend " << box_text(*g.legend) << " covers " << covered
                              << " data samples";
        EXPECT_EQ(crossed, 0) << where << ": the legend " << box_text(*g.legend) << " lies on " << crossed
                              << " line pieces";
      }
      for (std::size_t i = 0; i < g.labels.size(); ++i) {
        // A tenth of a point in from the logical box: a line that only touches it is clear.
        const plot::Rect box = plot::inflated(g.labels[i], -0.1);
        int crossed = 0;
        for (const plot::Segment& s : g.lines) crossed += plot::crosses(s, box);
        EXPECT_EQ(crossed, 0) << where << ": label '" << g.label_text[i] << "' " << box_text(g.labels[i]) << " crosses "
                              << crossed << " line pieces";
        for (std::size_t j = 0; j < i; ++j)
          EXPECT_FALSE(box.overlaps(g.labels[j]))
              << where << ": labels '" << g.label_text[i] << "' and '" << g.label_text[j] << "' overlap";
        if (g.legend) {
          EXPECT_FALSE(box.overlaps(*g.legend)) << where << ": label '" << g.label_text[i] << "' under the legend";
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Paper, FigurePlacement, ::testing::ValuesIn(kAll),
                         [](const auto& info) { return info.param; });

namespace {

std::string run(const std::string& cmd) {
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return {};
  std::string out;
  std::array<char, 4096> buf;
  for (std::size_t n; (n = std::fread(buf.data(), 1, buf.size(), p)) > 0;) out.append(buf.data(), n);
  pclose(p);
  return out;
}

}  // namespace

// pdffonts lists each font of a PDF with an "emb" column; every one must say yes, or a reader
// without DejaVu would see another font (and other line breaks) in the journal's PDF.
TEST(FigurePdf, EmbedsEveryFontAndIsByteDeterministic) {
  ASSERT_EQ(std::system("command -v pdffonts >/dev/null 2>&1"), 0)
      << "no pdffonts (scripts/deps.sh core installs poppler-utils)";
  for (const std::string id : {"fig01", "fig09", "fig10"}) {
    const Rendered r = render(id);
    ASSERT_EQ(r.pdf_twice.size(), 2u) << id;
    EXPECT_EQ(r.pdf_twice[0], r.pdf_twice[1]) << id << ": two renders of the same figure differ";
    const fs::path pdf = work_dir() / "placement" / (id + "_fonts.pdf");
    std::ofstream(pdf, std::ios::binary) << r.pdf_twice[0];
    const std::string listing = run("pdffonts '" + pdf.string() + "' 2>&1");
    // name type encoding emb sub uni object ID: the header, a rule, then one row per font.
    std::istringstream in(listing);
    std::string line;
    int fonts = 0;
    for (int n = 0; std::getline(in, line); ++n) {
      if (n < 2) continue;
      std::istringstream cols(line);
      std::vector<std::string> c;
      for (std::string w; cols >> w;) c.push_back(w);
      ASSERT_GE(c.size(), 7u) << id << ": unexpected pdffonts line: " << line;
      // The last five columns: emb sub uni object-number generation.
      EXPECT_EQ(c[c.size() - 5], "yes") << id << ": font not embedded: " << line;
      ++fonts;
    }
    EXPECT_GE(fonts, 1) << id << ": pdffonts found no font:\n" << listing;
  }
}

namespace {

// fig16's spec with a [plot] line added.
figures::Spec fig16_with(const std::string& plot_line) {
  std::ifstream in(kSource + "/paper/specs/fig16.toml");
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  text.replace(text.find("[plot]\n"), 7, "[plot]\n" + plot_line + "\n");
  const fs::path path = work_dir() / "fig16_pinned.toml";
  std::ofstream(path) << text;
  return figures::Spec::load(path.string());
}

plot::Rect label_box(const std::string& markup, const figures::Spec& spec) {
  plot::Rect box{};
  figures::set_figure_observer([&](const std::string&, const plot::Figure& fig) {
    const plot::PanelGeometry g = fig.geometry().at(0);
    for (std::size_t i = 0; i < g.labels.size(); ++i)
      if (g.label_text[i] == markup) box = g.labels[i];
  });
  pipeline::figure_stages("fig16").render(spec.with_dpi(20), data_of("fig16").parent_path().string(),
                                          (work_dir() / "placement" / "fig16_pinned").string());
  figures::set_figure_observer({});
  return box;
}

}  // namespace

// A spec's plot.label_places keeps a label where it says, crossing lines or not; a bad entry is
// refused naming the file.
TEST(FigurePlacementPin, SpecPinsASchematicLabel) {
  fs::create_directories(work_dir() / "placement");
  const std::string theta12 = "θ<sub>12</sub>";
  const plot::Rect free = label_box(theta12, paper_spec("fig16"));
  const plot::Rect east = label_box(theta12, fig16_with("label_places = [\"" + theta12 + "@e\"]"));
  const plot::Rect west = label_box(theta12, fig16_with("label_places = [\"" + theta12 + "@w\"]"));
  EXPECT_GT(east.x, west.x + west.w) << "e and w pins should put the label on either side of its point";
  EXPECT_TRUE(free.x != east.x || free.y != east.y || free.x != west.x || free.y != west.y);
  try {
    label_box(theta12, fig16_with("label_places = [\"" + theta12 + "@up\"]"));
    ADD_FAILURE() << "a bad place was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("fig16_pinned.toml: plot.label_places"), std::string::npos) << e.what();
  }
}
