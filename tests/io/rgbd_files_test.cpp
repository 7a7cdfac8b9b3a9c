// RGB-D frame files: a frame written and read back is the same frame; bad files are
// refused naming the file and the field.

#include "mog/io/rgbd_files.hpp"

#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "input_error_text.hpp"
#include "mog/io/camera_json.hpp"
#include "mog/io/json_write.hpp"
#include "mog/perception/png_codec.hpp"
#include "temp_folder.hpp"

namespace mog::io {
namespace {

using ::testing::HasSubstr;

class RgbdFiles : public test::TempFolderTest {};

model::RgbdFrame small_frame() {
  model::RgbdFrame f;
  f.camera = model::overhead_camera();
  f.camera.width = 32;
  f.camera.height = 24;
  f.camera.K = {40.0, 0.0, 15.5, 0.0, 41.0, 11.5, 0.0, 0.0, 1.0};
  f.camera.D = {0.01, 0.0, 0.0, 0.0, 0.0};
  f.color.resize(f.pixels() * 3);
  f.depth.resize(f.pixels());
  for (std::size_t i = 0; i < f.color.size(); ++i) f.color[i] = static_cast<std::uint8_t>(i % 251);
  for (std::size_t i = 0; i < f.depth.size(); ++i) f.depth[i] = static_cast<std::uint16_t>(i % 7 == 0 ? 0 : 800 + i);
  return f;
}

TEST_F(RgbdFiles, AFrameWrittenIsTheFrameRead) {
  const model::RgbdFrame f = small_frame();
  const Json files = write_rgbd_frame(f, path("frame"));
  EXPECT_EQ(files["color"], path("frame/color.png"));
  EXPECT_EQ(files["depth"], path("frame/depth.png"));
  EXPECT_EQ(files["camera"], path("frame/camera.json"));
  const model::RgbdFrame back = load_rgbd_frame(path("frame/color.png"), path("frame/depth.png"), path("frame/camera.json"));
  EXPECT_EQ(back.camera, f.camera);
  EXPECT_EQ(back.color, f.color);
  EXPECT_EQ(back.depth, f.depth);
  // nothing but the three files (no temporary left behind).
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_ / "frame"), {}), 3);
}

TEST_F(RgbdFiles, BadFilesAreRefusedNamingTheFileAndTheField) {
  const model::RgbdFrame f = small_frame();
  write_rgbd_frame(f, path("frame"));
  const std::string color = path("frame/color.png");
  const std::string depth = path("frame/depth.png");
  const std::string camera = path("frame/camera.json");
  const auto error = [](const std::string& c, const std::string& d, const std::string& k) {
    return test::input_error_of([&] { load_rgbd_frame(c, d, k); });
  };
  EXPECT_THAT(error(path("none.png"), depth, camera), HasSubstr("none.png: cannot open"));
  EXPECT_THAT(error(color, path("none.png"), camera), HasSubstr("none.png: cannot open"));
  EXPECT_THAT(error(color, depth, path("none.json")), HasSubstr("none.json: cannot open"));
  // the colour image given as depth: 8-bit.
  EXPECT_THAT(error(color, color, camera), HasSubstr(color + ": depth must be a 16-bit single-channel PNG, got 8-bit RGB"));
  EXPECT_THAT(error(depth, depth, camera), HasSubstr(depth + ": colour must be an 8-bit RGB PNG, got 16-bit grey"));
  // sizes that disagree with each other, and with the camera.
  const std::string small_depth = file("small_depth.png", perception::encode_depth_png(16, 24, std::vector<std::uint16_t>(16 * 24, 5)));
  EXPECT_THAT(error(color, small_depth, camera), HasSubstr(small_depth + ": size: is 16 x 24 pixels, the colour image"));
  model::CameraModel other = f.camera;
  other.width = 64;
  const std::string wide = file("wide.json", to_pretty_json(camera_to_json(other)));
  EXPECT_THAT(error(color, depth, wide), HasSubstr(color + ": width: is 32 pixels, the camera (" + wide + ") says 64"));
  other = f.camera;
  other.height = 48;
  const std::string tall = file("tall.json", to_pretty_json(camera_to_json(other)));
  EXPECT_THAT(error(color, depth, tall), HasSubstr(color + ": height: is 24 pixels"));
  const std::string bad_camera = file("bad.json", R"({"width": 32})");
  EXPECT_THAT(error(color, depth, bad_camera), HasSubstr("bad.json: "));
}

TEST_F(RgbdFiles, WritingRefusesAFolderThatIsAFileAndWritesNothing) {
  const std::string not_dir = file("plain", "x");
  EXPECT_THAT(test::input_error_of([&] { write_rgbd_frame(small_frame(), not_dir); }), HasSubstr("is not a folder"));
  model::RgbdFrame bad = small_frame();
  bad.depth.pop_back();
  EXPECT_THROW(write_rgbd_frame(bad, path("bad")), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(path("bad")));
}

}  // namespace
}  // namespace mog::io
