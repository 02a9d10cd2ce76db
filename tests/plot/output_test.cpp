// The three output formats: validity, metadata, determinism, safe saving.
#include <gtest/gtest.h>

#include <cmath>

#include "demo_figure.hpp"
#include "io/atomic_file.hpp"
#include "plot/output.hpp"
#include "plot/stick.hpp"
#include "test_util.hpp"

namespace kneewalk::plot {
namespace {

using testing::Pixels;
using testing::read_file;
using testing::TempDir;

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

Figure small_figure() {
  Figure fig(PhysicalSize::mm(100, 50), 1, 2);
  fig.set_dpi(150);
  fig.set_metadata(meta::figure_id, "fig-test");
  fig.set_metadata(meta::parameters, "a=1 b=2");
  Axes& a = fig.add_panel(0, 0);
  a.plot(std::vector<double>{0, 1, 2}, std::vector<double>{0, 1, 0}, {.label = "θ₁"});
  a.set_xlabel("<i>t</i> [s]").legend();
  Axes& b = fig.add_panel(0, 1);
  b.image({2, 1, 4, {255, 0, 0, 255, 0, 0, 255, 128}}, {0, 1}, {0, 1});
  b.set_ylabel("θ̇₂");
  return fig;
}

TEST(Output, PngDecodesAtSizeTimesDpi) {
  const Figure fig = small_figure();
  const Pixels p(fig.render(Format::Png));
  ASSERT_TRUE(p.ok());
  EXPECT_EQ(p.width(), std::lround(100 / 25.4 * 150));  // 591
  EXPECT_EQ(p.height(), std::lround(50 / 25.4 * 150));  // 295
  EXPECT_EQ(fig.pixel_size(), std::make_pair(p.width(), p.height()));
  EXPECT_EQ(p.at(1, 1), (testing::Rgb{255, 255, 255}));  // white background
}

TEST(Output, PdfIsCompleteAndCarriesMetadata) {
  Figure fig = small_figure();
  fig.set_date("2001-02-03T04:05:06Z");
  const std::string pdf = fig.render(Format::Pdf);
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  const std::string tail = pdf.substr(pdf.find_last_not_of("\r\n") - 4, 5);
  EXPECT_EQ(tail, "%%EOF");
  EXPECT_TRUE(contains(pdf, "/Title (fig-test)"));
  EXPECT_TRUE(contains(pdf, "/Subject (a=1 b=2)"));
  EXPECT_TRUE(contains(pdf, "figure_id=fig-test"));  // in /Keywords
  EXPECT_TRUE(contains(pdf, "commit="));
  EXPECT_TRUE(contains(pdf, "/Creator (kneewalk"));
  EXPECT_TRUE(contains(pdf, "20010203040506"));      // creation and modification date
  EXPECT_TRUE(contains(pdf, "/Interpolate false"));  // rasters stay unsmoothed
}

TEST(Output, SvgIsCompleteAndCarriesMetadata) {
  Figure fig = small_figure();
  fig.set_metadata("note", "a < b & \"c\"");
  const std::string svg = fig.render(Format::Svg);
  const std::size_t open = svg.find("<svg");
  ASSERT_NE(open, std::string::npos);
  EXPECT_TRUE(contains(svg, "</svg>"));
  EXPECT_TRUE(contains(svg, "width=\"283.46"));  // 100 mm in points
  EXPECT_TRUE(contains(svg, "pt\""));
  const std::size_t meta = svg.find("<metadata");
  ASSERT_NE(meta, std::string::npos);
  // Right after the opening tag.
  EXPECT_EQ(svg.find_first_not_of("\n", svg.find('>', open) + 1), meta);
  EXPECT_TRUE(contains(svg, "<kw:item key=\"figure_id\">fig-test</kw:item>"));
  EXPECT_TRUE(contains(svg, "<kw:item key=\"note\">a &lt; b &amp; &quot;c&quot;</kw:item>"));
  EXPECT_TRUE(contains(svg, "image-rendering:pixelated"));
}

TEST(Output, PngCarriesProvenance) {
  const Metadata m = png_text(small_figure().render(Format::Png));
  EXPECT_EQ(m.at(meta::figure_id), "fig-test");
  EXPECT_EQ(m.at(meta::parameters), "a=1 b=2");
  EXPECT_FALSE(m.at(meta::commit).empty());
  EXPECT_TRUE(contains(m.at(meta::versions), "cairo "));
}

const char* name(Format f) { return f == Format::Png ? "Png" : f == Format::Pdf ? "Pdf" : "Svg"; }

class Deterministic : public ::testing::TestWithParam<Format> {};

TEST_P(Deterministic, SameFigureSameBytes) {
  const Figure fig = demo::make_figure();
  const std::string first = fig.render(GetParam());
  const std::string second = fig.render(GetParam());
  ASSERT_GT(first.size(), 1000u);
  EXPECT_TRUE(first == second);
  // A second, separately built figure: no hidden state (ids, counters, dates) leaks in.
  EXPECT_TRUE(demo::make_figure().render(GetParam()) == first);
}

TEST_P(Deterministic, ContentChangesBytes) {
  Figure fig = small_figure();
  const std::string before = fig.render(GetParam());
  fig.set_metadata(meta::parameters, "a=1 b=3");
  EXPECT_FALSE(fig.render(GetParam()) == before);
}

INSTANTIATE_TEST_SUITE_P(AllFormats, Deterministic, ::testing::Values(Format::Png, Format::Pdf, Format::Svg),
                         [](const auto& info) { return std::string(name(info.param)); });

TEST(Output, SvgIdsRenumbered) {
  // Cairo numbers images from a process-wide counter; the output must not.
  const std::string svg = detail::svg_normalize(
      "<svg><image id=\"image17\"/><g id=\"surface9\"><use xlink:href=\"#image17\"/>"
      "<use xlink:href=\"#image23\"/><path clip-path=\"url(#image23)\"/></g></svg>");
  EXPECT_EQ(svg,
            "<svg><image image-rendering=\"optimizeSpeed\" style=\"image-rendering:pixelated\" id=\"image1\"/>"
            "<g id=\"surface1\"><use xlink:href=\"#image1\"/><use xlink:href=\"#image2\"/>"
            "<path clip-path=\"url(#image2)\"/></g></svg>");
}

TEST(Save, PicksFormatByExtension) {
  TempDir dir;
  const Figure fig = small_figure();
  for (const char* name : {"f.png", "f.pdf", "f.svg", "UPPER.PNG"}) {
    const auto path = dir.path() / name;
    fig.save(path);
    const std::string bytes = read_file(path);
    EXPECT_EQ(bytes, fig.render(format_for(path))) << name;
  }
  EXPECT_EQ(dir.entries().size(), 4u);  // no temporaries left
}

TEST(Save, ReplacesAnExistingFile) {
  TempDir dir;
  const auto path = dir.path() / "f.svg";
  io::write_file_atomic((path).string(), "old");
  small_figure().save(path);
  EXPECT_EQ(read_file(path).rfind("<?xml", 0), 0u);
  EXPECT_EQ(dir.entries().size(), 1u);
}

TEST(Save, UnknownExtensionThrowsNamingThePath) {
  TempDir dir;
  const auto path = dir.path() / "figure.jpg";
  try {
    small_figure().save(path);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_TRUE(contains(what, path.string())) << what;
    EXPECT_TRUE(contains(what, ".jpg")) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
  EXPECT_THROW(small_figure().save(dir.path() / "noext"), std::invalid_argument);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Save, UnwritablePathThrowsNamingThePathAndLeavesNothing) {
  TempDir dir;
  // A regular file where a directory should be: fails even for root.
  io::write_file_atomic((dir.path() / "plain").string(), "x");
  const auto path = dir.path() / "plain" / "figure.png";
  try {
    small_figure().save(path);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), path.string())) << e.what();
  }
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"plain"});
  EXPECT_THROW(small_figure().save("/nonexistent-kneewalk-dir/figure.pdf"), std::runtime_error);
}

TEST(Save, RenameFailureLeavesNoTemporary) {
  TempDir dir;
  // The target is a non-empty directory: the temporary is written, the rename fails.
  std::filesystem::create_directories(dir.path() / "busy.png" / "inside");
  EXPECT_THROW(small_figure().save(dir.path() / "busy.png"), std::runtime_error);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"busy.png"});
}

}  // namespace

// Readable parameters in gtest's failure messages.
void PrintTo(Format f, std::ostream* os) { *os << name(f); }

}  // namespace kneewalk::plot
