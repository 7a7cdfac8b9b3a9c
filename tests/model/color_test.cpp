#include "mog/model/color.hpp"

#include <gtest/gtest.h>

namespace mog::model {
namespace {

TEST(Color, ParsesHexAndNames) {
  EXPECT_EQ(parse_color("#0a0B0c"), (Rgb{10, 11, 12}));
  EXPECT_TRUE(parse_color("blue").has_value());
  EXPECT_FALSE(parse_color("#12345").has_value());
  EXPECT_FALSE(parse_color("#12345g").has_value());
  EXPECT_FALSE(parse_color("Blue").has_value());
  EXPECT_EQ(to_hex({255, 0, 16}), "#ff0010");
}

}  // namespace
}  // namespace mog::model
