// Bad scenes and bad flags on every command: exit code 2, a message naming what is
// wrong, nothing on stdout, and nothing written.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "cli.hpp"
#include "mog/io/camera_json.hpp"
#include "mog/model/camera.hpp"
#include "mog/perception/png_codec.hpp"

namespace mog::cli {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

struct Case {
  const char* name;
  std::vector<std::string> args;  // "$D" stands for the case's folder
  std::string expected;           // a substring of stderr
};

// input files every case can use, in its own folder.
void write_inputs(const fs::path& d) {
  const auto put = [&](const char* name, const std::string& text) { std::ofstream(d / name) << text; };
  put("good.json", R"({"objects": [{"id": "a", "shape": "small_yellow_cube", "pose": [0, 0, 0]},
                                    {"id": "b", "shape": "rr_1", "pose": [0, 0.03, 0]}]})");
  put("truncated.json", R"({"objects": [{"id": "a", "shape": "r_1")");
  put("notjson.json", "objects: [a, b]");
  put("binary.json", std::string("\x7f\x45\x4c\x46\x02\x01\x01\xff\xfe", 9));
  put("empty.json", "");
  put("overlap.json", R"({"objects": [{"id": "a", "shape": "small_yellow_cube", "pose": [0, 0, 0]},
                                       {"id": "b", "shape": "small_yellow_cube", "pose": [0.01, 0, 0]}]})");
  put("slight_overlap.json", R"({"objects": [{"id": "a", "shape": "small_yellow_cube", "pose": [0, 0, 0]},
                                              {"id": "b", "shape": "small_yellow_cube", "pose": [0.023, 0, 0]}]})");
  put("nonconvex.json",
      R"({"objects": [{"id": "a", "vertices": [[0,0],[0.02,0],[0.02,0.02],[0.01,0.005],[0,0.02]], "height": 0.02, "pose": [0,0,0]}]})");
  put("offtable.json", R"({"objects": [{"id": "a", "shape": "small_yellow_cube", "pose": [0.5, 0, 0]}]})");
  put("badlib.json", R"({"objects": [{"name": "x", "vertices": [[0,0],[1,0]], "height": 0.01}]})");
  // camera and frame files: a good 32 x 24 frame, and bad ones.
  const std::string camera = R"({"width": 32, "height": 24, "K": [40, 0, 15.5, 0, 40, 11.5, 0, 0, 1], "depth_scale": 0.001,
                                 "table_from_camera": [[1, 0, 0, 0], [0, -1, 0, 0], [0, 0, -1, 0.85], [0, 0, 0, 1]]})";
  put("cam.json", camera);
  put("cam_k8.json", R"({"width": 32, "height": 24, "K": [40, 0, 15.5, 0, 40, 11.5, 0, 0], "depth_scale": 0.001,
                         "table_from_camera": [[1, 0, 0, 0], [0, -1, 0, 0], [0, 0, -1, 0.85], [0, 0, 0, 1]]})");
  put("cam_skew.json", R"({"width": 32, "height": 24, "K": [40, 0, 15.5, 0, 40, 11.5, 0, 0, 1], "depth_scale": 0.001,
                           "table_from_camera": [[1, 0.2, 0, 0], [0, -1, 0, 0], [0, 0, -1, 0.85], [0, 0, 0, 1]]})");
  put("cam_extra.json", R"({"width": 32, "height": 24, "K": [40, 0, 15.5, 0, 40, 11.5, 0, 0, 1], "depth_scale": 0.001, "fov": 1,
                            "table_from_camera": [[1, 0, 0, 0], [0, -1, 0, 0], [0, 0, -1, 0.85], [0, 0, 0, 1]]})");
  put("cam_noscale.json", R"({"width": 32, "height": 24, "K": [40, 0, 15.5, 0, 40, 11.5, 0, 0, 1],
                              "table_from_camera": [[1, 0, 0, 0], [0, -1, 0, 0], [0, 0, -1, 0.85], [0, 0, 0, 1]]})");
  put("cam_wide.json", R"({"width": 64, "height": 24, "K": [40, 0, 15.5, 0, 40, 11.5, 0, 0, 1], "depth_scale": 0.001,
                           "table_from_camera": [[1, 0, 0, 0], [0, -1, 0, 0], [0, 0, -1, 0.85], [0, 0, 0, 1]]})");
  put("color.png", perception::encode_color_png(32, 24, std::vector<std::uint8_t>(32 * 24 * 3, 90)));
  put("depth.png", perception::encode_depth_png(32, 24, std::vector<std::uint16_t>(32 * 24, 850)));
  put("depth_small.png", perception::encode_depth_png(16, 24, std::vector<std::uint16_t>(16 * 24, 850)));
  // an 8-bit grey PNG, 4 x 4.
  put("grey8.png", std::string("\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x00\x04\x00\x00"
                               "\x00\x04\x08\x00\x00\x00\x00\x8c\x9a\xc1\xa2\x00\x00\x00\x0e\x49\x44\x41\x54\x78\xda\x63"
                               "\x48\x01\x02\x06\x54\x02\x00\x3e\x94\x06\x41\xd6\x80\xf3\x0e\x00\x00\x00\x00\x49\x45\x4e"
                               "\x44\xae\x42\x60\x82",
                               71));
  put("notpng.png", "just text");
  // an RGB-D frame of the default camera: a grey colour image, depth all 0
  const model::CameraModel cam = model::overhead_camera();
  put("camera.json", io::camera_to_json(cam).dump());
  const std::size_t n = static_cast<std::size_t>(cam.width * cam.height);
  put("frame_color.png", perception::encode_color_png(cam.width, cam.height, std::vector<std::uint8_t>(3 * n, 128)));
  put("small.png", perception::encode_color_png(32, 24, std::vector<std::uint8_t>(3 * 32 * 24, 128)));
  put("zero_depth.png", perception::encode_depth_png(cam.width, cam.height, std::vector<std::uint16_t>(n, 0)));
  // a frame folder with the two images and no camera.json
  std::filesystem::create_directories(d / "no_camera");
  put("no_camera/color.png", perception::encode_color_png(32, 24, std::vector<std::uint8_t>(32 * 24 * 3, 90)));
  put("no_camera/depth.png", perception::encode_depth_png(32, 24, std::vector<std::uint16_t>(32 * 24, 850)));
}

