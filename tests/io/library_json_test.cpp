#include "mog/io/library_json.hpp"

#include <cmath>
#include <set>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/geom/antipodal.hpp"
#include "mog/io/file_io.hpp"
#include "mog/model/input_error.hpp"

namespace mog::io {
namespace {

using ::testing::HasSubstr;

TEST(LibraryJson, BuiltInLibraryHasThePapersThirtyFourShapes) {
  const model::ObjectLibrary& lib = builtin_library();
  ASSERT_EQ(lib.size(), 34u);
  std::set<std::string> classes;
  std::size_t t1 = 0, t2 = 0, t3 = 0;
  for (const model::ObjectShape& s : lib.shapes()) {
    classes.insert(s.object_class);
    t1 += s.object_class == "t1" ? 1u : 0u;
    t2 += s.object_class == "t2" ? 1u : 0u;
    t3 += s.object_class == "t3" ? 1u : 0u;
    EXPECT_GT(s.height_m, 0.019) << s.name;
    EXPECT_LE(s.height_m, 0.030) << s.name;
    EXPECT_GT(s.spacing_width_m, 0.0) << s.name;
    EXPECT_FALSE(s.color_name.empty()) << s.name;
  }
  EXPECT_EQ(t1, 11u);
  EXPECT_EQ(t2, 13u);
  EXPECT_EQ(t3, 10u);
  EXPECT_EQ(classes.size(), 3u);
}

TEST(LibraryJson, EveryShapeHasItsExpectedMinimumDiameter) {
  const model::ObjectLibrary& lib = builtin_library();
  for (const model::ObjectShape& s : lib.shapes()) {
    const double d = geom::min_final_diameter(s.footprint);
    const double expected = s.object_class == "t2" ? 0.007 : s.object_class == "t3" ? 0.012 : d;
    EXPECT_NEAR(d, expected, 1e-12) << s.name;
    EXPECT_GT(d, 0.0069) << s.name;
    EXPECT_LT(d, 0.0400) << s.name;
  }
  EXPECT_NEAR(geom::min_final_diameter(lib.find("small_yellow_cube")->footprint), 0.025, 1e-12);
  EXPECT_NEAR(geom::min_final_diameter(lib.find("red_triangle")->footprint), 2 * 0.018186531, 1e-12);
  // pink_hex is not regular: its slanted faces (direction (17.5, 10) mm, 40 mm apart
  // in y) are closer together than the vertical ones (35 mm).
  EXPECT_NEAR(geom::min_final_diameter(lib.find("pink_hex")->footprint), 0.04 * 0.0175 / std::hypot(0.0175, 0.01), 1e-12);
}

TEST(LibraryJson, TheBuiltInCopyMatchesTheDataFile) {
  model::ObjectLibrary from_file;
  const std::string path = std::string(MOG_SOURCE_DIR) + "/data/objects/paper_objects.json";
  add_library(read_text_file(path), path, from_file);
  ASSERT_EQ(from_file.size(), builtin_library().size());
  for (std::size_t i = 0; i < from_file.size(); ++i) {
    EXPECT_EQ(shape_to_json(from_file.shapes()[i]), shape_to_json(builtin_library().shapes()[i]));
  }
}

TEST(LibraryJson, UserLibraryAddsShapes) {
  model::ObjectLibrary lib = builtin_library();
  add_library(R"({"objects": [{"name": "coaster", "vertices": [[0,0],[0.05,0],[0.05,0.05],[0,0.05]], "height": 0.005, "color": "brown"}]})",
              "mine.json", lib);
  ASSERT_NE(lib.find("coaster"), nullptr);
  EXPECT_EQ(lib.size(), 35u);
}

TEST(LibraryJson, RejectsDuplicateNamesAndBadShapes) {
  model::ObjectLibrary lib = builtin_library();
  try {
    add_library(R"({"objects": [{"name": "r_1", "vertices": [[0,0],[0.05,0],[0,0.05]], "height": 0.01}]})", "dup.json", lib);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "dup.json");
    EXPECT_THAT(e.what(), HasSubstr("objects[0].name"));
    EXPECT_THAT(e.what(), HasSubstr("\"r_1\" is defined twice"));
  }
  EXPECT_THROW(add_library(R"({"objects": [{"name": "x", "vertices": [[0,0],[1,0]], "height": 0.01}]})", "b.json", lib),
               InputError);
  EXPECT_THROW(add_library(R"({"units": "mm", "objects": []})", "c.json", lib), InputError);
  EXPECT_THROW(add_library(R"({"objects": []})", "d.json", lib), InputError);
}

TEST(LibraryJson, LoadLibraryReadsExtraFiles) {
  EXPECT_THROW((void)load_library(std::vector<std::string>{"/nonexistent.json"}), InputError);
  EXPECT_EQ(load_library({}).size(), 34u);
}

}  // namespace
}  // namespace mog::io
