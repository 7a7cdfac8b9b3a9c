#pragma once
// Random scenes of the paper's simulation protocol (sec. 7.2, as its released code does
// it): N objects of given classes lined up along y with small gaps, jittered across.

#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "mog/model/object_shape.hpp"
#include "mog/model/rng.hpp"
#include "mog/model/scene.hpp"

namespace mog::experiments {

/// Placement parameters; the defaults are the released code's.
struct ProtocolOptions {
  double gap_m = 0.001;                         ///< added to the two spacing widths between centres
  double jitter_m = 0.015;                      ///< centre offset across the row, uniform in +-jitter
  double yaw_rad = std::numbers::pi / 10.0;     ///< yaw uniform in +-yaw
  std::size_t max_attempts = 100000;            ///< object draws before giving up
};

/// The object classes of an N-object scene (N in 2..7), in row order:
///  2: t1 t1 (distinct) | 3: t1 t2 t3 | 4: t1 t2 t2 t3 | 5: t2 x3, t3 x2 | 6: t2 x4, t3 x2 |
///  7: t2 x7. For 5 the released code reused the 4-object draw; we use exactly five, of
///  the classes between the 4- and 6-object mixes (with a t1 the row would be 79 mm
///  long, beyond the 75 mm opening).
/// Throws std::invalid_argument outside 2..7.
std::vector<std::string> protocol_classes(std::size_t num_objects);

/// Draws distinct shapes of the classes of protocol_classes(n) from the library.
std::vector<const model::ObjectShape*> draw_protocol_shapes(std::size_t num_objects, const model::ObjectLibrary& library,
                                                            model::Rng& rng);

/// Lines the shapes up along y: centre i+1 lies gap + w_i + w_{i+1} beyond centre i (w
/// the shapes' spacing widths), each centre jittered in x and each yaw drawn. An object
/// overlapping one placed before it is redrawn (the released code redraws the whole row,
/// which for seven plates practically never succeeds). The row is centred on the
/// origin; object ids are the shape names. Throws std::runtime_error after
/// max_attempts object draws.
model::Scene place_in_a_row(const std::vector<const model::ObjectShape*>& shapes, model::Rng& rng,
                            const ProtocolOptions& options = {}, const model::Gripper& gripper = {});

/// The protocol's scene set for one class: `combinations` draws of shapes, each placed
/// `scenes_per_combination` times (the paper: 20 x 10), from one seed.
std::vector<model::Scene> protocol_scenes(std::size_t num_objects, std::size_t combinations,
                                          std::size_t scenes_per_combination, std::uint64_t seed,
                                          const model::ObjectLibrary& library, const ProtocolOptions& options = {});

}  // namespace mog::experiments
