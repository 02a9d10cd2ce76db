#include <sstream>
#include <string>

#include "report/document.hpp"

namespace kneewalk::figures::report_doc {

namespace {

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

// Captions are authored in the specs with a few inline tags (θ<sub>1</sub>); everything else in
// them, like every other text on the page, is escaped. Only these bare tags come back as tags.
std::string markup_html(const std::string& s) {
  std::string o = escape(s);
  for (const char* tag : {"sub", "sup", "i", "b", "em"})
    for (const std::string close : {"", "/"}) {
      const std::string escaped = "&lt;" + close + tag + "&gt;", real = "<" + close + tag + ">";
      for (auto at = o.find(escaped); at != std::string::npos; at = o.find(escaped, at + real.size()))
        o.replace(at, escaped.size(), real);
    }
  return o;
}

// The page's style, and its test hooks: the page needs no script to work.
const char* const kHead =
    "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
    "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
    "<title>kneewalk — reproduction report</title>\n<style>\n"
    "body{font-family:'DejaVu Sans',sans-serif;max-width:60rem;margin:0 auto;padding:1rem;line-height:1.45;color:#222}\n"
    "img{max-width:100%;height:auto;border:1px solid #ddd;background:#fff}\n"
    "figure{margin:1.5rem 0}figcaption{font-size:.9rem;color:#444}\n"
    ".origin{font-size:.8rem;margin:.3rem 0 0}code{font-size:.85rem;overflow-wrap:anywhere}\n"
    // Numbers and tolerances (whose bases name JSON pointers) break anywhere, so no table is
    // wider than the page for want of a break; headers, ids (at their hyphens) and the prose
    // columns (where, claim, printed) only between words. The verdict comes first and stays put (sticky) while a
    // table too wide for a phone scrolls inside its container: it is in view at any width.
    ".table-wrap{overflow-x:auto}table{border-collapse:collapse;font-size:.85rem;width:100%}\n"
    "th,td{border:1px solid #ccc;padding:.3rem .4rem;vertical-align:top;text-align:left;overflow-wrap:anywhere}\n"
    "th{overflow-wrap:normal}.claims-wrap td:nth-child(n+2):nth-child(-n+5){overflow-wrap:break-word}\n"
    "th.verdict,td.verdict{position:sticky;left:0;z-index:1;background:#fff;min-width:6.5rem;overflow-wrap:normal}\n"
    "@media (max-width:44rem){.claims-wrap table{min-width:46rem}}\n"
    ".reproduced :is(.verdict,.category),.badge.reproduced{background:#d8f5d8}\n"
    ".differs-explained :is(.verdict,.category),.badge.differs-explained{background:#fff2c2}\n"
    ".not-reproduced :is(.verdict,.category),.badge.not-reproduced{background:#f8d0d0}\n"
    ".not-computed :is(.verdict,.category),.badge.not-computed{background:#eee}\n"

