// VideoEncoder and the probe: what lands in the file, and what never does.
#include "video/encoder.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "expect.hpp"
#include "synthetic_walk.hpp"
#include "test_dir.hpp"
#include "video/frame3d.hpp"
#include "video/probe.hpp"
#include "what_of.hpp"

namespace kneewalk::video {
namespace {

using testing::TempDir;

// A frame whose content moves with k, so the encoder has real motion to code. Colours vary
// smoothly: 4:2:0 chroma subsampling would blur sharp colour edges and blunt the comparisons.
std::vector<std::uint8_t> pattern(int w, int h, int k) {
  std::vector<std::uint8_t> px(std::size_t(4) * w * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &px[(std::size_t(y) * w + x) * 4];
      p[0] = std::uint8_t(127.5 + 120 * std::sin((x + 3 * k) / 9.0));
      p[1] = std::uint8_t(y * 255 / h);
      p[2] = std::uint8_t(127.5 + 120 * std::cos((x + y - 2 * k) / 13.0));
      p[3] = 255;
    }
  return px;
}

void encode_pattern(const std::string& path, int w, int h, double fps, int frames, const EncoderOptions& o = {}) {
  VideoEncoder enc(path, w, h, fps, o);
  for (int k = 0; k < frames; ++k) enc.push_frame(pattern(w, h, k).data(), 4 * w);
  enc.finish();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

using test_support::what_of;

TEST(VideoEncoder, OneSecondAt30FpsDecodesAsRequested) {
  TempDir dir;
  const std::string path = dir.file("clip.mp4");
  {
    VideoEncoder enc(path, 320, 240, 30.0);
    EXPECT_EQ(enc.codec(), "libx264");
    for (int k = 0; k < 30; ++k) enc.push_frame(pattern(320, 240, k).data(), 4 * 320);
    EXPECT_EQ(enc.frames(), 30);
    enc.finish();
  }
  const VideoInfo info = probe(path);
  EXPECT_EQ(info.codec, "h264");
  EXPECT_EQ(info.pixel_format, "yuv420p");
  EXPECT_EQ(info.width, 320);
  EXPECT_EQ(info.height, 240);
  EXPECT_EQ(info.frames, 30);
  EXPECT_NEAR(info.duration_s, 1.0, 1.0 / 30);
  EXPECT_NEAR(info.avg_fps, 30.0, 1e-9);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"clip.mp4"});  // temporary file renamed away
}

TEST(VideoEncoder, NtscFrameRateIsKeptExactly) {
  TempDir dir;
  const std::string path = dir.file("ntsc.mp4");
  const double fps = 30000.0 / 1001.0;
  encode_pattern(path, 64, 48, fps, 15);
  const VideoInfo info = probe(path);
  EXPECT_EQ(info.frames, 15);
  EXPECT_NEAR(info.avg_fps, fps, 1e-9);
  EXPECT_NEAR(info.duration_s, 15 / fps, 1.0 / fps);
}

TEST(VideoEncoder, IndexPrecedesMediaSoBrowsersCanStreamIt) {
  TempDir dir;
  const std::string path = dir.file("fast.mp4");
  encode_pattern(path, 64, 48, 24.0, 10);
  const std::string bytes = slurp(path);
  // Walk the top-level MP4 boxes: 32-bit big-endian size, then the 4-character type.
  std::vector<std::string> boxes;
  for (std::size_t at = 0; at + 8 <= bytes.size();) {
    const auto b = [&](std::size_t i) { return std::uint32_t(std::uint8_t(bytes[at + i])); };
    const std::uint32_t size = b(0) << 24 | b(1) << 16 | b(2) << 8 | b(3);
    boxes.push_back(bytes.substr(at + 4, 4));
    if (size < 8) break;
    at += size;
  }
  const auto moov = std::find(boxes.begin(), boxes.end(), "moov");
  const auto mdat = std::find(boxes.begin(), boxes.end(), "mdat");
  ASSERT_NE(moov, boxes.end());
  ASSERT_NE(mdat, boxes.end());
  EXPECT_LT(moov - boxes.begin(), mdat - boxes.begin());
}

TEST(VideoEncoder, SameFramesGiveSameBytesWithoutToolStamps) {
  TempDir dir;
  encode_pattern(dir.file("a.mp4"), 160, 120, 25.0, 20);
  encode_pattern(dir.file("b.mp4"), 160, 120, 25.0, 20);
  const std::string a = slurp(dir.file("a.mp4")), b = slurp(dir.file("b.mp4"));
  EXPECT_FALSE(a.empty());
  EXPECT_TRUE(a == b) << "encodes of the same frames differ (" << a.size() << " vs " << b.size() << " bytes)";
  EXPECT_EQ(a.find("Lavf"), std::string::npos) << "muxer version written despite bitexact";
}

// Heap garbage left by earlier work (here a 3-D renderer) must not leak into the bytes: x264's
// macroblock tree used to read memory it had not written.
TEST(VideoEncoder, SameBytesWhateverRanBefore) {
  TempDir dir;
  encode_pattern(dir.file("a.mp4"), 320, 180, 30.0, 30);
  {
    Renderer3D r(testing::synthetic_walk(0.5, 30.0), 160, 90);
    std::vector<std::uint8_t> px(160 * 90 * 4);
    r.render(3, px.data(), 160 * 4);
  }
  for (std::size_t n = 1 << 10; n <= std::size_t(1) << 22; n <<= 1) {
    const std::vector<std::uint8_t> garbage(n, 0xa5);  // freed, so the encoder may get it
    ASSERT_EQ(garbage[n / 2], 0xa5);
  }
  encode_pattern(dir.file("b.mp4"), 320, 180, 30.0, 30);
  const std::string a = slurp(dir.file("a.mp4")), b = slurp(dir.file("b.mp4"));
  EXPECT_TRUE(a == b) << "encodes of the same frames differ (" << a.size() << " vs " << b.size() << " bytes)";
}

TEST(VideoEncoder, HonoursTheInputPixelOrder) {
  TempDir dir;
  const int w = 64, h = 48;
  const std::uint8_t r = 200, g = 40, b = 90;
  for (PixelOrder order : {PixelOrder::RGBA, PixelOrder::BGRA}) {
    std::vector<std::uint8_t> px(std::size_t(4) * w * h);
    for (std::size_t i = 0; i < px.size(); i += 4) {
      px[i + 0] = order == PixelOrder::RGBA ? r : b;
      px[i + 1] = g;
      px[i + 2] = order == PixelOrder::RGBA ? b : r;
      px[i + 3] = 255;
    }
    const std::string path = dir.file(order == PixelOrder::RGBA ? "rgba.mp4" : "bgra.mp4");
    EncoderOptions o;
    o.input = order;
    VideoEncoder enc(path, w, h, 10.0, o);
    for (int k = 0; k < 3; ++k) enc.push_frame(px.data(), 4 * w);
    enc.finish();
    const RgbImage img = decode_frame_rgb(path, 1);
    ASSERT_EQ(img.width, w);
    ASSERT_EQ(img.height, h);
    const std::uint8_t* c = &img.rgb[(std::size_t(h / 2) * w + w / 2) * 3];
    EXPECT_NEAR(c[0], r, 6);
    EXPECT_NEAR(c[1], g, 6);
    EXPECT_NEAR(c[2], b, 6);
  }
}

TEST(VideoEncoder, PaddedRowsAreAccepted) {
  TempDir dir;
  const int w = 32, h = 16, stride = 4 * w + 64;
  std::vector<std::uint8_t> px(std::size_t(stride) * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) px[std::size_t(y) * stride + 4 * x + 1] = 255;  // green
  const std::string path = dir.file("padded.mp4");
  VideoEncoder enc(path, w, h, 10.0);
  enc.push_frame(px.data(), stride);
  enc.finish();
  const RgbImage img = decode_frame_rgb(path, 0);
  EXPECT_NEAR(img.rgb[(8 * w + 16) * 3 + 1], 255, 6);
  EXPECT_NEAR(img.rgb[(8 * w + 16) * 3 + 0], 0, 6);
}

struct BadSize {
  int w, h;
  const char* culprit;
};

class VideoEncoderBadSize : public ::testing::TestWithParam<BadSize> {};

TEST_P(VideoEncoderBadSize, IsRejectedNamingItAndLeavesNoFile) {
  TempDir dir;
  const BadSize p = GetParam();
  const std::string msg = what_of([&] { VideoEncoder(dir.file("x.mp4"), p.w, p.h, 30.0); });
  EXPECT_CONTAINS(msg, p.culprit);
  EXPECT_EQ(msg.find('\n'), std::string::npos);
  EXPECT_TRUE(dir.entries().empty());
}

INSTANTIATE_TEST_SUITE_P(Sizes, VideoEncoderBadSize,
                         ::testing::Values(BadSize{0, 240, "width 0 must be positive"},
                                           BadSize{320, 0, "height 0 must be positive"}, BadSize{-2, 240, "width -2"},
                                           BadSize{321, 240, "width 321 must be even"},
                                           BadSize{320, 241, "height 241 must be even"},
                                           BadSize{8194, 240, "width 8194 exceeds"},
                                           BadSize{320, 1 << 20, "height 1048576 exceeds"}));

TEST(VideoEncoder, RejectsBadFrameRatesNamingThem) {
  TempDir dir;
  EXPECT_CONTAINS(what_of([&] { VideoEncoder(dir.file("x.mp4"), 320, 240, 0.0); }), "fps 0 must");
  for (double fps : {-5.0, 241.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    const std::string msg = what_of([&] { VideoEncoder(dir.file("x.mp4"), 320, 240, fps); });
    EXPECT_CONTAINS(msg, "fps ");
    EXPECT_CONTAINS(msg, "must be > 0 and <= 240");
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(VideoEncoder, RejectsUnwritablePathsNamingThem) {
  TempDir dir;
  const std::string missing = dir.file("no/such/dir");
  EXPECT_CONTAINS(what_of([&] { VideoEncoder(missing + "/x.mp4", 320, 240, 30.0); }),
                  "directory '" + missing + "' does not exist");

  std::ofstream(dir.file("plain")) << "a file, not a directory";
  EXPECT_CONTAINS(what_of([&] { VideoEncoder(dir.file("plain") + "/x.mp4", 320, 240, 30.0); }),
                  "'" + dir.file("plain") + "' is not a directory");

  EXPECT_CONTAINS(what_of([&] { VideoEncoder(dir.path().string(), 320, 240, 30.0); }), "is a directory");
  EXPECT_CONTAINS(what_of([&] { VideoEncoder("", 320, 240, 30.0); }), "path is empty");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"plain"});
}

TEST(VideoEncoder, RejectsReadOnlyDirectory) {
  if (geteuid() == 0) GTEST_SKIP() << "root may write into read-only directories";
  TempDir dir;
  const std::string ro = dir.file("ro");
  std::filesystem::create_directory(ro);
  chmod(ro.c_str(), 0555);
  EXPECT_CONTAINS(what_of([&] { VideoEncoder(ro + "/x.mp4", 320, 240, 30.0); }),
                  "directory '" + ro + "' is not writable");
  chmod(ro.c_str(), 0755);
  EXPECT_TRUE(std::filesystem::is_empty(ro));
}

TEST(VideoEncoder, AbortedEncodeLeavesNothing) {
  TempDir dir;
  const std::string path = dir.file("aborted.mp4");
  {
    VideoEncoder enc(path, 64, 48, 30.0);
    for (int k = 0; k < 5; ++k) enc.push_frame(pattern(64, 48, k).data(), 4 * 64);
    // Mid-way the video only exists under its temporary name.
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_TRUE(std::filesystem::exists(enc.temp_path()));
    EXPECT_EQ(std::filesystem::path(enc.temp_path()).parent_path(), dir.path());
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(VideoEncoder, AbortedEncodeKeepsThePreviousVideo) {
  TempDir dir;
  const std::string path = dir.file("walk.mp4");
  std::ofstream(path) << "previous video";
  {
    VideoEncoder enc(path, 64, 48, 30.0);
    enc.push_frame(pattern(64, 48, 0).data(), 4 * 64);
  }
  EXPECT_EQ(slurp(path), "previous video");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"walk.mp4"});

  encode_pattern(path, 64, 48, 30.0, 3);  // a finished encode does replace it
  EXPECT_EQ(probe(path).frames, 3);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"walk.mp4"});
}

