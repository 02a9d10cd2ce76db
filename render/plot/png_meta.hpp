#pragma once
// Provenance in PNG files: text chunks that Cairo's PNG writer cannot add.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

namespace kneewalk::plot {

using Metadata = std::map<std::string, std::string>;

// CRC-32 as PNG chunks use it (ISO 3309, the same as zlib's crc32).
std::uint32_t png_crc32(std::string_view bytes);

// A copy of `png` with one text chunk per entry, placed right after IHDR.
// ASCII values go in tEXt; other values in iTXt, whose text is UTF-8 (tEXt is
// Latin-1). Keys must be 1-79 printable ASCII characters without leading,
// trailing or double spaces (the PNG keyword rules); throws std::invalid_argument
// otherwise, or when `png` does not start with a PNG signature and IHDR.
std::string png_add_text(std::string_view png, const Metadata& text);

// Inserts a pHYs chunk so viewers and layout programs know the print size.
std::string png_add_dpi(std::string_view png, double dpi);

// The tEXt and uncompressed iTXt entries of a PNG in memory or on disk, in
// UTF-8. Throws std::runtime_error on a missing file, a bad signature,
// a truncated chunk or a chunk whose CRC does not match.
Metadata png_text(std::string_view png);
Metadata read_png_text(const std::string& path);

}  // namespace kneewalk::plot
