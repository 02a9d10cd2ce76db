#include <sstream>
#include <string>

#include "report/document.hpp"

namespace kneewalk::figures::report_doc {

namespace {

// Inside a table a '|' would end the cell.
std::string cell_escape(const std::string& s) {
  std::string o;
  for (char c : s) o += (c == '|') ? std::string("\\|") : std::string(1, c);
  return o;
}

std::string markdown(const Inline& in, bool in_table = false) {
  std::string o;
  for (const Run& r : in) {
    const std::string t = in_table ? cell_escape(r.text) : r.text;
    switch (r.kind) {
      case Run::Kind::Text:
      case Run::Kind::Small:
      case Run::Kind::Markup: o += t; break;
      case Run::Kind::Bold: o += "**" + t + "**"; break;
      case Run::Kind::Italic: o += "*" + t + "*"; break;
      case Run::Kind::Code: o += "`" + t + "`"; break;
      case Run::Kind::Note: o += ": " + t; break;
      case Run::Kind::Link: o += r.href.empty() ? "`" + t + "`" : "[" + t + "](" + r.href + ")"; break;
    }
  }
  return o;
}

struct MarkdownWriter {
  std::ostringstream& m;

  // Explicit anchors, so the contents link alike on every Markdown renderer.
  void heading(int level, const std::string& id, const std::string& title) const {
    if (!id.empty()) m << "<a id=\"" << id << "\"></a>\n\n";
    m << std::string(level, '#') << " " << title << "\n\n";
  }
  void operator()(const Heading& x) const { heading(x.level, x.id, x.title); }
  void operator()(const Paragraph& x) const { m << markdown(x.content) << "\n\n"; }
  void operator()(const List& x) const {
    for (const Inline& item : x.items) m << "- " << markdown(item) << "\n";
    m << "\n";
  }
  void operator()(const Table& x) const {
    m << "|";
    for (const Cell& c : x.header) m << " " << markdown(c.content, true) << " |";
    m << "\n|";
    for (std::size_t i = 0; i < x.header.size(); ++i) m << "---|";
    m << "\n";
    for (const Row& r : x.rows) {
      m << "|";
      for (const Cell& c : r.cells) m << " " << markdown(c.content, true) << " |";
      m << "\n";
    }
    m << "\n";
  }
  void operator()(const Contents& x) const {
    heading(2, "contents", "Contents");
    for (std::size_t i = 0; i < x.sections.size(); ++i) {
      if (i == x.readings_at && !x.readings.empty()) {
        m << "- " << x.readings_label << ":\n";
        for (const auto& r : x.readings) m << "  - [" << r.title << "](#" << r.id << ")\n";
      }
      m << "- [" << x.sections[i].title << "](#" << x.sections[i].id << ")\n";
    }
    m << "\n";
  }
  void operator()(const Thumbs& x) const {
    for (const auto& f : x.entries) m << "- [" << f.id << ". " << f.title << "](#" << f.id << "): " << f.badge << "\n";
    m << "\n";
  }
  void operator()(const Figure& f) const {
    heading(f.level, f.id, f.id + ". " + f.title);
    m << (f.present ? "![" + cell_escape(f.alt) + "](" + f.id + ".png)\n\n" : "**missing**\n\n") << f.caption
      << (f.ci ? " *(computed at CI resolution)*" : "") << " [PDF](" << f.id << ".pdf) · [SVG](" << f.id
      << ".svg) · [data](data/" << f.id << ".csv)\n\n"
      << f.badge << ". " << markdown(f.origin) << "\n\n";
  }
  void operator()(const Videos& x) const {
    for (const Video& v : x.entries) {
      if (v.present)
        m << "- [" << v.title << "](" << v.name << ".mp4)\n";
      else
        m << "- " << v.title << ": not built — `make videos`\n";
    }
    m << "\n";
  }
  void operator()(const LandmarkBegin&) const {}
  void operator()(const LandmarkEnd&) const {}
};

}  // namespace

std::string to_markdown(const Document& d) {
  std::ostringstream m;
  m << "# " << d.title << "\n\n";
  for (const Block& b : d.blocks) std::visit(MarkdownWriter{m}, b);
  return m.str();
}

}  // namespace kneewalk::figures::report_doc
