#pragma once
// Random tables of the paper's picking experiment (sec. 7.4): its 33 objects placed at
// random, without overlap, in clusters on a table, "so that multi-object grasps are
// possible" ("we clustered objects arbitrarily").

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mog/model/object_shape.hpp"
#include "mog/model/scene.hpp"

namespace mog::experiments {

/// The library shape left out of the paper's table: its footprint is exactly that of
/// pink_hex (the released object set models one hexagon under two names), so the 34
/// shapes are 33 objects, as in the paper.
inline constexpr std::string_view kPaperTableOmittedShape = "red_hex_large";

/// How the objects of a cluster lie. scatter: at random around the cluster's centre, yaws
/// near the cluster's. rows: side by side along a line through the centre, as the rows
/// of the protocol of sec. 7.2 (1 mm gaps plus the objects' spacing widths, jittered
/// across the row, yaws within the protocol's +- pi/10 of the row's). mixed: a share of
/// the clusters (PaperTableOptions::row_share) rows, the others scattered: the layout
/// calibrated to the paper's own tables (docs/picking.md, "Tables like the paper's").
enum class ClusterLayout : std::uint8_t { scatter, rows, mixed };

/// "scatter", "rows", "mixed".
std::string_view to_string(ClusterLayout layout);
std::optional<ClusterLayout> parse_cluster_layout(std::string_view text);
/// Every layout's name, ", " between them.
std::string cluster_layout_names();

/// The mixed layout's share of row clusters, calibrated so that the multi-object system
/// plans groups of 1-6 objects about as often as the paper's robot did (docs/picking.md).
inline constexpr double kPaperRowShare = 0.4;

/// How a table is laid out. Lengths in m, world (table) frame centred on the table.
struct PaperTableOptions {
  ClusterLayout layout = ClusterLayout::rows;
  std::size_t objects = 33;          ///< objects on the table, 1 to the 33 of the paper's set
  double area_size_x_m = 0.60;       ///< objects lie inside this area: the 0.7 x 0.5 m cell table
  double area_size_y_m = 0.40;       ///< less a 5 cm margin on every side
  /// Clusters the objects are split into (round robin over a shuffle); 0: one per 4.5
  /// objects, rounded (7 for 33).
  std::size_t clusters = 0;
  double cluster_separation_m = 0.10;  ///< cluster centres at least this far apart (when they fit)
  double cluster_spread_m = 0.025;     ///< standard deviation of an object's offset from its centre, per axis
  /// Yaw of an object: its cluster's yaw (uniform) plus a uniform draw within +- this
  /// (rad); pi: every yaw uniform.
  double yaw_spread_rad = 0.3141592653589793;
  double min_gap_m = 0.001;            ///< objects at least this far apart (the protocol's 1 mm)
  /// mixed: round(row_share x clusters) clusters, drawn at random, are rows.
  double row_share = kPaperRowShare;
  std::size_t max_draws = 2000;        ///< draws per object before it tries another cluster
};

/// The paper's table objects in library order: every shape of the library's t1, t2 and
/// t3 classes except kPaperTableOmittedShape. Throws std::runtime_error when the library
/// lacks them.
std::vector<const model::ObjectShape*> paper_table_shapes(const model::ObjectLibrary& library);

/// A table of options.objects of the paper's objects (a seeded choice when fewer than
/// 33), ids the shape names, yaws uniform, in clusters. Deterministic for a seed. Throws
/// std::invalid_argument for options out of range and std::runtime_error when the
/// objects do not fit.
model::Scene paper_table(const model::ObjectLibrary& library, std::uint64_t seed, const PaperTableOptions& options = {},
                         const model::Gripper& gripper = {});

/// A scene of the protocol of sec. 7.2 with `objects` objects (2 to 7): the row of
/// protocol_scenes, drawn from `seed`.
model::Scene paper_group(const model::ObjectLibrary& library, std::size_t objects, std::uint64_t seed);

}  // namespace mog::experiments
