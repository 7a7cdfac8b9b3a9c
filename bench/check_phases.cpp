// Where a check's steps go, on the checks of the verdict reference set: per outcome class,
// the steps of closing and of lifting, and how early the outcome of a failure is already
// visible in the recorded frames (every 10 ms), with how often the same early sign shows
// in a check that ends otherwise. Drives the "stop as soon as the outcome is decided"
// measurements in docs/physics.md.
//
//   build/bench/check_phases [FILE.jsonl] [EVERY]   (defaults: tests/data/verdicts.jsonl, 1)
//
// Early signs, tested on every frame of the closing phase:
//   narrow  the gap between the jaws is below h_fmin - line tolerance (the "not in a line"
//           verdict's test) and stays so to the end of closing
//   out     a group object has no area between the jaws (the "escaped" test) and stays so
// A sign that appears in a check whose verdict is not the sign's failure would make an
// early stop wrong there: those counts must be 0 for a stop on that sign to be sound.

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <tuple>

#include "mog/experiments/verdict_reference.hpp"
#include "mog/geom/polygon_ops.hpp"
#include "mog/grasp/conditions.hpp"
#include "mog/io/file_io.hpp"
#include "mog/io/library_json.hpp"
#include "mog/physics/mujoco_simulator.hpp"

namespace {

using namespace mog;

struct ClassStats {
  std::vector<double> steps, close_steps, lift_steps;
  std::vector<double> narrow_from, out_from;  // share of the closing time before the sign holds for good
  std::size_t narrow_seen = 0, out_seen = 0;  // checks where the sign appears at some frame
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// whether each closing frame shows the sign; the first frame from which it holds to the end.
std::size_t holds_from(const std::vector<bool>& sign) {
  std::size_t k = sign.size();
  while (k > 0 && sign[k - 1]) --k;
  return k;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string file = argc > 1 ? argv[1] : MOG_SOURCE_DIR "/tests/data/verdicts.jsonl";
  const std::size_t every = argc > 2 ? static_cast<std::size_t>(std::stoul(argv[2])) : 1;
  const model::ObjectLibrary& lib = io::builtin_library();
  const experiments::VerdictReference ref = experiments::parse_verdict_reference(io::read_text_file(file), file, lib);
  const physics::PhysicsOptions po;
  std::map<std::string, ClassStats> stats;
  std::map<std::tuple<std::size_t, std::size_t, std::vector<std::size_t>>, std::unique_ptr<physics::GraspSimulator>> sims;
  for (const std::size_t i : experiments::verdict_subset(ref, every)) {
    const experiments::ReferenceCheck& c = ref.checks[i];
    if (c.pick == experiments::CheckPick::colliding) continue;
    const model::Scene& scene = ref.find_scene(c.objects, c.scene)->scene;
    auto& sim = sims[{c.objects, c.scene, c.group}];
    if (!sim) sim = experiments::make_check_simulator(ref, c, po);
    const physics::SimulationResult r = sim->simulate(c.grasp, c.group, true);
    ClassStats& s = stats[std::string(experiments::to_string(experiments::classify_outcome(r)))];
    const model::Gripper& g = scene.gripper();
    std::vector<bool> narrow, out;
    for (const physics::Frame& f : r.frames) {
      if (f.phase != "close") continue;
      const double gap = g.opening_m - f.left_jaw_travel_m - f.right_jaw_travel_m;
      narrow.push_back(gap < r.h_fmin_m - po.line_tolerance_m);
      const double left_face = 0.5 * g.opening_m - f.left_jaw_travel_m;
      const double right_face = -0.5 * g.opening_m + f.right_jaw_travel_m;
      const geom::Vec2 axis = geom::unit_from_angle(c.grasp.theta);
      const grasp::Quad closed = grasp::oriented_rectangle(
          geom::Vec2{c.grasp.x, c.grasp.y} + (0.5 * (left_face + right_face)) * axis, axis,
          0.5 * std::max(left_face - right_face, 1e-9), 0.5 * g.plate_length_m);
      bool any_out = false;
      for (const std::size_t k : c.group) {
        const geom::ConvexPolygon now = scene.object(k).shape().footprint.transformed(f.poses[k]);
        any_out = any_out || geom::intersection_area(now.vertices(), grasp::ring(closed)) <= grasp::kAreaTolerance;
      }
      out.push_back(any_out);
    }
    // the lift runs after a line equilibrium: its steps are fixed.
    const experiments::OutcomeClass cls = experiments::classify_outcome(r);
    const bool lifted = cls == experiments::OutcomeClass::success || cls == experiments::OutcomeClass::not_lifted;
    const std::size_t lift =
        lifted ? static_cast<std::size_t>((po.lift_duration_s + po.hold_duration_s) / po.lift_timestep_s + 0.5) : 0;
    s.steps.push_back(static_cast<double>(r.steps));
    s.lift_steps.push_back(static_cast<double>(lift));
    s.close_steps.push_back(static_cast<double>(r.steps - lift));
    const auto share_before = [&](const std::vector<bool>& sign) {
      return sign.empty() ? 1.0 : static_cast<double>(holds_from(sign)) / static_cast<double>(sign.size());
    };
    const bool narrow_seen = std::find(narrow.begin(), narrow.end(), true) != narrow.end();
    const bool out_seen = std::find(out.begin(), out.end(), true) != out.end();
    s.narrow_seen += narrow_seen ? 1 : 0;
    s.out_seen += out_seen ? 1 : 0;
    if ((narrow_seen || out_seen) && r.verdict == physics::Verdict::success) {
      std::printf("a success shows the %s sign: check %zu (%zu objects, scene %zu, %s, rank %zu)\n",
                  narrow_seen ? "narrow" : "out", i, c.objects, c.scene, std::string(experiments::to_string(c.pick)).c_str(),
                  c.rank);
    }
    s.narrow_from.push_back(share_before(narrow));
    s.out_from.push_back(share_before(out));
  }
  std::printf("%-13s %6s %7s %7s %7s %12s %12s %11s %11s\n", "class", "checks", "steps", "close", "lift", "narrow_from",
              "out_from", "narrow_any", "out_any");
  for (const auto& [name, s] : stats) {
    std::printf("%-13s %6zu %7.0f %7.0f %7.0f %12.2f %12.2f %11zu %11zu\n", name.c_str(), s.steps.size(), median(s.steps),
                median(s.close_steps), median(s.lift_steps), median(s.narrow_from), median(s.out_from), s.narrow_seen,
                s.out_seen);
  }
  std::printf("steps, close, lift: medians; narrow_from / out_from: median share of the closing frames before the sign\n"
              "holds to the end (1: never holds); narrow_any / out_any: checks where the sign shows at some frame.\n");
  return 0;
}
