#include "plot/png_meta.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace kneewalk::plot {
namespace {

constexpr std::string_view kSignature("\x89PNG\r\n\x1a\n", 8);
// Signature, then IHDR: length (4), type (4), 13 data bytes, CRC (4).
constexpr std::size_t kAfterIhdr = 8 + 4 + 4 + 13 + 4;

void put_u32(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>((v >> shift) & 0xff));
}

std::uint32_t get_u32(std::string_view s, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(s[at + i]);
  return v;
}

std::string chunk(std::string_view type, std::string_view data) {
  std::string out;
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  std::string body(type);
  body.append(data);
  out += body;
  put_u32(out, png_crc32(body));
  return out;
}

void check_header(std::string_view png) {
  if (png.size() < kAfterIhdr || png.substr(0, 8) != kSignature || png.substr(12, 4) != "IHDR")
    throw std::invalid_argument("kneewalk::plot: not a PNG stream (no signature and IHDR)");
}

std::string insert_after_ihdr(std::string_view png, std::string_view chunks) {
  check_header(png);
  std::string out(png.substr(0, kAfterIhdr));
  out.append(chunks);
  out.append(png.substr(kAfterIhdr));
  return out;
}

bool is_ascii_text(std::string_view s) {
  for (unsigned char c : s)
    if (c >= 0x7f || (c < 0x20 && c != '\n')) return false;
  return true;
}

void check_keyword(const std::string& key) {
  const bool ok = !key.empty() && key.size() <= 79 && key.front() != ' ' && key.back() != ' ' &&
                  key.find("  ") == std::string::npos &&
                  std::all_of(key.begin(), key.end(), [](unsigned char c) { return c >= 0x20 && c < 0x7f; });
  if (!ok) throw std::invalid_argument("kneewalk::plot: \"" + key + "\" is not a valid PNG text keyword");
}

std::string latin1_to_utf8(std::string_view s) {
  std::string out;
  for (unsigned char c : s) {
    if (c < 0x80) {
      out.push_back(static_cast<char>(c));
    } else {
      out.push_back(static_cast<char>(0xc0 | (c >> 6)));
      out.push_back(static_cast<char>(0x80 | (c & 0x3f)));
    }
  }
  return out;
}

}  // namespace

std::uint32_t png_crc32(std::string_view bytes) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xffffffffu;
  for (unsigned char b : bytes) c = table[(c ^ b) & 0xff] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

std::string png_add_text(std::string_view png, const Metadata& text) {
  std::string chunks;
  for (const auto& [key, value] : text) {
    check_keyword(key);
    if (value.find('\0') != std::string::npos)
      throw std::invalid_argument("kneewalk::plot: PNG text \"" + key + "\" contains a NUL byte");
    if (is_ascii_text(value)) {
      chunks += chunk("tEXt", key + '\0' + value);
    } else {
      // keyword, NUL, compression flag 0, method 0, empty language tag, NUL,
      // empty translated keyword, NUL, UTF-8 text.
      chunks += chunk("iTXt", key + std::string("\0\0\0\0\0", 5) + value);
    }
  }
  return insert_after_ihdr(png, chunks);
}

std::string png_add_dpi(std::string_view png, double dpi) {
  std::string data;
  const auto per_metre = static_cast<std::uint32_t>(std::lround(dpi / 0.0254));
  put_u32(data, per_metre);
  put_u32(data, per_metre);
  data.push_back('\1');  // unit: metre
  return insert_after_ihdr(png, chunk("pHYs", data));
}

Metadata png_text(std::string_view png) {
  if (png.size() < 8 || png.substr(0, 8) != kSignature)
    throw std::runtime_error("kneewalk::plot: not a PNG stream (bad signature)");
  Metadata text;
  std::size_t at = 8;
  while (at < png.size()) {
    if (png.size() - at < 12) throw std::runtime_error("kneewalk::plot: truncated PNG chunk");
    const std::uint32_t length = get_u32(png, at);
    if (png.size() - at - 12 < length) throw std::runtime_error("kneewalk::plot: truncated PNG chunk");
    const std::string_view body = png.substr(at + 4, 4 + length);
    const std::string_view type = body.substr(0, 4);
    const std::string_view data = body.substr(4);
    if (png_crc32(body) != get_u32(png, at + 8 + length))
      throw std::runtime_error("kneewalk::plot: CRC mismatch in PNG chunk " + std::string(type));
    at += 12 + length;
    if (type == "IEND") break;
    const std::size_t nul = data.find('\0');
    if (nul == std::string_view::npos) continue;
    const std::string key(data.substr(0, nul));
    if (type == "tEXt") {
      text[key] = latin1_to_utf8(data.substr(nul + 1));
    } else if (type == "iTXt" && data.size() > nul + 2 && data[nul + 1] == '\0') {
      // Skip compression flag and method, language tag, translated keyword.
      const std::size_t lang_end = data.find('\0', nul + 3);
      const std::size_t tkey_end = lang_end == std::string_view::npos ? lang_end : data.find('\0', lang_end + 1);
      if (tkey_end != std::string_view::npos) text[key] = std::string(data.substr(tkey_end + 1));
    }
  }
  return text;
}

Metadata read_png_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("kneewalk::plot: cannot open '" + path + "'");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return png_text(bytes);
}

}  // namespace kneewalk::plot
