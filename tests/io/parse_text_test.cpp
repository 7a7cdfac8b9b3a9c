#include "mog/io/parse_text.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/model/input_error.hpp"

namespace mog::io {
namespace {

using ::testing::HasSubstr;

std::string grasp_error(std::string_view text) {
  try {
    (void)parse_grasp(text, "--grasp");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ParseText, Grasp) {
  const grasp::Grasp g = parse_grasp("0.01,-2e-3, 1.5", "--grasp");
  EXPECT_DOUBLE_EQ(g.x, 0.01);
  EXPECT_DOUBLE_EQ(g.y, -0.002);
  EXPECT_DOUBLE_EQ(g.theta, 1.5);
  EXPECT_DOUBLE_EQ(parse_grasp("+1,0,0", "g").x, 1.0);
}

TEST(ParseText, GraspErrors) {
  EXPECT_THAT(grasp_error("1,2"), HasSubstr("--grasp: expected X,Y,THETA"));
  EXPECT_THAT(grasp_error("1,2"), HasSubstr("got 2 value(s)"));
  EXPECT_THAT(grasp_error("1,2,3,4"), HasSubstr("got 4"));
  EXPECT_THAT(grasp_error("1,abc,3"), HasSubstr("Y must be a finite number, got \"abc\""));
  EXPECT_THAT(grasp_error("1,2,nan"), HasSubstr("THETA"));
  EXPECT_THAT(grasp_error("1,2,inf"), HasSubstr("THETA"));
  EXPECT_THAT(grasp_error("1e3,0,0"), HasSubstr("X must have magnitude at most 100"));
  EXPECT_THAT(grasp_error("1.0.0,0,0"), HasSubstr("X"));
  EXPECT_THAT(grasp_error(""), HasSubstr("expected X,Y,THETA"));
  EXPECT_THAT(grasp_error("1,,3"), HasSubstr("Y"));
}

TEST(ParseText, IdList) {
  EXPECT_EQ(parse_id_list("a, b,c", "--group"), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_THROW((void)parse_id_list("a,,b", "--group"), InputError);
  EXPECT_THROW((void)parse_id_list("a,a", "--group"), InputError);
  EXPECT_THROW((void)parse_id_list("", "--group"), InputError);
}

}  // namespace
}  // namespace mog::io

namespace mog::io {
namespace {

TEST(ParseText, Uint) {
  EXPECT_EQ(parse_uint("42", "--seed"), 42u);
  EXPECT_EQ(parse_uint("18446744073709551615", "--seed"), 18446744073709551615ull);
  EXPECT_THROW((void)parse_uint("-1", "--seed"), InputError);
  EXPECT_THROW((void)parse_uint("18446744073709551616", "--seed"), InputError);
  EXPECT_THROW((void)parse_uint("1.5", "--seed"), InputError);
  EXPECT_THROW((void)parse_uint("", "--seed"), InputError);
}

}  // namespace
}  // namespace mog::io
