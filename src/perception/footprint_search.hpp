#pragma once
// Internal: the coarse search of footprints in a blob (correlation of rasterised
// footprints at angles over their symmetry with evidence maps of the grid) and the
// greedy choice of placements that explain the blobs.

#include <cstddef>
#include <span>
#include <vector>

#include <opencv2/core.hpp>

#include "evidence.hpp"
#include "mog/geom/pose2.hpp"
#include "mog/perception/shape_types.hpp"

namespace mog::perception::detail {

/// One rasterised footprint: its non-zero cells relative to the centroid's cell, with
/// the weights of the three channels (core, inner band, outer ring), soft-edged.
struct SparseTemplate {
  struct Tap {
    int dx = 0;
    int dy = 0;
    float core = 0.0f;
    float band = 0.0f;
    float ring = 0.0f;
  };
  int half = 0;  ///< taps lie within +-half cells
  std::vector<Tap> taps;
};

/// Rasterised footprints of every type at every search angle, at the coarse cell.
class FootprintTemplates {
 public:
  FootprintTemplates(std::span<const ShapeType> types, double coarse_cell_m, double band_m, double angle_step_rad,
                     double ring_weight);
  [[nodiscard]] std::size_t angles(std::size_t type) const { return templates_[type].size(); }
  [[nodiscard]] double angle(std::size_t type, std::size_t k) const { return angles_[type][k]; }
  [[nodiscard]] const SparseTemplate& tmpl(std::size_t type, std::size_t k) const { return templates_[type][k]; }
  /// The footprint's area in coarse cells.
  [[nodiscard]] double area_cells(std::size_t type) const { return areas_[type]; }
  [[nodiscard]] double coarse_cell() const { return cell_; }

 private:
  double cell_ = 0.002;
  std::vector<std::vector<SparseTemplate>> templates_;
  std::vector<std::vector<double>> angles_;
  std::vector<double> areas_;
};

/// A footprint placed by the search: type frame pose X_WT in the table frame.
struct Placement {
  std::size_t type = 0;
  std::size_t blob = 0;
  geom::Pose2 pose;
  double score = 0.0;         ///< in coarse cells (see footprint_search.cpp)
  double visible_share = 1.0; ///< of the footprint, inside the camera's view
  bool expected = true;       ///< found in the pass of the expected types
};

/// Searches blob `b` of `grid` for the types listed: local maxima of the correlation.
std::vector<Placement> search_blob(const Grid& grid, std::span<const Blob> blobs, std::size_t b,
                                   std::span<const ShapeType> types, std::span<const std::size_t> type_ids,
                                   const FootprintTemplates& templates, double height_tolerance_m);

/// The share of a type's footprint at X_WT inside the camera's view (a callback
/// projecting table-frame points).
struct ViewTest {
  virtual ~ViewTest() = default;
  [[nodiscard]] virtual double visible_share(const ShapeType& type, const geom::Pose2& X_WT) const = 0;
};

/// Greedy choice from `pool`: the best placement (its score less twice its overlap with
/// placements already chosen, in coarse cells) while it scores at least half its
/// visible area; `remaining[type]` limits the count of each type (SIZE_MAX: none).
/// `chosen` holds earlier placements (kept) and receives the new ones.
void choose_placements(const std::vector<Placement>& pool, std::span<const ShapeType> types,
                       const FootprintTemplates& templates, const ViewTest& view, std::vector<std::size_t>& remaining,
                       bool expected_pass, std::vector<Placement>& chosen);

}  // namespace mog::perception::detail
