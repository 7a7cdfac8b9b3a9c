#pragma once
// How well perception sees the cell's tables (docs/perception.md, "Measurements"): paper
// tables rendered by the cell's camera, with its sensor noise, perceived, and the estimates
// compared with the truth: found, identified and spurious shares, pose errors (centroid,
// yaw modulo each shape's symmetry, Hausdorff distance of the footprints), calibration of
// the estimates' pose sigmas, and time per frame.

#include <cstdint>
#include <string>
#include <vector>

#include "mog/experiments/paper_table.hpp"
#include "mog/experiments/scene_runner.hpp"
#include "mog/experiments/statistics.hpp"
#include "mog/io/json_read.hpp"
#include "mog/pick/observation.hpp"

namespace mog::experiments {

/// Where the camera is for each table.
enum class CameraViews : std::uint8_t {
  fixed,   ///< the options' camera and lighting for every table
  varied,  ///< per table: height 0.75-0.95 m, tilt 0-8 degrees, any yaw about the optical
           ///< axis, a lighting preset and a table colour, drawn from the table's seed
};

struct PerceptionExperimentOptions {
  std::size_t tables = 20;
  std::uint64_t seed = 2022;  ///< table k is paper_table(seed + k); its frame's noise seed + k too
  PaperTableOptions table;
  CameraViews views = CameraViews::fixed;
  /// The camera, the cell's look and perception's options (with views fixed).
  pick::RgbdCameraOptions camera;
  /// Perceive with the table's objects expected (as the picking cell does).
  bool expect = false;
};

/// One table's frame and what perception made of it.
struct PerceptionObjectRecord {
  std::string id;
  bool found = false;
  bool identified = false;
  bool border = false;        ///< the footprint is not wholly inside the image
  double dx_m = 0.0;          ///< estimated minus true centroid
  double dy_m = 0.0;
  double centroid_error_m = 0.0;
  double yaw_error_rad = 0.0;
  double hausdorff_m = 0.0;
  double sigma_xy_m = 0.0;    ///< the estimate's own pose sigma (0 when not found)
  double sigma_theta_rad = 0.0;
  double confidence = 0.0;
};

struct PerceptionTableRecord {
  std::size_t table = 0;
  io::Json view;              ///< the camera's height, tilt, yaw, lighting and table colour
  std::vector<PerceptionObjectRecord> objects;
  std::size_t estimates = 0;
  std::size_t spurious = 0;
  double unexplained_share = 0.0;
  double render_s = 0.0;      ///< timings
  double perceive_s = 0.0;
};

/// Over every table.
struct PerceptionSummary {
  std::size_t tables = 0;
  std::size_t objects = 0;
  std::size_t estimates = 0;
  double found_percent = 0.0;
  double identified_percent = 0.0;       ///< of the objects
  double spurious_percent = 0.0;         ///< of the estimates
  /// Of the identified objects: medians and 95th percentiles.
  double centroid_median_m = 0.0, centroid_p95_m = 0.0;
  double yaw_median_rad = 0.0, yaw_p95_rad = 0.0;
  double hausdorff_median_m = 0.0, hausdorff_p95_m = 0.0;
  /// Calibration: share of |dx| and |dy| within 2 sigma_xy (both axes pooled), and of the
  /// yaw errors within 2 sigma_theta; a Gaussian estimate gives 95.4 %.
  double xy_within_2sigma_percent = 0.0;
  double theta_within_2sigma_percent = 0.0;
  std::size_t border_objects = 0;
  double border_found_percent = 0.0;
  Summary perceive_s;                    ///< per frame
  Summary render_s;
};

/// The experiment on the scene runner: scene k is table k.
SceneExperiment perception_scene_experiment(const PerceptionExperimentOptions& options, const model::ObjectLibrary& library);

/// The summary of the records of the tables run, and the outputs of the registry.
PerceptionSummary perception_summary(std::span<const PerceptionTableRecord> records);
std::vector<PerceptionTableRecord> perception_records(std::span<const SceneRecords> scenes);
io::Json perception_summary_to_json(const PerceptionSummary& s, const io::Json& options);
std::string perception_to_csv(std::span<const PerceptionTableRecord> records);
/// Error distributions (centroid and Hausdorff, mm) as bar charts of their shares.
std::string perception_plot_svg(std::span<const PerceptionTableRecord> records);

io::Json perception_experiment_options_to_json(const PerceptionExperimentOptions& o, const model::ObjectLibrary& library);

}  // namespace mog::experiments
