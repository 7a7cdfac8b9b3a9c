#include "mog/experiments/protocol.hpp"

#include <cmath>
#include <numbers>
#include <set>

#include <gtest/gtest.h>

#include "mog/geom/polygon_ops.hpp"
#include "mog/io/library_json.hpp"

namespace mog::experiments {
namespace {

TEST(Protocol, ClassMixes) {
  EXPECT_EQ(protocol_classes(2), (std::vector<std::string>{"t1", "t1"}));
  EXPECT_EQ(protocol_classes(7).size(), 7u);
  EXPECT_THROW((void)protocol_classes(1), std::invalid_argument);
  EXPECT_THROW((void)protocol_classes(8), std::invalid_argument);
}

TEST(Protocol, ScenesFollowThePlacementRules) {
  const auto& lib = io::builtin_library();
  for (std::size_t n = 2; n <= 7; ++n) {
    const std::vector<model::Scene> scenes = protocol_scenes(n, 4, 5, 1234 + n, lib);
    ASSERT_EQ(scenes.size(), 20u);
    for (const model::Scene& s : scenes) {
      ASSERT_EQ(s.size(), n);
      std::set<std::string> names;
      const auto classes = protocol_classes(n);
      for (std::size_t i = 0; i < n; ++i) {
        const model::SceneObject& o = s.object(i);
        names.insert(o.shape().name);
        EXPECT_EQ(o.shape().object_class, classes[i]);
        EXPECT_LE(std::abs(o.pose().x), 0.015);
        EXPECT_LE(std::abs(o.pose().theta), std::numbers::pi / 10);
        if (i > 0) {
          const double dy = o.pose().y - s.object(i - 1).pose().y;
          EXPECT_NEAR(dy, 0.001 + o.shape().spacing_width_m + s.object(i - 1).shape().spacing_width_m, 1e-12);
        }
        for (std::size_t j = 0; j < i; ++j) {
          EXPECT_FALSE(geom::intersects(o.footprint().vertices(), s.object(j).footprint().vertices()));
        }
      }
      EXPECT_EQ(names.size(), n);  // distinct shapes
      EXPECT_NEAR(s.object(0).pose().y + s.object(n - 1).pose().y, 0.0, 1e-12);  // centred
    }
  }
}

TEST(Protocol, SameSeedSameScenes) {
  const auto& lib = io::builtin_library();
  const auto a = protocol_scenes(4, 2, 3, 77, lib);
  const auto b = protocol_scenes(4, 2, 3, 77, lib);
  const auto c = protocol_scenes(4, 2, 3, 78, lib);
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t k = 0; k < a[i].size(); ++k) {
      EXPECT_EQ(a[i].object(k).pose(), b[i].object(k).pose());
      differs = differs || !(a[i].object(k).pose() == c[i].object(k).pose());
    }
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace mog::experiments
