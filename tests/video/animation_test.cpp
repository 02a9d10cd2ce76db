// The animation study and its dataset: frames at the frame times, a table that gives back every
// frame exactly (so a video drawn from the file is the video drawn from memory), and the
// renderer's reading of the sidecar.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <nlohmann/json.hpp>

#include "compute/telescopic_config.hpp"
#include "io/dataset.hpp"
#include "io/pose_table.hpp"
#include "study/animation.hpp"
#include "test_dir.hpp"
#include "video/walk_video.hpp"
#include "what_of.hpp"

namespace kneewalk::study::animation {
namespace {

using video::testing::TempDir;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

AnimationConfig short_clip(Subject s) {
  AnimationConfig cfg = defaults(s);
  cfg.seconds = 0.5;
  cfg.fps = 30;
  if (s == Subject::Telescopic)  // the front end's reading of Fig. 4's spec
    cfg.telescopic = figures::telescopic_config(figures::Spec::load(KNEEWALK_TELESCOPIC_SPEC));
  return cfg;
}

void expect_same(const AnimationSample& a, const AnimationSample& b, std::size_t k) {
  SCOPED_TRACE("frame " + std::to_string(k));
  EXPECT_EQ(a.pose.t, b.pose.t);
  EXPECT_EQ(a.pose.step, b.pose.step);
  for (int leg = 0; leg < 2; ++leg) {
    const LegPose &p = a.pose.legs[leg], &q = b.pose.legs[leg];
    for (auto [u, v] : {std::pair{p.hip, q.hip}, {p.knee, q.knee}, {p.foot_centre, q.foot_centre}}) {
      EXPECT_EQ(u.x, v.x);
      EXPECT_EQ(u.z, v.z);
    }
    EXPECT_EQ(p.foot_radius, q.foot_radius);
    EXPECT_EQ(p.shank_angle, q.shank_angle);
  }
  ASSERT_EQ(a.pose.masses.size(), b.pose.masses.size());
  for (std::size_t m = 0; m < a.pose.masses.size(); ++m) {
    EXPECT_EQ(a.pose.masses[m].pos.x, b.pose.masses[m].pos.x);
    EXPECT_EQ(a.pose.masses[m].pos.z, b.pose.masses[m].pos.z);
    EXPECT_EQ(a.pose.masses[m].mass, b.pose.masses[m].mass);
  }
  EXPECT_EQ(a.actuated, b.actuated);
  EXPECT_EQ(a.energy, b.energy);
  EXPECT_EQ(a.effort, b.effort);
}

class AnimationSubjects : public ::testing::TestWithParam<Subject> {};

TEST_P(AnimationSubjects, FramesAreAtTheFrameTimesAndTheTableGivesThemBackExactly) {
  const AnimationConfig cfg = short_clip(GetParam());
  const AnimationResult r = run(cfg);
  ASSERT_EQ(r.frames.size(), 15u);
  for (std::size_t k = 0; k < r.frames.size(); ++k) EXPECT_NEAR(r.frames[k].pose.t, k / cfg.fps, 1e-9);
  EXPECT_FALSE(r.frames.front().pose.masses.empty());
  const std::vector<AnimationSample> back = io::read_animation(to_dataset(r));
  ASSERT_EQ(back.size(), r.frames.size());
  for (std::size_t k = 0; k < back.size(); ++k) expect_same(r.frames[k], back[k], k);
  const nlohmann::json side = sidecar(r);
  EXPECT_EQ(side["subject"], to_string(cfg.subject));
  EXPECT_EQ(side["fps"].get<double>(), cfg.fps);
  EXPECT_EQ(io::trace_labels(side["traces"]).actuated, r.labels.actuated);
}
INSTANTIATE_TEST_SUITE_P(Subjects, AnimationSubjects,
                         ::testing::Values(Subject::Gait, Subject::Pendulum, Subject::Telescopic),
                         [](const auto& info) { return std::string(to_string(info.param)); });

TEST(AnimationStudy, WholeStepsEndAtTheLastHeelStrike) {
  AnimationConfig one = defaults(Subject::Gait), two = one;
  one.steps = 1;
  two.steps = 2;
  const AnimationResult r1 = run(one), r2 = run(two);
  EXPECT_EQ(r1.frames.back().pose.step, 0);
  EXPECT_EQ(r2.frames.back().pose.step, 1);
  // The second walk repeats the first frame for frame, then goes on.
  ASSERT_GT(r2.frames.size(), r1.frames.size());
  for (std::size_t k = 0; k < r1.frames.size(); ++k) expect_same(r1.frames[k], r2.frames[k], k);
}

TEST(AnimationStudy, ImpossibleRequestsAndFailedWalksSayWhy) {
  AnimationConfig steps = defaults(Subject::Pendulum);
  steps.steps = 2;
  EXPECT_NE(test_support::what_of([&] { run(steps); }).find("steps"), std::string::npos);
  AnimationConfig long_clip = defaults(Subject::Gait);
  long_clip.seconds = 1e5;
  EXPECT_NE(test_support::what_of([&] { run(long_clip); }).find("frames"), std::string::npos);
  AnimationConfig back = short_clip(Subject::Gait);
  back.seconds = 2;
  back.init = Vec3{-0.2548, 0.3, 0.9};
  EXPECT_NE(test_support::what_of([&] { run(back); }).find("stepped-back"), std::string::npos);
}

TEST(AnimationStudy, AFrameLimitNamesBothFieldsForTheFrontEndToWord) {
  AnimationConfig slow = defaults(Subject::Gait);
  slow.fps = 1e-9;
  try {
    frame_count(slow);
    FAIL() << "no error for 0 frames";
  } catch (const FrameLimitError& e) {
    EXPECT_EQ(e.field, "seconds");
    EXPECT_EQ(e.value, "10");
    EXPECT_EQ(e.fps, "1e-09");
    EXPECT_STREQ(e.what(), "seconds 10 at fps 1e-09 gives 0 frames; a video holds 1 to 360000");
  }
  AnimationConfig zero = defaults(Subject::Gait);
  zero.fps = 0.0;
  try {
    run(zero);
    FAIL() << "no error for fps 0";
  } catch (const FieldError& e) {
    EXPECT_EQ(e.field, "fps");
    EXPECT_STREQ(e.what(), "fps 0 must be positive");
  }
}

// The telescopic subject runs from its config alone: in an empty folder, where no spec or
// parameter file could be found, the walk is the one from the repository's folder.
TEST(AnimationStudy, TheTelescopicSubjectOpensNoFile) {
  const AnimationConfig cfg = short_clip(Subject::Telescopic);
  const AnimationResult here = run(cfg);
  TempDir empty;
  const std::filesystem::path back = std::filesystem::current_path();
  std::filesystem::current_path(empty.path());
  AnimationResult there;
  const std::string error = test_support::what_of([&] { there = run(cfg); });
  std::filesystem::current_path(back);
  ASSERT_EQ(error, "");
  ASSERT_EQ(there.frames.size(), here.frames.size());
  for (std::size_t k = 0; k < here.frames.size(); ++k) expect_same(here.frames[k], there.frames[k], k);
}

TEST(AnimationStudy, ThePendulumKeepsSectionFoursReference) {
  const AnimationConfig cfg = defaults(Subject::Pendulum);
  EXPECT_EQ(cfg.model.ref.Tset, 1.0);
  EXPECT_EQ(cfg.model.ref.delta, 0.0);
  EXPECT_NE(defaults(Subject::Gait).model.ref.Tset, 1.0);
}

// render/video draws the dataset: the same table from memory and from its file make the same bytes.
TEST(AnimationDataset, AVideoFromTheFileIsTheVideoFromMemory) {
  TempDir dir;
  const AnimationConfig cfg = short_clip(Subject::Gait);
  const AnimationResult r = run(cfg);
  const io::Dataset table = to_dataset(r);
  const nlohmann::json side = sidecar(r);
  io::write_dataset(dir.file("gait.csv"), table, side);
  video::VideoOptions opt;
  opt.width = 64;
  opt.height = 36;
  opt.out = dir.file("memory.mp4");
  video::render_animation(table, side, opt);
  opt.out = dir.file("file.mp4");
  video::render_animation(io::read_csv(dir.file("gait.csv")), io::read_sidecar(dir.file("gait.csv")), opt);
  EXPECT_EQ(slurp(dir.file("memory.mp4")), slurp(dir.file("file.mp4")));
}

TEST(AnimationDataset, ASidecarWithoutTheFrameRateOrLabelsIsNamed) {
  TempDir dir;
  const AnimationConfig cfg = short_clip(Subject::Gait);
  const AnimationResult r = run(cfg);
  video::VideoOptions opt;
  opt.out = dir.file("x.mp4");
  nlohmann::json side = sidecar(r);
  side.erase("fps");
  EXPECT_NE(test_support::what_of([&] { video::render_animation(to_dataset(r), side, opt); }).find("fps"),
            std::string::npos);
  side = sidecar(r);
  side["traces"].erase("effort_format");
  EXPECT_NE(test_support::what_of([&] { video::render_animation(to_dataset(r), side, opt); }).find("effort_format"),
            std::string::npos);
  EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
}  // namespace kneewalk::study::animation