    "h1{font-size:1.6rem;line-height:1.25}@media (max-width:44rem){h1{font-size:1.25rem}}\n"
    ".contents{display:flex;flex-wrap:wrap;gap:.1rem 1.4rem;list-style:none;padding:0;font-size:.9rem;margin:.3rem 0 1rem}\n"
    ".contents .readings{flex-basis:100%;font-size:.8rem}\n"
    ".categories td{overflow-wrap:normal}\n"
    ".thumbs{display:grid;grid-template-columns:repeat(auto-fill,minmax(8rem,1fr));gap:.6rem;margin:1rem 0}\n"
    ".thumbs a{display:block;text-decoration:none;color:#222;font-size:.75rem;text-align:center}\n"
    ".thumbs img{width:100%;height:5rem;object-fit:contain}\n"
    ".badge{display:block;margin-top:.2rem;padding:.1rem .2rem;border-radius:.2rem;font-size:.7rem}\n"
    ".badge.none{background:#f4f4f4;color:#666}\n"
    // Two videos side by side where the page is wide enough, one above the other on a phone.
    ".videos{display:grid;grid-template-columns:repeat(auto-fill,minmax(22rem,1fr));gap:0 1rem}\n"
    ".videos figure{margin:.5rem 0}video{width:100%;height:auto;background:#000}\n"
    ".video-missing{padding:1rem;background:#f4f4f4}\n</style>\n"
    // Test hooks only; the page needs no script to work. Each image's decoded width; the layout
    // the browser test checks (page height, where the verdict columns, the totals and the first
    // video are); and, only when the test asks (#play-videos), each video loaded and played.
    "<script>addEventListener('load',()=>{for(const i of document.images)i.dataset.loaded=i.naturalWidth;\n"
    "const d=document.body.dataset,v=[...document.querySelectorAll('th.verdict')].map(e=>e.getBoundingClientRect()),"
    "top=s=>{const e=document.querySelector(s);return e?Math.round(e.getBoundingClientRect().top+scrollY):-1};\n"
    "d.viewport=innerWidth;d.height=document.documentElement.scrollHeight;"
    "d.verdictLeft=Math.round(Math.min(...v.map(r=>r.left)));d.verdictRight=Math.round(Math.max(...v.map(r=>r.right)));"
    "d.verdictColumns=v.length;d.totalsTop=top('.totals');d.firstVideoTop=top('.video-entry');"
    "d.overflow=document.documentElement.scrollWidth>innerWidth?1:0});\n"
    "addEventListener('DOMContentLoaded',()=>{if(location.hash!=='#play-videos')return;"
    "for(const v of document.querySelectorAll('video')){"
    "v.addEventListener('loadeddata',()=>{v.dataset.loaded=v.videoWidth;v.play().catch(e=>v.dataset.error=e.name)});"
    "v.addEventListener('timeupdate',()=>{if(v.currentTime>0)v.dataset.played=1});"
    "v.addEventListener('error',()=>v.dataset.error='load');v.load()}})</script>\n"
    "</head><body>\n";

std::string html(const Inline& in) {
  std::string o;
  for (const Run& r : in) {
    switch (r.kind) {
      case Run::Kind::Text: o += escape(r.text); break;
      case Run::Kind::Bold: o += "<b>" + escape(r.text) + "</b>"; break;
      case Run::Kind::Italic: o += "<i>" + escape(r.text) + "</i>"; break;
      case Run::Kind::Code: o += "<code>" + escape(r.text) + "</code>"; break;
      case Run::Kind::Small: o += "<small>" + escape(r.text) + "</small>"; break;
      case Run::Kind::Markup: o += markup_html(r.text); break;
      case Run::Kind::Note: o += "<br><small>" + escape(r.text) + "</small>"; break;
      case Run::Kind::Link:
        // A link with nowhere to go (a source file of an installed copy) is shown as its path.
        if (r.href.empty())
          o += "<code>" + escape(r.text) + "</code>";
        else
          o += "<a" + (r.css.empty() ? std::string() : " class=\"" + escape(r.css) + "\"") + " href=\"" +
               escape(r.href) + "\">" + escape(r.text) + "</a>";
        break;
    }
  }
  return o;
}

std::string attr(const char* name, const std::string& value) {
  return value.empty() ? "" : std::string(" ") + name + "=\"" + escape(value) + "\"";
}

struct HtmlWriter {
  std::ostringstream& h;

