#pragma once
// Sanity bounds on input, shared by the model's validation and the readers. Lengths in
// metres, areas in m^2, angles in radians.

#include <cstddef>

namespace mog::model {

/// Largest |coordinate| accepted anywhere (vertices, poses, grasps): a table is not
/// 100 m across, so larger values are unit mistakes (mm given as m) or garbage.
inline constexpr double kMaxAbsCoordinate = 100.0;
/// Largest |angle| accepted; angles are wrapped, but 1e3 rad is surely a mistake.
inline constexpr double kMaxAbsAngle = 1000.0;
/// An object footprint must have at least this area: 1 mm^2.
inline constexpr double kMinObjectArea = 1e-6;
/// ... and at least this minimum width: 0.5 mm.
inline constexpr double kMinObjectWidth = 5e-4;
/// Largest object height and gripper dimension: 10 m.
inline constexpr double kMaxLength = 10.0;
/// Largest gripper force (N); the physics decides whether it is sane to simulate.
inline constexpr double kMaxForce = 1e12;
/// Most objects in a scene.
inline constexpr std::size_t kMaxSceneObjects = 4096;
/// Two objects whose interiors overlap by more than this (m) are rejected.
inline constexpr double kOverlapTolerance = 1e-6;

}  // namespace mog::model
