#include "scene_flags.hpp"

#include "mog/io/grasp_json.hpp"
#include "mog/io/parse_text.hpp"
#include "mog/model/input_error.hpp"
#include "mog/model/limits.hpp"

namespace mog::cli {

void add_scene_flag(CLI::App& cmd, std::string& path) {
  cmd.add_option("--scene", path, "scene JSON file (default: the built-in default scene)")->type_name("FILE");
}

CLI::Option* add_grasp_flag(CLI::App& cmd, std::string& text, const std::string& what) {
  return cmd.add_option("--grasp", text, what + ": X,Y,THETA (m, m, rad); theta is the closing axis")->type_name("X,Y,THETA");
}

void add_group_flag(CLI::App& cmd, std::string& ids) {
  cmd.add_option("--group", ids, "ids of the objects to grasp (default: every object)")->type_name("ID,ID,...");
}

std::vector<std::size_t> group_of(const model::Scene& scene, const std::string& group_flag) {
  if (group_flag.empty()) return io::resolve_group(scene, {}, "--group");
  return io::resolve_group(scene, io::parse_id_list(group_flag, "--group"), "--group");
}

void add_overlap_flags(CLI::App& cmd, ObservationFlags& f) {
  cmd.add_option("--overlap-tolerance", f.overlap_tolerance,
                 "objects of the scene may overlap by up to this (m) and are then moved apart by the smallest "
                 "translation (default: from --pose-sigma, else " +
                     format_number(model::ObservationOptions{}.overlap_tolerance_m) +
                     " m, for 1 mm / 1 degree camera error)")
      ->type_name("M");
  cmd.add_flag("--strict", f.strict, "refuse any overlap beyond 1 um instead of separating objects");
}

void add_pose_sigma_flag(CLI::App& cmd, std::string& text) {
  cmd.add_option("--pose-sigma", text,
                 "standard deviation of the observed poses' error: of x and y (m), and of yaw (rad)")
      ->type_name("SXY,STH");
}

void add_observation_flags(CLI::App& cmd, ObservationFlags& f) {
  add_overlap_flags(cmd, f);
  add_pose_sigma_flag(cmd, f.pose_sigma);
}

std::optional<model::PoseSigma> pose_sigma_of(const std::string& text) {
  if (text.empty()) return std::nullopt;
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos) {
    throw InputError("--pose-sigma", {}, "must be SXY,STH (m, rad), e.g. 0.001,0.0175; got \"" + text + "\"");
  }
  const model::PoseSigma sigma{io::parse_double(std::string_view(text).substr(0, comma), "--pose-sigma"),
                               io::parse_double(std::string_view(text).substr(comma + 1), "--pose-sigma")};
  model::validate_pose_sigma(sigma, "--pose-sigma");
  return sigma;
}

model::ObservationOptions observation_options(const ObservationFlags& f) {
  model::ObservationOptions o;
  if (!f.overlap_tolerance.empty()) {
    o.overlap_tolerance_m = io::parse_double(f.overlap_tolerance, "--overlap-tolerance");
    o.object_sigmas = false;  // the tolerance given holds for every pair
    if (o.overlap_tolerance_m < 0.0 || o.overlap_tolerance_m > model::kMaxOverlapTolerance) {
      throw InputError("--overlap-tolerance", {},
                       "must be a length in [0, " + format_number(model::kMaxOverlapTolerance) + "] m, got " +
                           f.overlap_tolerance);
    }
  } else if (const auto sigma = pose_sigma_of(f.pose_sigma)) {
    o.overlap_tolerance_m = model::overlap_tolerance_for(*sigma);
    o.pose_sigma = *sigma;
  }
  return o;
}

}  // namespace mog::cli
