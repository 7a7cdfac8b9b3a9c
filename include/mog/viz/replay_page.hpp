#pragma once
// The replay page: one self-contained HTML file that plays simulated grasps seen from
// above. A replay is a list of episodes (attempts), each a sequence of frames over the
// table as it was then, with its outcome, its reason and the metrics after it; one
// simulated grasp is one episode, a picking run one episode per attempt. The data is
// embedded in the page as JSON (format "mog-replay", documented in docs/replay.md).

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
  std::string outcome;               ///< "success", "failure", "inconclusive"
  std::string reason;                ///< why it failed or was inconclusive; empty on success
  std::vector<ReplayMetric> metrics; ///< after this episode (running totals for a run)
  std::vector<ReplayFrame> frames;   ///< at least one
};

/// Everything one page shows.
struct Replay {
  std::string title;
  model::Gripper gripper;
  std::vector<ReplayObject> objects;
  std::vector<ReplayFate> fates;
  std::vector<ReplayEpisode> episodes;
};

/// The fates of a simulated grasp: picked (a group object lifted with the gripper; with
/// the gap criterion, held between the jaws), missed (a group object that was not),
/// carried (lifted although outside the group), untouched (outside the group, not
/// lifted), unknown (the simulation was inconclusive).
std::vector<ReplayFate> grasp_fates();

/// Every object of `scene` in scene order, for Replay::objects.
std::vector<ReplayObject> replay_objects(const model::Scene& scene);

/// One simulated grasp as an episode over every scene object (frames recorded by the
/// simulator; without frames, the scene as it was and the final poses). Fates from
/// grasp_fates(); metrics: held objects, final gap, h_fmin, steps, simulated time.
ReplayEpisode simulation_episode(const model::Scene& scene, const grasp::Grasp& g, std::span<const std::size_t> group,
                                 const physics::SimulationResult& result, std::string label);

/// Checks the replay's internal consistency (indices in range, one pose per episode object
/// in every frame, known fates, at least one frame). Throws std::invalid_argument.
void validate_replay(const Replay& replay);

/// The embedded document: {"format": "mog-replay", "version": 1, "title", "gripper",
/// "objects", "fates", "episodes"}.
io::Json replay_to_json(const Replay& replay);

/// The page: HTML, CSS, script and data in one file, nothing loaded from elsewhere.
/// Validates the replay first (std::invalid_argument).
std::string render_replay_html(const Replay& replay);

}  // namespace mog::viz
