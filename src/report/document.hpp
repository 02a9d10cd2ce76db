#pragma once
// The report as a document, built once and written twice: as a self-contained HTML page and as
// Markdown. The document holds what the report says (headings, paragraphs, tables, lists, the
// figure thumbnails, figures and videos) and nothing of either syntax; each writer decides only
// how a block looks in its format, so the two can never say different things.
#include <string>
#include <variant>
#include <vector>

namespace kneewalk::figures::report_doc {

// A run of inline text. Text is plain and escaped by the writer; Markup is authored text with a
// few inline tags (a caption's θ<sub>1</sub>), which HTML keeps and Markdown passes through;
// a Note is a remark on the text before it (a verdict's explanation).
struct Run {
  enum class Kind { Text, Bold, Italic, Code, Small, Markup, Note, Link };
  Kind kind = Kind::Text;
  std::string text;
  std::string href;  // Link: where it goes; empty: shown unlinked as a path
  std::string css;   // Link: a class for the page's style and tests
};
using Inline = std::vector<Run>;
Run text(std::string s);
Run bold(std::string s);
Run italic(std::string s);
Run code(std::string s);
Run small(std::string s);
Run markup(std::string s);
Run note(std::string s);
Run link(std::string s, std::string href, std::string css = "");

struct Heading {
  int level = 2;
  std::string id, title;
};

struct Paragraph {
  Inline content;
  std::string css;  // a class for the page's style and its tests; empty: none
};

struct List {
  std::vector<Inline> items;
};

struct Cell {
  Inline content;
  std::string css;  // "verdict": the column kept in view while the table scrolls
};
struct Row {
  std::vector<Cell> cells;
  std::string css, id;
};
struct Table {
  std::vector<Cell> header;
  std::vector<Row> rows;
  std::string css;       // of the table
  std::string wrap_css;  // of its scrolling container
};

// The contents: every section, with the readings' tables as one entry of sub-links.
struct Contents {
  struct Entry {
    std::string id, title;
  };
  std::vector<Entry> sections;
  std::size_t readings_at = 0;  // the readings' entry comes before sections[readings_at]
  std::string readings_label;
  std::vector<Entry> readings;
};

// Every figure at a glance: a thumbnail each, with its verdict badge.
struct Thumbs {
  struct Entry {
    std::string id, title, alt, badge, badge_css;
    bool present = false;  // its PNG is there
  };
  std::string label;
  std::vector<Entry> entries;
};

struct Figure {
  std::string id, title, alt, caption;  // caption: Markup
  bool present = false;                 // its PNG is there
  bool ci = false;                      // computed at the spec's CI resolution
  std::string badge;
  Inline origin;  // its spec, its code and the commands that recompute it
  int level = 3;  // as a section of the Markdown
};

struct Video {
  std::string name, title;
  bool present = false, poster = false;
};
struct Videos {
  std::vector<Video> entries;
};

// The blocks between a LandmarkBegin and its LandmarkEnd are one landmark of the page (the verdict
// that opens it); Markdown has no such thing and shows just the blocks.
struct LandmarkBegin {
  std::string id, label;
};
struct LandmarkEnd {};

using Block =
    std::variant<Heading, Paragraph, List, Table, Contents, Thumbs, Figure, Videos, LandmarkBegin, LandmarkEnd>;

struct Document {
  std::string title;
  std::vector<Block> blocks;
};

std::string to_html(const Document& d);
std::string to_markdown(const Document& d);

}  // namespace kneewalk::figures::report_doc
