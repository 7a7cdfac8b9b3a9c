#pragma once
// A parallel-jaw gripper seen from above.

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace mog::model {

/// Two flat plates that close along one axis. Copyable value type.
///
/// Defaults: the Robotiq 2F-85 as the paper's released code models it (REFERENCE_NOTES):
/// plate centres 0.085 m apart when open, so 0.075 m between the inner faces; plates
/// 0.010 m thick along the closing axis, 0.020 m long across it, 0.030 m tall; about 100 N
/// per plate (motor control 1 x gear 100).
struct Gripper {
  std::string preset = "robotiq-2f85";  ///< the preset the values started from
  double opening_m = 0.075;             ///< distance between the inner plate faces, open
  double plate_thickness_m = 0.010;     ///< plate size along the closing axis
  double plate_length_m = 0.020;        ///< plate size across the closing axis
  double plate_height_m = 0.030;        ///< plate size in z
  double force_n = 100.0;               ///< closing force of each plate

  friend bool operator==(const Gripper&, const Gripper&) = default;
};

/// The gripper of a named preset, or nullopt. Every preset cites its source in
/// gripper.cpp.
std::optional<Gripper> gripper_preset(std::string_view name);

/// Names of all presets.
std::span<const std::string_view> gripper_preset_names();

/// Throws InputError naming `path` + ".<field>" and the value when a dimension or the
/// force is not a positive finite number within the limits of limits.hpp.
void validate_gripper(const Gripper& gripper, const std::string& path);

}  // namespace mog::model