TEST(VideoEncoder, MisuseIsReportedAndDiscardsTheFile) {
  TempDir dir;
  const std::string path = dir.file("misuse.mp4");
  {
    VideoEncoder enc(path, 64, 48, 30.0);
    EXPECT_CONTAINS(what_of([&] { enc.push_frame(nullptr, 256); }), "null pixel pointer");
    const auto px = pattern(64, 48, 0);
    EXPECT_CONTAINS(what_of([&] { enc.push_frame(px.data(), 100); }), "stride 100");
    EXPECT_CONTAINS(what_of([&] { enc.finish(); }), "no frames");
    EXPECT_CONTAINS(what_of([&] { enc.push_frame(px.data(), 256); }), "after an earlier error");
  }
  EXPECT_TRUE(dir.entries().empty());

  VideoEncoder enc(path, 64, 48, 30.0);
  enc.push_frame(pattern(64, 48, 0).data(), 256);
  enc.finish();
  EXPECT_CONTAINS(what_of([&] { enc.push_frame(pattern(64, 48, 1).data(), 256); }), "after finish()");
  EXPECT_EQ(probe(path).frames, 1);
}

TEST(VideoEncoder, RejectsBadOptions) {
  TempDir dir;
  EncoderOptions o;
  o.crf = 60;
  EXPECT_CONTAINS(what_of([&] { VideoEncoder(dir.file("x.mp4"), 64, 48, 30.0, o); }), "crf 60");
  o = {};
  o.preset = "ludicrous";
  EXPECT_CONTAINS(what_of([&] { VideoEncoder(dir.file("x.mp4"), 64, 48, 30.0, o); }), "preset 'ludicrous'");
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Probe, ReportsUnreadableFilesByName) {
  TempDir dir;
  EXPECT_CONTAINS(what_of([&] { probe(dir.file("missing.mp4")); }), dir.file("missing.mp4"));
  std::ofstream(dir.file("text.mp4")) << "not a video at all";
  EXPECT_CONTAINS(what_of([&] { probe(dir.file("text.mp4")); }), dir.file("text.mp4"));

  encode_pattern(dir.file("short.mp4"), 64, 48, 30.0, 4);
  EXPECT_CONTAINS(what_of([&] { decode_frame_rgb(dir.file("short.mp4"), 4); }), "only 4 frames");
  EXPECT_CONTAINS(what_of([&] { decode_frame_rgb(dir.file("short.mp4"), -1); }), "negative");
}

