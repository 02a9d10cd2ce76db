// The report's document and its two writers: whatever the document says, the page and the
// Markdown both say; each escapes in its own syntax and keeps authored inline tags.
#include <gtest/gtest.h>

#include <string>

#include "report/document.hpp"

namespace {

namespace d = kneewalk::figures::report_doc;

d::Document every_block() {
  d::Document doc{"A title", {}};
  doc.blocks.push_back(d::LandmarkBegin{"verdict", "Verdict"});
  doc.blocks.push_back(d::Heading{2, "first", "First heading"});
  doc.blocks.push_back(d::Paragraph{{d::text("plain words "), d::bold("bold words"), d::italic("italic words"),
                                     d::code("code words"), d::small("small words")},
                                    "summary"});
  doc.blocks.push_back(d::LandmarkEnd{});
  doc.blocks.push_back(d::Contents{{{"first", "First heading"}}, 0, "Readings", {{"table-x", "A reading"}}});
  doc.blocks.push_back(d::List{{{d::link("a link", "#first")}, {d::link("src/unlinked.cpp", "")}}});
  d::Table t{{{{d::text("column one")}, "verdict"}, {{d::text("column two")}, ""}}, {}, "", "table-wrap"};
  t.rows.push_back({{{{d::text("reproduced"), d::note("an explanation")}, "verdict"}, {{d::text("a | b")}, ""}},
                    "claim",
                    "claim-x"});
  doc.blocks.push_back(t);
  doc.blocks.push_back(d::Thumbs{"Figures", {{"fig01", "The model", "alt words", "1 reproduced", "reproduced", true}}});
  doc.blocks.push_back(
      d::Figure{"fig02",
                "Pumping",
                "alt of two",
                "θ<sub>1</sub> rises",
                true,
                true,
                "no claims",
                {d::text("Spec "), d::link("paper/specs/fig02.toml", "../paper/specs/fig02.toml", "src")},
                3});
  doc.blocks.push_back(d::Videos{{{"gait_2d", "The gait", true, true}, {"gait_3d", "In 3-D", false, false}}});
  return doc;
}

TEST(ReportDocument, BothWritersSayEveryTextOfTheDocument) {
  const d::Document doc = every_block();
  const std::string html = d::to_html(doc), md = d::to_markdown(doc);
  for (const char* words : {"A title",
                            "First heading",
                            "plain words",
                            "bold words",
                            "italic words",
                            "code words",
                            "small words",
                            "Readings",
                            "A reading",
                            "a link",
                            "src/unlinked.cpp",
                            "column one",
                            "column two",
                            "an explanation",
                            "The model",
                            "1 reproduced",
                            "Pumping",
                            "no claims",
                            "paper/specs/fig02.toml",
                            "The gait",
                            "In 3-D",
                            "computed at CI resolution"}) {
    EXPECT_NE(html.find(words), std::string::npos) << "page lacks: " << words;
    EXPECT_NE(md.find(words), std::string::npos) << "Markdown lacks: " << words;
  }
}

TEST(ReportDocument, EachWriterEscapesInItsOwnSyntax) {
  d::Document doc{"t", {}};
  doc.blocks.push_back(d::Paragraph{{d::text("<script>x</script> & \"q\"")}, ""});
  d::Table t{{{{d::text("h")}, ""}}, {}, "", ""};
  t.rows.push_back({{{{d::text("a | b")}, ""}}, "", ""});
  doc.blocks.push_back(t);
  doc.blocks.push_back(d::Figure{"f", "T", "", "x<sub>1</sub> <script>", false, false, "", {}, 3});
  const std::string html = d::to_html(doc), md = d::to_markdown(doc);
  EXPECT_NE(html.find("&lt;script&gt;x&lt;/script&gt; &amp; &quot;q&quot;"), std::string::npos);
  EXPECT_EQ(html.find("<script>x"), std::string::npos);
  // Authored captions keep their bare inline tags and nothing else.
  EXPECT_NE(html.find("x<sub>1</sub> &lt;script&gt;"), std::string::npos);
  EXPECT_NE(md.find("| a \\| b |"), std::string::npos);
  EXPECT_NE(html.find("<td>a | b</td>"), std::string::npos);
}

TEST(ReportDocument, ALinkWithNowhereToGoIsShownAsItsPath) {
  d::Document doc{"t", {{d::Paragraph{{d::link("src/x.cpp", ""), d::link("y", "y.html", "src")}, ""}}}};
  const std::string html = d::to_html(doc), md = d::to_markdown(doc);
  EXPECT_NE(html.find("<code>src/x.cpp</code>"), std::string::npos);
  EXPECT_NE(html.find("<a class=\"src\" href=\"y.html\">y</a>"), std::string::npos);
  EXPECT_NE(md.find("`src/x.cpp`"), std::string::npos);
  EXPECT_NE(md.find("[y](y.html)"), std::string::npos);
}

TEST(ReportDocument, TheLandmarkWrapsItsBlocksOnThePageOnly) {
  const d::Document doc = every_block();
  const std::string html = d::to_html(doc), md = d::to_markdown(doc);
  const auto open = html.find("<section id=\"verdict\" aria-label=\"Verdict\">"), close = html.find("</section>");
  ASSERT_NE(open, std::string::npos);
  ASSERT_NE(close, std::string::npos);
  const auto inside = html.find("First heading");
  EXPECT_LT(open, inside);
  EXPECT_LT(inside, close);
  EXPECT_EQ(md.find("section"), std::string::npos);
}

}  // namespace
