#pragma once
// The replay page: one self-contained HTML file that plays simulated grasps seen from
// above. A replay is a list of episodes (attempts), each a sequence of frames over the
// table as it was then, with its outcome, its reason and the metrics after it; one
// simulated grasp is one episode, a picking run one episode per attempt. The data is
// embedded in the page as JSON (format "mog-replay", documented in docs/replay.md).

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "mog/geom/pose2.hpp"
#include "mog/geom/vec2.hpp"
#include "mog/grasp/grasp.hpp"
#include "mog/io/json_read.hpp"
#include "mog/model/gripper.hpp"
#include "mog/model/scene.hpp"
#include "mog/physics/grasp_simulator.hpp"
#include "mog/physics/picking_cell.hpp"

namespace mog::viz {

/// One object of the run as the page draws it.
struct ReplayObject {
  std::string id;
  std::string color;                   ///< its own colour, "#rrggbb"
  std::vector<geom::Vec2> vertices_O;  ///< footprint in the object frame (m), counter-clockwise
  double height_m = 0.0;
};

/// What became of an object in an episode, and how the page paints it.
struct ReplayFate {
  std::string name;         ///< e.g. "picked"; episodes refer to fates by name
  std::string color;        ///< fill, "#rrggbb"
  std::string description;  ///< the legend's text
};

/// The table at one instant of an episode.
struct ReplayFrame {
  double time_s = 0.0;              ///< since the episode began
  std::string phase;                ///< "close", "lift", ...
  std::vector<geom::Pose2> poses;   ///< world frame, one per episode object
  std::vector<double> heights_m;    ///< rise above the table, one per episode object
  double left_jaw_travel_m = 0.0;   ///< how far each jaw has moved in from the open position
  double right_jaw_travel_m = 0.0;
  double lift_m = 0.0;              ///< gripper rise
  /// How far the gripper has moved horizontally from the grasp (world frame, m): the
  /// picking cell's carry to the bin; zero in a grasp check.
  geom::Vec2 gripper_offset_m;
};

/// A number shown beside the picture, e.g. {"success rate", 80, "%"}.
struct ReplayMetric {
  std::string name;
  double value = 0.0;
  std::string unit;  ///< printed after the value; may be empty
};

/// One attempt: a grasp tried on the table as it was then.
struct ReplayEpisode {
  std::string label;                 ///< e.g. "attempt 3"
  grasp::Grasp grasp;                ///< world frame
  std::vector<std::size_t> objects;  ///< indices into Replay::objects on the table now
  std::vector<std::size_t> group;    ///< positions in `objects` the grasp aims at
  std::vector<std::string> fates;    ///< one fate name per episode object
  /// A simulated grasp: "success", "failure", "inconclusive"; an attempt of a picking run:
  /// "picked", "missed", "jaws_landed", "inconclusive", "pushed".
  std::string outcome;
  std::string reason;                ///< why it failed or was inconclusive; empty on success
  /// Where the camera saw each episode object when the grasp was planned (world frame);
  /// empty when the planner saw the truth. The page outlines them dashed.
  std::vector<geom::Pose2> observed;
  std::vector<ReplayMetric> metrics; ///< after this episode (running totals for a run)
  std::vector<ReplayFrame> frames;   ///< at least one
  /// The camera's frame the attempt was planned on, with the estimate drawn over it (PNG
  /// bytes: an RGB-D camera's overlay); empty: none. The page shows it beside the table.
  std::string camera_png;
  /// The arm's straight moves of a picking attempt, for the page's side view: the open
  /// gripper descends from `approach_m` above the grasp (its frames' lift going from
  /// approach_m to 0), closes, rises to `retreat_m`; the plates' lower face is
  /// `plate_bottom_m` above the table at the grasp. Unset: no side view.
  std::optional<double> approach_m;
  double retreat_m = 0.0;
  double plate_bottom_m = 0.0;
};

/// The playback speeds the page offers (fractions of real time).
inline constexpr std::array<double, 5> kReplaySpeeds{0.05, 0.1, 0.25, 0.5, 1.0};

/// Everything one page shows.
struct Replay {
  std::string title;
  model::Gripper gripper;
  std::vector<ReplayObject> objects;
  std::vector<ReplayFate> fates;
  std::vector<ReplayEpisode> episodes;
  /// The picking cell's table and bin, drawn under the objects and kept in view; none for
  /// a grasp on a bare table.
  std::optional<physics::CellLayout> cell;
  /// The page's playback speed when it opens, one of kReplaySpeeds: a grasp lasts 0.1-0.3 s
  /// (0.1x), an attempt of the picking cell with its carry to the bin about 2 s.
  double speed = 0.1;
};

/// The fates of a simulated grasp: picked (a group object lifted with the gripper; with
/// the gap criterion, held between the jaws), missed (a group object that was not),
/// carried (lifted although outside the group), untouched (outside the group, not
/// lifted), unknown (the simulation was inconclusive).
std::vector<ReplayFate> grasp_fates();

/// Every object of `scene` in scene order, for Replay::objects.
std::vector<ReplayObject> replay_objects(const model::Scene& scene);

/// Frames recorded by a simulator as replay frames, up to the first one holding a number
/// that is not finite (a broken simulation: what came before it).
std::vector<ReplayFrame> replay_frames(std::span<const physics::Frame> frames);

/// The scene as it stands: one frame of every object at rest, the gripper open.
ReplayFrame still_frame(const model::Scene& scene, std::string phase);

/// One simulated grasp as an episode over every scene object (frames recorded by the
/// simulator; without frames, the scene as it was and the final poses). Fates from
/// grasp_fates(); metrics: held objects, final gap, h_fmin, steps, simulated time.
ReplayEpisode simulation_episode(const model::Scene& scene, const grasp::Grasp& g, std::span<const std::size_t> group,
                                 const physics::SimulationResult& result, std::string label);

/// Checks the replay's internal consistency (indices in range, one pose per episode object
/// in every frame and in `observed`, known fates and outcomes, at least one frame, finite
/// numbers, a speed the page offers). Throws std::invalid_argument.
void validate_replay(const Replay& replay);

/// The embedded document: {"format": "mog-replay", "version": 2, "title", "speed",
/// "gripper", "objects", "fates", "episodes", and "cell" when set}; an episode with an
/// approach has "approach", "retreat" and "plate_bottom" (m). Frames are stored
/// compactly: an episode's "poses" are its first frame, "moving" lists the objects whose
/// pose or height changes in a later frame, and each frame holds only those. Poses,
/// heights and gripper positions are rounded to 10 um, angles to 1e-4 rad, times to 0.1 ms
/// (docs/replay.md).
io::Json replay_to_json(const Replay& replay);

/// The page: HTML, CSS, script and data in one file, nothing loaded from elsewhere.
/// Validates the replay first (std::invalid_argument).
std::string render_replay_html(const Replay& replay);

}  // namespace mog::viz