  void operator()(const Heading& x) const {
    h << "<h" << x.level << attr("id", x.id) << ">" << escape(x.title) << "</h" << x.level << ">\n";
  }
  void operator()(const Paragraph& x) const { h << "<p" << attr("class", x.css) << ">" << html(x.content) << "</p>\n"; }
  void operator()(const List& x) const {
    h << "<ul>\n";
    for (const Inline& item : x.items) h << "<li>" << html(item) << "</li>\n";
    h << "</ul>\n";
  }
  void operator()(const Table& x) const {
    h << "<div" << attr("class", x.wrap_css) << "><table" << attr("class", x.css) << "><thead><tr>";
    for (const Cell& c : x.header) h << "<th" << attr("class", c.css) << ">" << html(c.content) << "</th>";
    h << "</tr></thead><tbody>\n";
    for (const Row& r : x.rows) {
      h << "<tr" << attr("class", r.css) << attr("id", r.id) << ">";
      for (const Cell& c : r.cells) h << "<td" << attr("class", c.css) << ">" << html(c.content) << "</td>";
      h << "</tr>\n";
    }
    h << "</tbody></table></div>\n";
  }
  void operator()(const Contents& x) const {
    h << "<nav aria-label=\"Contents\"><h2 id=\"contents\">Contents</h2><ol class=\"contents\">\n";
    for (std::size_t i = 0; i < x.sections.size(); ++i) {
      if (i == x.readings_at && !x.readings.empty()) {
        h << "<li class=\"readings\">" << escape(x.readings_label) << ":";
        for (const auto& r : x.readings) h << " <a href=\"#" << escape(r.id) << "\">" << escape(r.title) << "</a>;";
        h << "</li>\n";
      }
      h << "<li><a href=\"#" << escape(x.sections[i].id) << "\">" << escape(x.sections[i].title) << "</a></li>\n";
    }
    h << "</ol></nav>\n";
  }
  void operator()(const Thumbs& x) const {
    h << "<nav class=\"thumbs\" aria-label=\"" << escape(x.label) << "\">\n";
    for (const auto& f : x.entries) {
      h << "<a href=\"#" << escape(f.id) << "\">";
      if (f.present) h << "<img src=\"" << escape(f.id) << ".png\" alt=\"" << escape(f.alt) << "\" loading=\"lazy\">";
      h << escape(f.id) << ". " << escape(f.title) << "<span class=\"badge " << escape(f.badge_css) << "\">"
        << escape(f.badge) << "</span></a>\n";
    }
    h << "</nav>\n";
  }
  void operator()(const Figure& f) const {
    const std::string id = escape(f.id);
    h << "<figure id=\"" << id << "\">";
    if (f.present)
      h << "<img src=\"" << id << ".png\" alt=\"" << escape(f.alt) << "\" loading=\"lazy\">";
    else
      h << "<p><b>missing</b></p>";
    h << "<figcaption><b>" << id << ". " << escape(f.title) << ".</b> " << markup_html(f.caption)
      << (f.ci ? " <i>(computed at CI resolution)</i>" : "") << " <a href=\"" << id << ".pdf\">PDF</a> · <a href=\""
      << id << ".svg\">SVG</a> · <a href=\"data/" << id << ".csv\">data</a> · <span class=\"badge-text\">"
      << escape(f.badge) << "</span>\n<p class=\"origin\">" << html(f.origin) << "</p></figcaption></figure>\n";
  }
  void operator()(const Videos& x) const {
    h << "<div class=\"videos\">\n";
    for (const Video& v : x.entries) {
      const std::string name = escape(v.name), title = escape(v.title), mp4 = name + ".mp4";
      h << "<figure class=\"video-entry\" id=\"video-" << name << "\">";
      if (!v.present) {
        h << "<div class=\"video-missing\">not built — <code>make videos</code></div><figcaption>" << title
          << "</figcaption></figure>\n";
        continue;
      }
      h << "<video controls muted playsinline preload=\"none\"";
      if (v.poster) h << " poster=\"" << name << ".poster.png\"";
      h << " aria-label=\"" << title << "\"><source src=\"" << mp4 << "\" type=\"video/mp4\"><a href=\"" << mp4 << "\">"
        << mp4 << "</a></video><figcaption>" << title << " (<a href=\"" << mp4 << "\">MP4</a>)</figcaption></figure>\n";
    }
    h << "</div>\n";
  }
  void operator()(const LandmarkBegin& x) const {
    h << "<section" << attr("id", x.id) << attr("aria-label", x.label) << ">\n";
  }
  void operator()(const LandmarkEnd&) const { h << "</section>\n"; }
};

}  // namespace

std::string to_html(const Document& d) {
  std::ostringstream h;
  h << kHead << "<h1>" << escape(d.title) << "</h1>\n";
  for (const Block& b : d.blocks) std::visit(HtmlWriter{h}, b);
  h << "</body></html>\n";
  return h.str();
}

}  // namespace kneewalk::figures::report_doc
