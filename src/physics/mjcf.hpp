#pragma once
// The MJCF text of a grasp scene: table, gripper (a mocap base carrying a lift joint and
// two jaw slides), and one free body per object. No MuJoCo types here.

#include <span>
#include <string>

#include "mog/model/scene.hpp"
#include "mog/physics/grasp_simulator.hpp"

namespace mog::physics::detail {

/// Names used in the model, so the simulator can find its parts.
inline constexpr const char* kBaseBody = "base";
inline constexpr const char* kLiftJoint = "lift";
inline constexpr const char* kLeftJoint = "jaw_left";
inline constexpr const char* kRightJoint = "jaw_right";
inline constexpr const char* kLeftMotor = "close_left";
inline constexpr const char* kRightMotor = "close_right";
inline constexpr const char* kLiftServo = "lift_servo";
inline constexpr const char* kCarryXJoint = "carry_x";
inline constexpr const char* kCarryYJoint = "carry_y";
inline constexpr const char* kCarryXServo = "carry_x_servo";
inline constexpr const char* kCarryYServo = "carry_y_servo";
/// Body and geom of simulated object k: "obj<k>", where k indexes `objects` below.
std::string object_body_name(std::size_t k);

/// Gripper body mass and the jaws' (kg); the lift servo's stiffness (N/m).
inline constexpr double kGripperMass = 1.0;
inline constexpr double kJawMass = 1.0;
inline constexpr double kLiftStiffness = 20000.0;
/// The carrier body's mass (kg) and its servos' stiffness (N/m), when the model has carry
/// joints: a 4 kg gripper tracks a 0.5 m/s move within about 15 mm.
inline constexpr double kCarrierMass = 1.0;
inline constexpr double kCarryStiffness = 20000.0;

/// Inner faces never get closer than this (m): the stroke limit of each jaw is
/// opening/2 - kMinGap/2, so the jaws can neither cross nor pass the centre.
inline constexpr double kMinGap = 1e-3;

/// A pose coordinate (m or rad) as the model text holds it and MuJoCo reads it back: the
/// text has 12 significant digits.
double pose_number(double v);

/// True when the footprint is a rectangle (simulated as a box, faster and more robust
/// than a mesh).
bool is_rectangle(const geom::ConvexPolygon& p);

/// The model of the given scene objects (scene indices) and the scene's gripper. With
/// `carry_joints`, a carrier body with two horizontal slides (x and y of the base frame)
/// and their position servos sits between the mocap base and the gripper.
std::string build_mjcf(const model::Scene& scene, std::span<const std::size_t> objects, const PhysicsOptions& options,
                       bool carry_joints = false);

/// The model text and its structure: the text without the objects' poses, the same for
/// every placement of the same objects in the same order, which keys compiled models
/// (model_cache.hpp).
struct MjcfText {
  std::string text;
  std::string structure;
};
/// build_mjcf and the structure, in one pass.
MjcfText build_mjcf_text(const model::Scene& scene, std::span<const std::size_t> objects, const PhysicsOptions& options,
                         bool carry_joints = false);

/// Height of the jaws' lower face above the table (m): below every object's top.
double jaw_bottom(const model::Scene& scene, std::span<const std::size_t> objects);

}  // namespace mog::physics::detail
