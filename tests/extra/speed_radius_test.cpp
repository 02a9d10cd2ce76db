// Walking speed against the foot radius: the study's point at the paper's radius is the paper's
// gait, continuation follows one branch, and a bad grid is refused before any work.
#include <gtest/gtest.h>

#include <stdexcept>

#include "study/gait.hpp"
#include "study/speed_radius.hpp"

namespace kneewalk {
namespace {

TEST(SpeedRadius, ThePapersRadiusIsThePapersGait) {
  study::speed_radius::Config c;
  c.from = 0.45;
  c.to = 0.55;
  c.step = 0.05;
  const auto r = study::speed_radius::run(c);
  ASSERT_EQ(r.points.size(), 3u);
  const study::gait::Result paper = study::gait::run({});
  EXPECT_EQ(r.points[1].R, 0.5);
  EXPECT_EQ(r.points[1].gait.fp.x, paper.gait.fp.x);
  EXPECT_EQ(r.points[1].descriptors.speed, paper.descriptors.speed);
  // Larger feet roll further per step: the speed rises with R over this range.
  EXPECT_LT(r.points[0].descriptors.speed, r.points[1].descriptors.speed);
  EXPECT_LT(r.points[1].descriptors.speed, r.points[2].descriptors.speed);
  const io::Dataset d = study::speed_radius::to_dataset(r);
  EXPECT_EQ(d.rows(), 3u);
  EXPECT_EQ(d.numbers("found"), (std::vector<double>{1, 1, 1}));
}

TEST(SpeedRadius, BadGridsAreRefusedByName) {
  study::speed_radius::Config c;
  c.step = 0.0;
  EXPECT_THROW(study::speed_radius::run(c), std::invalid_argument);
  c.step = 1e-9;
  try {
    study::speed_radius::run(c);
    FAIL() << "a grid of 3e8 radii was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at most 10000"), std::string::npos) << e.what();
  }
  c.step = 0.01;
  c.from = 0.6;
  c.to = 0.5;
  EXPECT_THROW(study::speed_radius::run(c), std::invalid_argument);
}

}  // namespace
}  // namespace kneewalk
