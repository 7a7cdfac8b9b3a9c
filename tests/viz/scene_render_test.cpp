#include "mog/viz/scene_render.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/io/library_json.hpp"
#include "mog/io/scene_json.hpp"
#include "mog/viz/svg.hpp"
#include "xml_check.hpp"

namespace mog::viz {
namespace {

using ::testing::HasSubstr;

TEST(SceneRender, SvgParsesAndHasOnePolygonPerObjectAndLabels) {
  const model::Scene s = io::parse_scene(io::default_scene_text(), "default", io::builtin_library());
  const std::string svg = render_scene_svg(s, {});
  const test::XmlSummary x = test::parse_xml(svg);
  ASSERT_TRUE(x.ok);
  EXPECT_EQ(x.root, "svg");
  EXPECT_EQ(x.polygons, 3);
  EXPECT_THAT(x.all_text, HasSubstr("pentagon"));
  EXPECT_THAT(x.all_text, HasSubstr("thin"));
  EXPECT_THAT(x.all_text, HasSubstr("mm"));  // scale bar
}

TEST(SceneRender, GraspAddsJawsAndRegion) {
  const model::Scene s = io::parse_scene(io::default_scene_text(), "default", io::builtin_library());
  const std::vector<GraspMark> marks{{.grasp = {0, 0, 1.57}}};
  const test::XmlSummary x = test::parse_xml(render_scene_svg(s, marks, {.title = "t"}));
  ASSERT_TRUE(x.ok);
  EXPECT_EQ(x.polygons, 3 + 3);  // objects + S + two jaws
}

TEST(SceneRender, HostileIdsStayWellFormed) {
  const std::string text = R"({"objects": [{"id": "<a & \"b\" \u0001>", "shape": "r_1", "pose": [0, 0, 0]}]})";
  const model::Scene s = io::parse_scene(text, "x", io::builtin_library());
  const test::XmlSummary x = test::parse_xml(render_scene_svg(s, {}));
  ASSERT_TRUE(x.ok);
  EXPECT_THAT(x.all_text, HasSubstr("<a & \"b\""));
}

TEST(Svg, EscapesMarkup) { EXPECT_EQ(xml_escape("a<b>&'\""), "a&lt;b&gt;&amp;&apos;&quot;"); }

}  // namespace
}  // namespace mog::viz