class HostileInput : public ::testing::TestWithParam<Case> {};

TEST_P(HostileInput, ExitsTwoWithAMessageAndWritesNothing) {
  const Case& c = GetParam();
  const fs::path d = fs::temp_directory_path() / ("mog_hostile_" + std::to_string(::getpid()) + "_" + c.name);
  fs::remove_all(d);
  fs::create_directories(d);
  write_inputs(d);
  const auto before = std::distance(fs::recursive_directory_iterator(d), {});
  std::vector<std::string> args{"mog"};
  for (std::string a : c.args) {
    if (const auto p = a.find("$D"); p != std::string::npos) a.replace(p, 2, d.string());
    args.push_back(a);
  }
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int code = run(static_cast<int>(argv.size()), argv.data(), out, err);
  EXPECT_EQ(code, 2) << "stderr: " << err.str();
  EXPECT_THAT(err.str(), HasSubstr(c.expected));
  EXPECT_TRUE(out.str().empty()) << out.str();
  EXPECT_EQ(std::distance(fs::recursive_directory_iterator(d), {}), before) << "something was written";
  fs::remove_all(d);
}

INSTANTIATE_TEST_SUITE_P(
    EveryCommand, HostileInput,
    ::testing::Values(
        // perceive
        Case{"perceive_missing_color",
             {"perceive", "--color", "$D/nope.png", "--depth", "$D/zero_depth.png", "--camera", "$D/camera.json"},
             "nope.png"},
        Case{"perceive_colour_as_depth",
             {"perceive", "--color", "$D/frame_color.png", "--depth", "$D/frame_color.png", "--camera", "$D/camera.json"},
             "16-bit"},
        Case{"perceive_no_depth_reading",
             {"perceive", "--color", "$D/frame_color.png", "--depth", "$D/zero_depth.png", "--camera", "$D/camera.json"},
             "zero_depth.png: pixels: has no depth reading"},
        Case{"perceive_sizes_disagree",
             {"perceive", "--color", "$D/small.png", "--depth", "$D/zero_depth.png", "--camera", "$D/camera.json"},
             "small.png"},
        Case{"perceive_bad_camera",
             {"perceive", "--color", "$D/frame_color.png", "--depth", "$D/zero_depth.png", "--camera", "$D/good.json"},
             "good.json"},
        Case{"perceive_bad_overlay",
             {"perceive", "--color", "$D/frame_color.png", "--depth", "$D/zero_depth.png", "--camera", "$D/camera.json",
              "--overlay", "$D/out.txt"},
             "--overlay"},
        // scene validate
        Case{"validate_missing_file", {"scene", "validate", "$D/nope.json"}, "nope.json: cannot open"},
        Case{"validate_folder", {"scene", "validate", "$D"}, "is a directory"},
        Case{"validate_truncated", {"scene", "validate", "$D/truncated.json"}, "truncated JSON"},
        Case{"validate_not_json", {"scene", "validate", "$D/notjson.json"}, "invalid JSON at line 1"},
        Case{"validate_binary", {"scene", "validate", "$D/binary.json"}, "not valid UTF-8"},
        Case{"validate_empty", {"scene", "validate", "$D/empty.json"}, "is empty"},
        Case{"validate_overlap", {"scene", "validate", "$D/overlap.json"}, "\"b\" overlaps object \"a\""},
        Case{"validate_overlap_beyond_tolerance", {"scene", "validate", "$D/slight_overlap.json", "--overlap-tolerance", "0.001"},
             "more than the overlap tolerance of 0.001 m"},
        Case{"validate_strict_with_tolerance", {"scene", "validate", "--strict", "--overlap-tolerance", "0.001"},
             "cannot be combined with --strict"},
        Case{"validate_negative_tolerance", {"scene", "validate", "--overlap-tolerance", "-0.001"},
             "--overlap-tolerance: must be a length in [0, 0.1] m"},
        Case{"validate_nonconvex", {"scene", "validate", "$D/nonconvex.json"}, "objects[0].vertices: not convex"},
        Case{"validate_two_files", {"scene", "validate", "$D/good.json", "$D/good.json"}, "mog:"},
        Case{"validate_bad_library", {"--library", "$D/badlib.json", "scene", "validate", "$D/good.json"},
             "badlib.json: objects[0].vertices: too few vertices"},
        Case{"objects_missing_library", {"--library", "$D/none.json", "objects"}, "none.json: cannot open"},
        // check
        Case{"check_no_grasp", {"check", "--scene", "$D/good.json"}, "--grasp"},
        Case{"check_two_values", {"check", "--scene", "$D/good.json", "--grasp", "0,0"}, "expected X,Y,THETA"},
        Case{"check_malformed_number", {"check", "--scene", "$D/good.json", "--grasp", "0,1e,0"}, "Y must be a finite number"},
        Case{"check_nan", {"check", "--scene", "$D/good.json", "--grasp", "nan,0,0"}, "X must be a finite number"},
        Case{"check_far", {"check", "--scene", "$D/good.json", "--grasp", "0,500,0"}, "magnitude at most 100"},
        Case{"check_unknown_id", {"check", "--scene", "$D/good.json", "--grasp", "0,0,0", "--group", "a,zz"},
             "unknown object id \"zz\""},
        Case{"check_empty_group", {"check", "--scene", "$D/good.json", "--grasp", "0,0,0", "--group", ","}, "empty id"},
        Case{"check_bad_physics", {"check", "--grasp", "0,0,0", "--simulate", "--physics", "nonsense"},
             "--physics: must be mog or reference, got \"nonsense\""},
        Case{"plan_bad_physics", {"plan", "--physics", "nonsense"}, "--physics: must be mog or reference, got \"nonsense\""},
        Case{"experiment_bad_physics", {"experiment", "conditions", "--physics", "Reference"},
             "--physics: must be mog or reference, got \"Reference\""},
        Case{"check_bad_criterion", {"check", "--grasp", "0,0,0", "--simulate", "--criterion", "hold"}, "--criterion"},
        Case{"check_strict_overlap", {"check", "--scene", "$D/slight_overlap.json", "--grasp", "0,0,0", "--strict"},
             "\"b\" overlaps object \"a\" (objects[0]) by 0.002 m"},
        Case{"check_bad_scene", {"check", "--scene", "$D/overlap.json", "--grasp", "0,0,0"}, "overlaps"},
        // candidates
        Case{"candidates_zero_positions", {"candidates", "--positions", "0"}, "--positions"},
        Case{"candidates_negative_positions", {"candidates", "--positions", "-4"}, "--positions"},
        Case{"candidates_huge_orientations", {"candidates", "--orientations", "99999999"}, "--orientations"},
        Case{"candidates_text_count", {"candidates", "--orientations", "seven"}, "--orientations"},
        Case{"candidates_bad_scheme", {"candidates", "--scheme", "hex"}, "--scheme"},
        Case{"candidates_negative_seed", {"candidates", "--seed", "-1"}, "--seed: expected a non-negative integer"},
        Case{"candidates_unknown_id", {"candidates", "--group", "ghost"}, "unknown object id \"ghost\""},
        // plan
        Case{"plan_zero_threads", {"plan", "--threads", "0"}, "--threads"},
        Case{"plan_bad_method", {"plan", "--method", "fastest"}, "--method"},
        Case{"plan_bad_seed", {"plan", "--seed", "1.5"}, "--seed"},
        Case{"plan_missing_scene", {"plan", "--scene", "$D/missing.json"}, "cannot open"},
        Case{"plan_pose_sigma_one_value", {"plan", "--pose-sigma", "0.001"}, "--pose-sigma: must be SXY,STH"},
        Case{"plan_pose_sigma_negative", {"plan", "--pose-sigma", "-0.001,0.01"}, "position sigma must be a length"},
        Case{"plan_pose_sigma_text", {"plan", "--pose-sigma", "1mm,1deg"}, "--pose-sigma"},
        Case{"check_pose_sigma_huge_yaw", {"check", "--grasp", "0,0,0", "--pose-sigma", "0.001,3"}, "yaw sigma"},
        Case{"plan_bad_flag", {"plan", "--frobnicate"}, "frobnicate"},
        // render
        Case{"render_no_out", {"render"}, "--out"},
        Case{"render_out_in_missing_folder", {"render", "--out", "$D/no/such/x.svg"}, "does not exist"},
        Case{"render_out_is_folder", {"render", "--out", "$D"}, "it is a directory"},
        Case{"render_bad_grasp", {"render", "--grasp", "1,2,3,4", "--out", "$D/x.svg"}, "got 4 value(s)"},
        Case{"render_bad_width", {"render", "--width", "-3", "--out", "$D/x.svg"}, "--width"},
        Case{"render_simulate_without_grasp", {"render", "--simulate", "--out", "$D/frames"}, "needs --grasp"},
        Case{"render_frames_into_a_file", {"render", "--grasp", "0,0,0", "--simulate", "--out", "$D/good.json"},
             "not a folder"},
        Case{"render_bad_scene", {"render", "--scene", "$D/nonconvex.json", "--out", "$D/x.svg"}, "not convex"},
        Case{"render_html_without_simulate", {"render", "--grasp", "0,0,0", "--html", "$D/x.html"}, "needs --simulate"},
        Case{"render_html_in_missing_folder",
             {"render", "--grasp", "0,0,0", "--simulate", "--html", "$D/no/such/x.html"}, "does not exist"},
        Case{"render_html_is_folder", {"render", "--grasp", "0,0,0", "--simulate", "--html", "$D"}, "it is a directory"},
        // experiment
        Case{"experiment_bad_objects", {"experiment", "planning", "--objects", "1,9"}, "object counts must be 2 to 7"},
        Case{"experiment_bad_method", {"experiment", "planning", "--methods", "gp,magic"}, "unknown method \"magic\""},
        Case{"experiment_zero_scenes", {"experiment", "planning", "--scenes", "0"}, "--scenes"},
        Case{"conditions_bad_objects", {"experiment", "conditions", "--objects", "8"}, "object counts must be 2 to 7"},
        Case{"conditions_bad_threads", {"experiment", "conditions", "--threads", "0"}, "--threads"},
        Case{"experiment_unwritable_out", {"experiment", "planning", "--out", "$D/no/such/r.json"}, "does not exist"},
        Case{"experiment_bad_shard", {"experiment", "planning", "--shard", "2/2"}, "--shard: expected I/N"},
        Case{"experiment_shard_not_a_fraction", {"experiment", "conditions", "--shard", "half"}, "--shard: expected I/N"},
        Case{"experiment_shard_without_results", {"experiment", "conditions", "--shard", "0/2"}, "add --results DIR"},
        Case{"experiment_shard_with_out",
             {"experiment", "conditions", "--shard", "0/2", "--results", "$D/r", "--out", "$D/x.json"},
             "--out: a shard has no outputs of its own"},
        Case{"experiment_results_is_a_file", {"experiment", "planning", "--objects", "2", "--combinations", "1", "--scenes",
                                              "1", "--results", "$D/good.json"},
             "not a folder"},
        Case{"merge_nothing", {"experiment", "merge"}, "dirs"},
        Case{"merge_not_a_folder", {"experiment", "merge", "$D/good.json"}, "not a results folder"},
        Case{"merge_not_a_results_folder", {"experiment", "merge", "$D"}, "no experiment.json"},
        Case{"merge_unwritable_out", {"experiment", "merge", "$D", "--out", "$D/no/such/r.json"}, "does not exist"},
        Case{"planning_bad_ranking", {"experiment", "planning", "--ranking", "best"}, "--ranking"},
        Case{"robustness_bad_noise", {"experiment", "robustness", "--noise", "0.001,0.01;0.002"}, "--pose-sigma: must be SXY,STH"},
        Case{"robustness_empty_noise", {"experiment", "robustness", "--noise", "0,0;"}, "--noise: has an empty level"},
        Case{"robustness_bad_planner", {"experiment", "robustness", "--planners", "area,psychic"}, "unknown planner \"psychic\""},
        Case{"fit_missing_data", {"experiment", "fit-ranking", "--data", "$D/none.csv", "--out", "$D/m.txt"}, "none.csv: cannot open"},
        Case{"fit_not_labelled", {"experiment", "fit-ranking", "--data", "$D/good.json", "--out", "$D/m.txt"}, "expected the header"},
        Case{"fit_unwritable_out", {"experiment", "fit-ranking", "--data", "$D/good.json", "--out", "$D/no/m.txt"}, "does not exist"},
        Case{"plan_bad_ranking", {"plan", "--ranking", "luck"}, "--ranking"},
        Case{"candidates_bad_ranking", {"candidates", "--ranking", "areas"}, "--ranking"},
        // the tool itself
        Case{"pick_bad_mode", {"pick", "--mode", "both"}, "--mode"},
        Case{"pick_bad_noise", {"pick", "--pose-noise", "0.001"}, "expected SXY,STH"},
        Case{"pick_noise_not_a_number", {"pick", "--pose-noise", "0.001,abc"}, "STH must be a finite number"},
        Case{"pick_negative_noise", {"pick", "--pose-noise", "-0.001,0"}, "--pose-noise"},
        Case{"pick_bad_pose_sigma", {"pick", "--pose-sigma", "0.001"}, "--pose-sigma: must be SXY,STH"},
        Case{"pick_bad_ranking", {"pick", "--ranking", "luck"}, "--ranking"},
        Case{"experiment_picking_bad_pose_sigma", {"experiment", "picking", "--pose-sigma", "a,b"}, "--pose-sigma"},
        Case{"pick_zero_attempts", {"pick", "--max-attempts", "0"}, "--max-attempts"},
        Case{"pick_bad_friction", {"pick", "--plant-object-friction", "-1"}, "--plant-object-friction"},
        Case{"pick_off_the_table", {"pick", "--scene", "$D/offtable.json"}, "lies off the table"},
        Case{"pick_overlapping_table", {"pick", "--scene", "$D/overlap.json"}, "overlaps"},
        Case{"pick_replay_into_a_file", {"pick", "--scene", "$D/good.json", "--replay", "$D/good.json"}, "good.json"},
        Case{"generate_unknown_preset", {"scene", "generate", "--preset", "paper-bin"}, "--preset"},
        Case{"generate_too_many", {"scene", "generate", "--preset", "paper-table", "--objects", "34"}, "1 to 33 objects"},
        Case{"generate_group_too_big", {"scene", "generate", "--preset", "paper-group", "--objects", "8"}, "2 to 7 objects"},
        Case{"generate_bad_seed", {"scene", "generate", "--preset", "paper-table", "--seed", "-1"}, "--seed"},
        Case{"picking_zero_tables", {"experiment", "picking", "--tables", "0"}, "--tables"},
        Case{"picking_unwritable_plot", {"experiment", "picking", "--plot", "$D/no/such/t.svg"}, "does not exist"},
        // camera render and camera validate: bad scenes, camera files, images and flags.
        Case{"camera_render_no_scene", {"camera", "render", "--out", "$D/f"}, "--scene"},
        Case{"camera_render_missing_scene", {"camera", "render", "--scene", "$D/nope.json", "--out", "$D/f"}, "nope.json: cannot open"},
        Case{"camera_render_overlap", {"camera", "render", "--scene", "$D/overlap.json", "--out", "$D/f"}, "overlaps"},
        Case{"camera_render_k8", {"camera", "render", "--scene", "$D/good.json", "--camera", "$D/cam_k8.json", "--out", "$D/f"},
             "cam_k8.json: K: must be 9 numbers"},
        Case{"camera_render_not_rigid",
             {"camera", "render", "--scene", "$D/good.json", "--camera", "$D/cam_skew.json", "--out", "$D/f"},
             "cam_skew.json: table_from_camera: is not a rigid transform"},
        Case{"camera_render_unknown_key",
             {"camera", "render", "--scene", "$D/good.json", "--camera", "$D/cam_extra.json", "--out", "$D/f"},
             "cam_extra.json: fov: unknown field"},
        Case{"camera_render_missing_field",
             {"camera", "render", "--scene", "$D/good.json", "--camera", "$D/cam_noscale.json", "--out", "$D/f"},
             "cam_noscale.json: depth_scale"},
        Case{"camera_render_camera_not_json",
             {"camera", "render", "--scene", "$D/good.json", "--camera", "$D/binary.json", "--out", "$D/f"}, "binary.json"},
        Case{"camera_render_bad_lighting", {"camera", "render", "--scene", "$D/good.json", "--lighting", "disco", "--out", "$D/f"},
             "--lighting: must be one of overhead, window, dim, flat"},
        Case{"camera_render_bad_table_color",
             {"camera", "render", "--scene", "$D/good.json", "--table-color", "plaid", "--out", "$D/f"}, "--table-color"},
        Case{"camera_render_bad_seed", {"camera", "render", "--scene", "$D/good.json", "--seed", "x", "--out", "$D/f"}, "--seed"},
        Case{"camera_render_bad_gl", {"camera", "render", "--scene", "$D/good.json", "--gl", "vulkan", "--out", "$D/f"}, "--gl"},
        Case{"camera_render_out_is_a_file", {"camera", "render", "--scene", "$D/good.json", "--out", "$D/good.json"},
             "is not a folder"},
        Case{"camera_validate_nothing", {"camera", "validate"}, "--color: is required"},
        Case{"camera_validate_missing_color",
             {"camera", "validate", "--color", "$D/none.png", "--depth", "$D/depth.png", "--camera", "$D/cam.json"},
             "none.png: cannot open"},
        Case{"camera_validate_depth_8bit",
             {"camera", "validate", "--color", "$D/color.png", "--depth", "$D/grey8.png", "--camera", "$D/cam.json"},
             "grey8.png: depth must be a 16-bit single-channel PNG, got 8-bit"},
        Case{"camera_validate_color_grey",
             {"camera", "validate", "--color", "$D/grey8.png", "--depth", "$D/depth.png", "--camera", "$D/cam.json"},
             "grey8.png: colour must be an 8-bit RGB PNG, got 8-bit grey"},
        Case{"camera_validate_color_16bit",
             {"camera", "validate", "--color", "$D/depth.png", "--depth", "$D/depth.png", "--camera", "$D/cam.json"},
             "colour must be an 8-bit RGB PNG, got 16-bit grey"},
        Case{"camera_validate_not_png",
             {"camera", "validate", "--color", "$D/notpng.png", "--depth", "$D/depth.png", "--camera", "$D/cam.json"},
             "notpng.png: is not a PNG image"},
        Case{"camera_validate_sizes_disagree",
             {"camera", "validate", "--color", "$D/color.png", "--depth", "$D/depth_small.png", "--camera", "$D/cam.json"},
             "depth_small.png: size: is 16 x 24 pixels"},
        Case{"camera_validate_camera_size",
             {"camera", "validate", "--color", "$D/color.png", "--depth", "$D/depth.png", "--camera", "$D/cam_wide.json"},
             "color.png: width: is 32 pixels, the camera"},
        Case{"camera_validate_bad_camera",
             {"camera", "validate", "--color", "$D/color.png", "--depth", "$D/depth.png", "--camera", "$D/cam_k8.json"},
             "cam_k8.json: K: must be 9 numbers"},
        Case{"camera_validate_folder_without_camera", {"camera", "validate", "$D/no_camera"}, "camera.json: cannot open"},
        Case{"camera_default_bad_height", {"camera", "default", "--height", "-1"}, "--height"},
        Case{"no_command", {}, "mog:"},
        Case{"unknown_command", {"teleport"}, "teleport"}),
    [](const ::testing::TestParamInfo<Case>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace mog::cli