// The native RGB -> YUV conversion against BT.709's definition: Y = 16 + 219 E'y, Cb, Cr =
// 128 + 224 (E'b - E'y) / 1.8556, 128 + 224 (E'r - E'y) / 1.5748, each rounded.
TEST(ToYuv420, FollowsBt709LimitedRange) {
  struct Rgb {
    int r, g, b;
  };
  for (const Rgb c : {Rgb{0, 0, 0}, {255, 255, 255}, {255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {200, 120, 40}}) {
    for (PixelOrder order : {PixelOrder::RGBA, PixelOrder::BGRA}) {
      const int first = order == PixelOrder::RGBA ? c.r : c.b, third = order == PixelOrder::RGBA ? c.b : c.r;
      std::array<std::uint8_t, 16> px;  // one 2x2 block of the colour, four bytes a pixel
      for (std::size_t i = 0; i < px.size(); i += 4) {
        px[i] = std::uint8_t(first);
        px[i + 1] = std::uint8_t(c.g);
        px[i + 2] = std::uint8_t(third);
        px[i + 3] = 255;
      }
      std::uint8_t y[4], u = 0, v = 0;
      to_yuv420(px.data(), 8, 2, 2, order, {y, &u, &v, 2, 1, 1});
      const double er = c.r / 255.0, eg = c.g / 255.0, eb = c.b / 255.0;
      const double ey = 0.2126 * er + 0.7152 * eg + 0.0722 * eb;
      for (std::uint8_t luma : y) EXPECT_NEAR(luma, 16 + 219 * ey, 0.5 + 1e-9) << c.r << "," << c.g << "," << c.b;
      EXPECT_NEAR(u, 128 + 224 * (eb - ey) / 1.8556, 0.5 + 1e-9) << c.r << "," << c.g << "," << c.b;
      EXPECT_NEAR(v, 128 + 224 * (er - ey) / 1.5748, 0.5 + 1e-9) << c.r << "," << c.g << "," << c.b;
    }
  }
}

// Chroma is the mean of each 2x2 block, so a colour edge inside a block averages.
TEST(ToYuv420, ChromaIsTheBlockMean) {
  std::vector<std::uint8_t> px = {255, 0, 0, 255, 0, 0, 255, 255,   // red, blue
                                  255, 0, 0, 255, 0, 0, 255, 255};  // red, blue
  std::uint8_t y[4], u = 0, v = 0;
  to_yuv420(px.data(), 8, 2, 2, PixelOrder::RGBA, {y, &u, &v, 2, 1, 1});
  std::vector<std::uint8_t> purple(16);
  for (int i = 0; i < 4; ++i) purple[4 * i] = 128, purple[4 * i + 2] = 128;  // (127.5, 0, 127.5)
  std::uint8_t y2[4], u2 = 0, v2 = 0;
  to_yuv420(purple.data(), 8, 2, 2, PixelOrder::RGBA, {y2, &u2, &v2, 2, 1, 1});
  EXPECT_NEAR(u, u2, 1);
  EXPECT_NEAR(v, v2, 1);
  EXPECT_NE(y[0], y[1]);  // luma stays per pixel
}

// Losslessly coded (crf 0), the native conversion and swscale's bit-exact one decode to the same
// pictures within rounding: the faster path changes no colour.
TEST(VideoEncoder, NativeConversionMatchesSwscale) {
  TempDir dir;
  EncoderOptions o;
  o.crf = 0;
  o.converter = EncoderOptions::Converter::Native;
  encode_pattern(dir.file("native.mp4"), 128, 96, 30.0, 3, o);
  o.converter = EncoderOptions::Converter::Swscale;
  encode_pattern(dir.file("swscale.mp4"), 128, 96, 30.0, 3, o);
  const RgbImage a = decode_frame_rgb(dir.file("native.mp4"), 2), b = decode_frame_rgb(dir.file("swscale.mp4"), 2);
  ASSERT_EQ(a.rgb.size(), b.rgb.size());
  double sum = 0;
  int worst = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) {
    const int d = std::abs(int(a.rgb[i]) - int(b.rgb[i]));
    sum += d;
    worst = std::max(worst, d);
  }
  EXPECT_LE(sum / double(a.rgb.size()), 1.0);
  EXPECT_LE(worst, 8);  // at the sharpest chroma edges, where the two 4:2:0 filters differ most
}

TEST(Probe, DecodedFrameMatchesWhatWasEncoded) {
  TempDir dir;
  const std::string path = dir.file("frames.mp4");
  EncoderOptions o;
  o.crf = 10;  // near-lossless, so the comparison can be tight
  encode_pattern(path, 128, 96, 30.0, 6, o);
  const RgbImage img = decode_frame_rgb(path, 3);
  const auto src = pattern(128, 96, 3);
  double err = 0;
  for (int i = 0; i < 128 * 96; ++i)
    for (int c = 0; c < 3; ++c) err += std::abs(int(img.rgb[3 * i + c]) - int(src[4 * i + c]));
  EXPECT_LT(err / (128 * 96 * 3), 3.0);  // measured 1.9: limited range, 4:2:0, crf 10
  // and the neighbouring frame is measurably different, so the index is honoured
  const auto other = pattern(128, 96, 2);
  double err_other = 0;
  for (int i = 0; i < 128 * 96; ++i)
    for (int c = 0; c < 3; ++c) err_other += std::abs(int(img.rgb[3 * i + c]) - int(other[4 * i + c]));
  EXPECT_GT(err_other, 3 * err);  // measured 7x
}

}  // namespace
}  // namespace kneewalk::video
