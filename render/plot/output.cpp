#include "plot/output.hpp"

#include <cctype>
#include <map>
#include <stdexcept>
#include <utility>

namespace kneewalk::plot {
namespace {

std::string xml_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default:
        // XML 1.0 has no way to write other control characters, even as references.
        out += (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') ? '?' : c;
    }
  }
  return out;
}

}  // namespace

namespace detail {

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

std::string encode_png(cairo_surface_t* surface) {
  std::string png;
  const cairo_status_t status = cairo_surface_write_to_png_stream(surface, append_to_string, &png);
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("kneewalk::plot: PNG encoding failed: ") + cairo_status_to_string(status));
  return png;
}

std::string svg_normalize(std::string_view svg) {
  static constexpr std::string_view kPrefixes[] = {"image", "surface"};
  static constexpr std::string_view kImageTag = "<image ";
  static constexpr std::string_view kNearest =
      "<image image-rendering=\"optimizeSpeed\" style=\"image-rendering:pixelated\" ";
  std::map<std::pair<std::string_view, std::string_view>, int> renamed;
  std::map<std::string_view, int> used;
  std::string out;
  out.reserve(svg.size() + 256);
  std::size_t i = 0;
  while (i < svg.size()) {
    if (svg.compare(i, kImageTag.size(), kImageTag) == 0) {
      out += kNearest;
      i += kImageTag.size();
      continue;
    }
    const char c = svg[i];
    out += c;
    ++i;
    // Ids appear as id="image5" and are referenced as "#image5" or url(#image5).
    if (c != '"' && c != '#') continue;
    for (std::string_view prefix : kPrefixes) {
      if (svg.compare(i, prefix.size(), prefix) != 0) continue;
      std::size_t end = i + prefix.size();
      while (end < svg.size() && std::isdigit(static_cast<unsigned char>(svg[end]))) ++end;
      if (end == i + prefix.size() || end == svg.size() || (svg[end] != '"' && svg[end] != ')')) continue;
      const std::string_view number = svg.substr(i + prefix.size(), end - i - prefix.size());
      auto [it, fresh] = renamed.try_emplace({prefix, number}, 0);
      if (fresh) it->second = ++used[prefix];
      out += prefix;
      out += std::to_string(it->second);
      i = end;
      break;
    }
  }
  return out;
}

std::string svg_add_metadata(std::string_view svg, const Metadata& meta) {
  const std::size_t open = svg.find("<svg");
  const std::size_t close = open == std::string_view::npos ? open : svg.find('>', open);
  if (close == std::string_view::npos) throw std::invalid_argument("kneewalk::plot: no <svg> element");
  std::string block = "\n<metadata id=\"provenance\">\n<kw:provenance xmlns:kw=\"urn:kneewalk:provenance\">\n";
  for (const auto& [key, value] : meta)
    block += "<kw:item key=\"" + xml_escape(key) + "\">" + xml_escape(value) + "</kw:item>\n";
  block += "</kw:provenance>\n</metadata>";
  std::string out(svg.substr(0, close + 1));
  out += block;
  out += svg.substr(close + 1);
  return out;
}

}  // namespace detail
}  // namespace kneewalk::plot
