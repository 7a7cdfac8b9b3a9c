#pragma once
// Pictures of scenes and grasps seen from above.

#include <span>
#include <string>
#include <vector>

#include "mog/grasp/grasp.hpp"
#include "mog/viz/svg.hpp"
#include "mog/model/scene.hpp"

namespace mog::viz {

/// How to draw one grasp over a scene.
struct GraspMark {
  grasp::Grasp grasp;
  std::string color = "#1f2937";  ///< jaws and axis colour
  /// full: both jaws and the internal region S; axis: the closing axis between the
  /// inner jaw faces with a tick for each jaw; spoke: a short needle through the grasp
  /// centre along the closing axis (hundreds of candidates read as stars, one spoke per
  /// orientation).
  enum class Style { full, axis, spoke } style = Style::full;
  double opacity = 1.0;
  /// How far each jaw has moved in from the open position (m), for simulation frames.
  double left_travel_m = 0.0;
  double right_travel_m = 0.0;
};

struct RenderOptions {
  double width_px = 900.0;  ///< picture width; the height follows the scene's aspect ratio
  std::string title;        ///< caption at the top left; none when empty
  bool labels = true;       ///< write each object's id on it
  /// Colour swatches with labels, drawn in the top right corner.
  struct LegendEntry {
    std::string color;
    std::string label;
  };
  std::vector<LegendEntry> legend;
  /// When not empty: draw each object at this pose instead of its scene pose (frames).
  std::vector<geom::Pose2> poses;
  /// When not empty: each object's rise above the table (m); lifted objects are marked.
  std::vector<double> heights_m;
  /// When not empty: each object's outline colour; an empty entry keeps the default.
  std::vector<std::string> outlines;
  /// Regions of the table drawn beneath the objects (world frame), each with a label at
  /// its top left corner: the table itself, a bin.
  struct Area {
    std::vector<geom::Vec2> ring_W;
    std::string fill;
    std::string label;
  };
  std::vector<Area> areas;
  /// The world box to show; fitted to the scene, grasps and areas when empty.
  Box view;
};

/// The table with each object filled in its colour and labelled by id, and the grasps
/// on top. The view fits the objects and the grasps with a margin unless given.
std::string render_scene_svg(const model::Scene& scene, std::span<const GraspMark> grasps,
                             const RenderOptions& options = {});

/// The view render_scene_svg fits to a scene and grasps (world frame, m).
Box fitted_view(const model::Scene& scene, std::span<const GraspMark> grasps, const RenderOptions& options);

}  // namespace mog::viz
