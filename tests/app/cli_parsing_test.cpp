// The command line's text parsing (app/cli_parsing.h).
#include "app/cli_parsing.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace inkflow::app {
namespace {

TEST(ParseRect, AcceptsFourIntegers) {
  const auto r = parse_rect("10,20,30,40");
  ASSERT_TRUE(r);
  EXPECT_EQ(*r, (Rect{10, 20, 30, 40}));
}

TEST(ParseRect, RejectsMalformed) {
  for (const char* bad : {"", "1,2,3", "1,2,3,4,5", "a,b,c,d", "1.5,2,3,4", "1,2,3,", "1,,3,4"})
    EXPECT_FALSE(parse_rect(bad)) << bad;
}

TEST(ParseVec2, RejectsNonFinite) {
  EXPECT_TRUE(parse_vec2("1,-0.5"));
  EXPECT_FALSE(parse_vec2("nan,1"));
  EXPECT_FALSE(parse_vec2("inf,1"));
  EXPECT_FALSE(parse_vec2("1"));
}

TEST(ParseDirection, NormalisesAndNamesTheFlag) {
  const Vec2 d = parse_direction("3,4");
  EXPECT_NEAR(d.x, 0.6, 1e-12);
  EXPECT_NEAR(d.y, 0.8, 1e-12);
  try {
    parse_direction("0,0");
    FAIL() << "zero direction accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--direction 0,0"), std::string::npos) << e.what();
  }
}

TEST(ParseSize, Bounds) {
  EXPECT_EQ(parse_size("1920x1080", "--size"), cv::Size(1920, 1080));
  for (const char* bad : {"15x100", "100x", "x100", "8000x100", "100x100x", "100 x 100 z"})
    EXPECT_THROW(parse_size(bad, "--size"), InputError) << bad;
}

}  // namespace
}  // namespace inkflow::app
