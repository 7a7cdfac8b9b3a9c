#pragma once
// The picking cell's camera in the loop: each attempt starts from what it reports of the
// true table. With the pose-noise model, the true poses plus seeded error; with the RGB-D
// model, a frame of the true table rendered by the cell's camera (physics) and perceived
// (perception), the objects the cell knows to be on its table expected.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mog/model/rgbd_frame.hpp"
#include "mog/model/rng.hpp"
#include "mog/model/scene.hpp"
#include "mog/pick/observation.hpp"

namespace mog::pick {

/// What perception made of one frame, for the attempt's record.
struct PerceptionReport {
  std::size_t found = 0;                 ///< objects in the observed scene
  std::vector<std::string> missing;      ///< expected ids not found
  std::vector<std::string> unexpected;   ///< found beyond the expected objects
  double unexplained_share = 0.0;        ///< perception's unexplained pixels, share of the foreground
  double render_s = 0.0;                 ///< wall time of rendering the frame (timing)
  double perceive_s = 0.0;               ///< wall time of perceiving it (timing)
};

/// One observation of the cell's table.
struct CellObservation {
  model::ResolvedObservation observation;
  std::optional<PerceptionReport> perception;  ///< with the RGB-D camera
  std::optional<model::RgbdFrame> frame;       ///< with the RGB-D camera, when recording
  /// The overlay of the estimate on the frame, PNG bytes, when recording.
  std::vector<std::uint8_t> overlay_png;
};

/// The camera of one picking run. Not copyable.
class CellObserver {
 public:
  /// `table` is the cell's table at the start: the RGB-D camera's perception knows its
  /// objects' shapes. `seed` seeds the pose noise (the stream run_picking has always used)
  /// and the frames' sensor noise. Throws physics::RenderError when the RGB-D camera
  /// has no OpenGL, InputError for a camera that validate_camera refuses.
  CellObserver(const CameraOptions& options, const model::Scene& table, std::uint64_t seed);
  ~CellObserver();
  CellObserver(const CellObserver&) = delete;
  CellObserver& operator=(const CellObserver&) = delete;

  /// What the camera reports of `truth`, the cell's table now. `previous` is the last
  /// observation (null before the first): with the RGB-D camera the expected objects are
  /// those still on the table, at their last observed poses where seen (their poses only
  /// hand out ids). Throws InputError when no valid observation can be had (pose noise
  /// beyond the tolerance after max_draws draws, or a frame perception refuses).
  CellObservation observe(const model::Scene& truth, const model::Scene* previous, bool record);

  /// The pose uncertainty that explains the camera's changes between frames of an
  /// unchanged table (the noise, or 1 mm and 1 degree for the RGB-D camera).
  [[nodiscard]] model::PoseSigma change_tolerance() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mog::pick
