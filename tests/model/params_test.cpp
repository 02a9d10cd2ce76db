#include <gtest/gtest.h>

#include "model/params.hpp"

using namespace kneewalk;

TEST(Params, StanceLegDerivedFromSegmentsMatchesTableI) {
  const BipedParams p;
  EXPECT_DOUBLE_EQ(p.m1(), 5.0);
  EXPECT_NEAR(p.r1(), 0.40, 1e-12);
  EXPECT_NEAR(p.I(), 0.20, 1e-12);
  EXPECT_DOUBLE_EQ(p.total_mass(), 15.5);
}

TEST(Params, DefaultsAreValid) {
  EXPECT_NO_THROW(BipedParams{}.validate());
  EXPECT_NO_THROW(ReferenceParams{}.validate());
}

void expect_error_naming(const BipedParams& p, const std::string& name) {
  try {
    p.validate();
    FAIL() << "expected an error naming " << name;
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("parameter " + name + " "), std::string::npos) << e.what();
  }
}

TEST(Params, ImpossibleValuesAreRejectedByName) {
  BipedParams p;
  p.m2 = -1;
  expect_error_naming(p, "m2");
  p = {};
  p.a2 = 0.5;  // a2 + a3 != l
  expect_error_naming(p, "l");
  p = {};
  p.R = 1.2;  // foot centre above the hip
  expect_error_naming(p, "R");
  p = {};
  p.R = 0.0;
  expect_error_naming(p, "R");
  p = {};
  p.r3 = 0.8;
  expect_error_naming(p, "r3");
}

TEST(Params, FootCentreMayLieAboveTheKnee) {
  // Section 6.1 shows R = 0.55 m with a2 = 0.55 m, a3 = 0.45 m.
  BipedParams p;
  p.R = 0.55;
  EXPECT_NO_THROW(with_thigh_length(p, 0.55).validate());
}

TEST(Params, ReferenceNeedsDelayBeforeSettlingTime) {
  ReferenceParams r;
  r.delta = 0.8;
  EXPECT_THROW(r.validate(), ParameterError);
  r = {};
  r.Tset = -1;
  EXPECT_THROW(r.validate(), ParameterError);
  r = {};
  r.delta = 0.0;  // eq. (3)
  EXPECT_NO_THROW(r.validate());
}

TEST(Params, ThighFamilyKeepsLegLength) {
  const BipedParams p = with_thigh_length(BipedParams{}, 0.45);
  EXPECT_DOUBLE_EQ(p.a3, 0.55);
  EXPECT_DOUBLE_EQ(p.r2, 0.225);
  EXPECT_DOUBLE_EQ(p.r3, 0.275);
  EXPECT_NO_THROW(p.validate());
}

// Section 6.1's other reading: the stance leg keeps Table I's m1, r1, I while the segments change.
TEST(Params, StanceLegCanBeKeptWhileTheSegmentsChange) {
  const BipedParams table1;
  BipedParams kept = table1;
  kept.stance_kept = BipedParams::StanceLeg{table1.m1(), table1.r1(), table1.I()};
  const BipedParams derived = with_thigh_length(table1, 0.30);
  BipedParams held = with_thigh_length(kept, 0.30);
  EXPECT_NEAR(derived.r1(), 0.45, 1e-12);  // (m2 (l − r2) + m3 (a3 − r3)) / m1 = 0.6 − a2/2
  EXPECT_NEAR(held.r1(), 0.40, 1e-12);
  EXPECT_NEAR(held.I(), 0.20, 1e-12);
  EXPECT_NE(derived.I(), held.I());
  EXPECT_NO_THROW(held.validate());
  held.stance_kept->r1 = -0.1;
  expect_error_naming(held, "r1");
}
