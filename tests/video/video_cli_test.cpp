// Runs the real `kneewalk video` binary: what a user types, the files it leaves, what they hold.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "expect.hpp"
#include "run_command.hpp"
#include "test_dir.hpp"
#include "video/probe.hpp"

namespace kneewalk::video {
namespace {

using testing::TempDir;

using CliRun = kneewalk::testing::CommandRun;

CliRun run(const std::string& args) {
  return kneewalk::testing::run_command(std::string(KNEEWALK_BIN) + " video " + args);
}

void expect_clip(const std::string& path, int frames, double fps) {
  const VideoInfo info = probe(path);
  EXPECT_EQ(info.codec, "h264");
  EXPECT_EQ(info.pixel_format, "yuv420p");
  EXPECT_EQ(info.width, 320);
  EXPECT_EQ(info.height, 180);
  EXPECT_EQ(info.frames, frames);
  EXPECT_NEAR(info.duration_s, frames / fps, 0.5 / fps);
  EXPECT_NEAR(info.avg_fps, fps, 1e-6);
}

class VideoCliView : public ::testing::TestWithParam<const char*> {};

TEST_P(VideoCliView, OneSecondClipDecodesAsAsked) {
  TempDir dir;
  const std::string out = dir.file("walk.mp4");
  const CliRun r = run("--seconds 1 --fps 30 --size 320x180 --view " + std::string(GetParam()) + " --out " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(r.out, "");  // no progress bar when stderr is not a terminal
  expect_clip(out, 30, 30.0);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"walk.mp4"});  // no temporary left over
}

INSTANTIATE_TEST_SUITE_P(Views, VideoCliView, ::testing::Values("2d", "3d"));

TEST(VideoCli, DoublePendulumClip) {
  TempDir dir;
  const std::string out = dir.file("pendulum.mp4");
  const CliRun r = run("--subject pendulum --seconds 1 --fps 30 --size 320x180 --out " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  expect_clip(out, 30, 30.0);
}

const std::string kTelescopic = std::string(" --subject telescopic --spec ") + KNEEWALK_TELESCOPIC_SPEC;

TEST(VideoCli, TelescopicBipedClip) {
  TempDir dir;
  const std::string out = dir.file("telescopic.mp4");
  const CliRun r = run("--seconds 1 --fps 30 --size 320x180 --out " + out + kTelescopic);
  ASSERT_EQ(r.code, 0) << r.out;
  expect_clip(out, 30, 30.0);
}

TEST(VideoCli, TelescopicStepsEndAtTheLastHeelStrike) {
  TempDir dir;
  const std::string out = dir.file("steps.mp4");
  const CliRun r = run("--steps 2 --fps 30 --size 320x180 --out " + out + kTelescopic);
  ASSERT_EQ(r.code, 0) << r.out;
  // Its gait's step lasts 0.619 s: frames at 0, 1/30, ... up to the second strike at 1.238 s.
  EXPECT_EQ(probe(out).frames, 38);
}

TEST(VideoCli, WholeStepsEndAtTheLastHeelStrike) {
  TempDir dir;
  const std::string out = dir.file("steps.mp4");
  const CliRun r = run("--steps 1 --fps 30 --size 320x180 --out " + out);
  ASSERT_EQ(r.code, 0) << r.out;
  const VideoInfo info = probe(out);
  // One step of the paper's gait lasts about 0.7 s: frames at 0, 1/30, ... up to the strike.
  EXPECT_GE(info.frames, 15);
  EXPECT_LE(info.frames, 40);
}

TEST(VideoCli, BadInputIsAOneLineErrorNamingTheCulpritAndLeavesNoFile) {
  TempDir dir;
  const std::string out = dir.file("bad.mp4");
  const std::string quick = " --seconds 0.2 --fps 10 --size 64x36";
  struct Case {
    std::string args, culprit;
  } cases[] = {
      {"--out " + out + " --seconds 0.2 --size 0x0", "--size"},
      {"--out " + out + " --seconds 0.2 --size 641x480", "width 641"},
      {"--out " + out + " --seconds 0.2 --size 640x481", "height 481"},
      {"--out " + out + " --seconds 0.2 --size big", "--size"},
      {"--out " + out + " --seconds 0.2 --fps 0", "fps"},
      {"--out " + out + " --seconds 0.2 --fps=-5", "fps"},
      {"--out " + out + " --view 4d" + quick, "--view"},
      {"--out " + dir.file("missing/dir/x.mp4") + quick, "missing/dir"},
      {"--out " + dir.path().string() + quick, "is a directory"},
      {"--out " + out + " --init -0.2548,0.3,0.9 --seconds 2 --fps 10 --size 64x36", "stepped-back"},
      {"--out " + out + " --Am 0.1 --seconds 3 --fps 10 --size 64x36", "scuffed"},
      {"--out " + out + " --steps 2 --seconds 1", "--steps"},
      {"--out " + out + " --subject pendulum --steps 2", "--steps"},
      {"--out " + out + " --init 1,2" + quick, "--init"},
      {"--out " + out + " --subject hopper" + quick, "--subject"},
      {"--out " + out + " --view 3d" + quick + kTelescopic, "--view"},
      {"--out " + out + " --Am 1.0" + quick + kTelescopic, "--am"},
      {"--out " + out + " --spec x.toml" + quick, "--spec"},
      {"--out " + out + " --subject telescopic --spec " + dir.file("none.toml") + quick, "none.toml"},
  };
  for (const Case& c : cases) {
    const CliRun r = run(c.args);
    EXPECT_NE(r.code, 0) << c.args;
    EXPECT_CONTAINS(r.out, c.culprit);
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << c.args << ": " << r.out;
    EXPECT_TRUE(dir.entries().empty()) << c.args;
  }
}

// The animation study's frame limit names two of its fields; the command words both as its flags.
TEST(VideoCli, AFrameLimitIsWordedWithTheFlags) {
  TempDir dir;
  const std::string out = dir.file("x.mp4");
  EXPECT_CONTAINS(run("--fps 1e-9 --out " + out).out,
                  "--seconds 10 at --fps 1e-09 gives 0 frames; a video holds 1 to 360000\n");
  EXPECT_CONTAINS(run("--steps 100000 --fps 100 --out " + out).out,
                  "--steps 100000 at --fps 100 may need up to 4e+07 frames, over the limit of 360000\n");
  EXPECT_TRUE(dir.entries().empty());
}

TEST(VideoCli, AFailedWalkKeepsAnExistingFile) {
  TempDir dir;
  const std::string out = dir.file("keep.mp4");
  std::ofstream(out) << "old";
  const CliRun r = run("--out " + out + " --init -0.2548,0.3,0.9 --seconds 2 --fps 10 --size 64x36");
  EXPECT_NE(r.code, 0);
  EXPECT_CONTAINS(r.out, "not written");
  std::ifstream in(out);
  std::string text;
  in >> text;
  EXPECT_EQ(text, "old");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"keep.mp4"});
}

}  // namespace
// --poster: the first frame beside the video, a PNG of the video's size (the report's poster).
TEST(VideoCli, PosterIsTheFirstFrameAsAPng) {
  TempDir dir;
  const std::string out = dir.file("gait.mp4"), poster = dir.file("gait.poster.png");
  const CliRun r = run("--seconds 1 --fps 10 --size 64x36 --out " + out + " --poster " + poster);
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream in(poster, std::ios::binary);
  std::array<unsigned char, 24> head{};
  in.read(reinterpret_cast<char*>(head.data()), head.size());
  ASSERT_TRUE(in) << "no poster written";
  const std::array<unsigned char, 8> magic{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  EXPECT_TRUE(std::equal(magic.begin(), magic.end(), head.begin()));
  auto be32 = [&](int at) { return (head[at] << 24) | (head[at + 1] << 16) | (head[at + 2] << 8) | head[at + 3]; };
  EXPECT_EQ(be32(16), 64);  // IHDR width
  EXPECT_EQ(be32(20), 36);  // IHDR height
}

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// `make videos`' dfc_controlled at a reduced size: beyond the flip under delayed feedback
// control. Its first step is the uncontrolled one's (x_−1 = x_0: no control yet); after it the
// control acts, so the drawn walks part.
TEST(VideoCli, ControlledGaitBeyondTheFlipClip) {
  TempDir dir;
  const std::string beyond = " --seconds 2 --fps 30 --size 320x180 --Am 1.35 --scuffing ignored";
  const std::string ctl = dir.file("ctl.mp4"), plain = dir.file("plain.mp4");
  const CliRun a =
      run("--out " + ctl + " --keep-data " + dir.file("ctl.csv") + beyond + " --dfc-gain 2 --dfc-state th1");
  ASSERT_EQ(a.code, 0) << a.out;
  const CliRun b = run("--out " + plain + " --keep-data " + dir.file("plain.csv") + beyond);
  ASSERT_EQ(b.code, 0) << b.out;
  expect_clip(ctl, 60, 30.0);
  const auto c = lines_of(dir.file("ctl.csv")), p = lines_of(dir.file("plain.csv"));
  ASSERT_EQ(c.size(), p.size());
  ASSERT_GT(c.size(), 12u);
  for (std::size_t k = 0; k < 12; ++k) EXPECT_EQ(c[k], p[k]) << "frame row " << k;  // step 1: 0.4 s
  EXPECT_NE(c, p);
}

}  // namespace kneewalk::video
