// The verdict reference set re-simulated with other physics options: how many verdicts
// stay, and what the checks cost (steps and CPU time), against the defaults in the same
// run. For trying a cheaper setting before changing a default (docs/physics.md).
//
//   build/bench/physics_whatif FILE.jsonl EVERY [name=value ...]
//
// EVERY: only the checks of every EVERY-th scene of each object count. Names are
// PhysicsOptions fields: timestep_s, lift_timestep_s, close_speed_mps, rest_speed_mps,
// rest_window_s, lift_duration_s, hold_duration_s, preposition_clearance_m,
// line_stop_window_s, line_stop_margin_m, and stop_on_escape and kinematic_lift (0 or 1).

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <map>
#include <memory>
#include <string>
#include <tuple>

#include "mog/experiments/verdict_reference.hpp"
#include "mog/io/file_io.hpp"
#include "mog/io/library_json.hpp"
#include "mog/physics/mujoco_simulator.hpp"

namespace {

using namespace mog;

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Run {
  std::vector<experiments::CheckOutcome> outcomes;
  double steps = 0;
  double cpu_s = 0;
  std::vector<double> check_cpu_s;
  std::map<std::size_t, std::vector<double>> cpu_by_objects, steps_by_objects;  // simulated checks only
};

Run run(const experiments::VerdictReference& ref, const std::vector<std::size_t>& subset, const physics::PhysicsOptions& po) {
  Run out;
  std::map<std::tuple<std::size_t, std::size_t, std::vector<std::size_t>>, std::unique_ptr<physics::GraspSimulator>> sims;
  for (const std::size_t i : subset) {
    const experiments::ReferenceCheck& c = ref.checks[i];
    auto& sim = sims[{c.objects, c.scene, c.group}];
    if (!sim) sim = experiments::make_check_simulator(ref, c, po);
    const double t0 = thread_cpu_seconds();
    const physics::SimulationResult r = sim->simulate(c.grasp, c.group);
    const double t = thread_cpu_seconds() - t0;
    out.outcomes.push_back(experiments::check_outcome(r));
    out.steps += static_cast<double>(r.steps);
    out.cpu_s += t;
    if (c.pick != experiments::CheckPick::colliding) {
      out.check_cpu_s.push_back(t);
      out.cpu_by_objects[c.objects].push_back(t);
      out.steps_by_objects[c.objects].push_back(static_cast<double>(r.steps));
    }
  }
  return out;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

bool set_option(physics::PhysicsOptions& o, const std::string& name, double v) {
  const std::map<std::string, double*> fields{{"timestep_s", &o.timestep_s},
                                              {"lift_timestep_s", &o.lift_timestep_s},
                                              {"close_speed_mps", &o.close_speed_mps},
                                              {"rest_speed_mps", &o.rest_speed_mps},
                                              {"rest_window_s", &o.rest_window_s},
                                              {"lift_duration_s", &o.lift_duration_s},
                                              {"hold_duration_s", &o.hold_duration_s},
                                              {"preposition_clearance_m", &o.preposition_clearance_m},
                                              {"line_stop_window_s", &o.line_stop_window_s},
                                              {"line_stop_margin_m", &o.line_stop_margin_m}};
  if (name == "stop_on_escape") {
    o.stop_on_escape = v != 0.0;
    return true;
  }
  if (name == "kinematic_lift") {
    o.kinematic_lift = v != 0.0;
    return true;
  }
  const auto it = fields.find(name);
  if (it == fields.end()) return false;
  *it->second = v;
  return true;
}

void report(const char* label, const experiments::VerdictReference& ref, const std::vector<std::size_t>& subset,
            const Run& r) {
  const experiments::VerdictComparison c = experiments::compare_verdicts(ref, subset, r.outcomes);
  std::printf("%-9s agreement %.4f (%zu/%zu), classes %.4f, held %.4f, success->other %zu, other->success %zu, "
              "largest gap change %.4f mm, steps %.0f, CPU %.2f s, median check CPU %.2f ms\n",
              label, c.agreement(), c.verdict_agree, c.checks,
              static_cast<double>(c.class_agree) / static_cast<double>(std::max<std::size_t>(1, c.checks)),
              static_cast<double>(c.held_agree) / static_cast<double>(std::max<std::size_t>(1, c.checks)),
              c.confusion[0][1] + c.confusion[0][2], c.confusion[1][0] + c.confusion[2][0], 1e3 * c.max_gap_difference_m, r.steps, r.cpu_s,
              1e3 * median(r.check_cpu_s));
  std::printf("  per object count: median check CPU ms / median steps:");
  for (const auto& [n, cpu] : r.cpu_by_objects) {
    std::printf(" %zu: %.2f / %.0f", n, 1e3 * median(cpu), median(r.steps_by_objects.at(n)));
  }
  std::printf("\n");
  // a few changed verdicts, with the reason now given.
  std::size_t shown = 0;
  for (const experiments::VerdictDifference& d : c.differences) {
    if (!d.verdict_differs || shown++ == 3) continue;
    const experiments::ReferenceCheck& k = ref.checks[d.check];
    std::printf("  check %zu (%zu objects, %s): %s -> %s: %s\n", d.check, k.objects,
                std::string(experiments::to_string(k.pick)).c_str(), std::string(physics::to_string(k.recorded.verdict)).c_str(),
                std::string(physics::to_string(d.now.verdict)).c_str(), d.now.reason.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: physics_whatif FILE.jsonl EVERY [name=value ...]\n");
    return 2;
  }
  const std::string file = argv[1];
  const auto every = static_cast<std::size_t>(std::stoul(argv[2]));
  physics::PhysicsOptions variant;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    const std::size_t eq = a.find('=');
    if (eq == std::string::npos || !set_option(variant, a.substr(0, eq), std::stod(a.substr(eq + 1)))) {
      std::fprintf(stderr, "physics_whatif: not an option setting: %s\n", a.c_str());
      return 2;
    }
  }
  const experiments::VerdictReference ref =
      experiments::parse_verdict_reference(io::read_text_file(file), file, io::builtin_library());
  const std::vector<std::size_t> subset = experiments::verdict_subset(ref, every);
  report("default", ref, subset, run(ref, subset, physics::PhysicsOptions{}));
  if (argc > 3) report("variant", ref, subset, run(ref, subset, variant));
  return 0;
}
