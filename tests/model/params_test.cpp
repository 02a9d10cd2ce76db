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
  EXPECT_NO_THROW(with_thigh_length(BipedParams{.R = 0.55}, 0.55).validate());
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
