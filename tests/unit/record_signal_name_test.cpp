#include <gtest/gtest.h>

#include "record/signal_name.h"

using namespace blaberus::record;

TEST(RecordSignalName, AcceptsDotPathsOfWordCharacters) {
  EXPECT_EQ(signal_name_problem("leg.RF.alpha.q"), "");
  EXPECT_EQ(signal_name_problem("x"), "");
  EXPECT_EQ(signal_name_problem("valve_3.duty.PWM_2"), "");
}

TEST(RecordSignalName, ExplainsMalformedNames) {
  EXPECT_NE(signal_name_problem("").find("empty"), std::string::npos);
  EXPECT_NE(signal_name_problem("leg..q").find("empty part"), std::string::npos);
  EXPECT_NE(signal_name_problem(".leg").find("empty part"), std::string::npos);
  EXPECT_NE(signal_name_problem("leg.").find("empty part"), std::string::npos);
  EXPECT_NE(signal_name_problem("leg.R F").find("' '"), std::string::npos);
  EXPECT_NE(signal_name_problem("leg.RF-q").find("'-'"), std::string::npos);
  EXPECT_NE(signal_name_problem("leg.*").find("'*'"), std::string::npos);  // a name is not a pattern
}

TEST(RecordSignalName, UnitsAreShortPrintableAndSeparatorFree) {
  for (const char* ok : {"rad", "m", "Pa", "1", "m/s^2", "N*m", "rad/s"}) EXPECT_EQ(unit_problem(ok), "") << ok;
  for (const char* bad : {"", "m s", "a,b", "[m]", "\"m\"", "abcdefghijklmnopq"})
    EXPECT_NE(unit_problem(bad), "") << bad;
}

TEST(RecordSignalName, StarMatchesWithinOnePart) {
  EXPECT_TRUE(glob_match("leg.RF.*.q", "leg.RF.alpha.q"));
  EXPECT_TRUE(glob_match("leg.RF.*.q", "leg.RF.beta.q"));
  EXPECT_FALSE(glob_match("leg.RF.*.q", "leg.RF.alpha.qd"));
  EXPECT_FALSE(glob_match("leg.RF.*.q", "leg.RF.alpha.x.q"));  // '*' does not cross a dot
  EXPECT_FALSE(glob_match("leg.RF.*.q", "leg.LF.alpha.q"));
  EXPECT_TRUE(glob_match("leg.*.alpha.q", "leg.LM.alpha.q"));
}

TEST(RecordSignalName, StarInsideAPartMatchesAnyRun) {
  EXPECT_TRUE(glob_match("leg.RF.al*", "leg.RF.alpha"));
  EXPECT_TRUE(glob_match("leg.RF.*ha", "leg.RF.alpha"));
  EXPECT_TRUE(glob_match("leg.RF.a*h*a", "leg.RF.alpha"));
  EXPECT_TRUE(glob_match("leg.RF.alpha*", "leg.RF.alpha"));  // '*' may match nothing
  EXPECT_FALSE(glob_match("leg.RF.al*", "leg.RF.beta"));
  EXPECT_FALSE(glob_match("leg.R*", "leg.LF"));
}

TEST(RecordSignalName, DoubleStarMatchesZeroOrMoreParts) {
  EXPECT_TRUE(glob_match("leg.**.q", "leg.RF.alpha.q"));
  EXPECT_TRUE(glob_match("leg.**.q", "leg.RF.q"));
  EXPECT_TRUE(glob_match("leg.**.q", "leg.q"));
  EXPECT_FALSE(glob_match("leg.**.q", "leg.RF.alpha.qd"));
  EXPECT_FALSE(glob_match("leg.**.q", "body.RF.q"));
  EXPECT_TRUE(glob_match("**", "a.b.c"));
  EXPECT_TRUE(glob_match("**.q", "q"));
  EXPECT_TRUE(glob_match("**.**.q", "a.b.q"));
  EXPECT_TRUE(glob_match("leg.**.*.q", "leg.RF.alpha.q"));
  EXPECT_FALSE(glob_match("leg.**.*.q", "leg.q"));  // '*' needs one part
}

TEST(RecordSignalName, PatternWithoutStarsMatchesOnlyItself) {
  EXPECT_TRUE(glob_match("leg.RF.alpha.q", "leg.RF.alpha.q"));
  EXPECT_FALSE(glob_match("leg.RF.alpha", "leg.RF.alpha.q"));
  EXPECT_FALSE(glob_match("leg.RF.alpha.q", "leg.RF.alpha"));
}

TEST(RecordSignalName, MalformedPatternsAreExplainedAndMatchNothing) {
  EXPECT_NE(signal_pattern_problem("leg.a**").find("whole part"), std::string::npos);
  EXPECT_NE(signal_pattern_problem("leg..q"), "");
  EXPECT_NE(signal_pattern_problem("leg.R?"), "");
  EXPECT_EQ(signal_pattern_problem("leg.**.a*"), "");
  EXPECT_FALSE(glob_match("leg.a**", "leg.abc"));
  EXPECT_FALSE(glob_match("", ""));
}
