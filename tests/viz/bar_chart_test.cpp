#include "mog/viz/bar_chart.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "xml_check.hpp"

namespace mog::viz {
namespace {

using ::testing::HasSubstr;

TEST(BarChart, ParsesAsXmlWithLabelsAndOneRectPerBar) {
  BarChart c{.title = "t <1>", .y_label = "s", .groups = {"2 objects", "3 objects"}};
  c.series.push_back({.name = "gp", .color = "#15803d", .values = {0.01, 0.02}, .errors = {0.001, 0.002}});
  c.series.push_back({.name = "rand-phys", .color = "#dc2626", .values = {0.2, 0.3}, .errors = {}});
  for (const bool log : {false, true}) {
    c.log_scale = log;
    const std::string svg = render_bar_chart_svg(c);
    const test::XmlSummary x = test::parse_xml(svg);
    ASSERT_TRUE(x.ok);
    EXPECT_THAT(x.all_text, HasSubstr("t <1>"));
    EXPECT_THAT(x.all_text, HasSubstr("3 objects"));
    EXPECT_THAT(x.all_text, HasSubstr("rand-phys"));
    // background + 4 bars + 2 legend swatches
    std::size_t rects = 0;
    for (std::size_t p = svg.find("<rect"); p != std::string::npos; p = svg.find("<rect", p + 1)) ++rects;
    EXPECT_EQ(rects, 7u);
  }
}

TEST(BarChart, EmptyChartIsStillADocument) { EXPECT_TRUE(test::parse_xml(render_bar_chart_svg({})).ok); }

}  // namespace
}  // namespace mog::viz
