#include "mog/model/gripper.hpp"

#include <array>
#include <cmath>
#include <sstream>

#include "mog/model/input_error.hpp"
#include "mog/model/limits.hpp"

namespace mog::model {

namespace {

// robotiq-2f85: Robotiq 2F-85 as modelled in the paper's released code (85 mm between
// plate centres, 10 x 20 x 30 mm plates, 100 N per plate); the 2F-85 datasheet gives an
// 85 mm stroke and 20-235 N grip force.
constexpr std::array<std::string_view, 1> kPresetNames{"robotiq-2f85"};

void check_positive(double value, double max, const std::string& path, const char* field, const char* unit) {
  if (!std::isfinite(value) || !(value > 0.0) || value > max) {
    std::ostringstream os;
    os.precision(9);
    os << "must be a positive number of at most " << max << " " << unit << ", got " << value;
    throw InputError({}, path + "." + field, os.str());
  }
}

}  // namespace

std::optional<Gripper> gripper_preset(std::string_view name) {
  if (name == "robotiq-2f85") return Gripper{};
  return std::nullopt;
}

std::span<const std::string_view> gripper_preset_names() { return kPresetNames; }

void validate_gripper(const Gripper& g, const std::string& path) {
  check_positive(g.opening_m, kMaxLength, path, "opening", "m");
  check_positive(g.plate_thickness_m, kMaxLength, path, "plate_thickness", "m");
  check_positive(g.plate_length_m, kMaxLength, path, "plate_length", "m");
  check_positive(g.plate_height_m, kMaxLength, path, "plate_height", "m");
  check_positive(g.force_n, kMaxForce, path, "force", "N");
}

}  // namespace mog::model
