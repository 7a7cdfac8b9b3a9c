#include "scene_fuzz_body.hpp"

#include <cmath>
#include <cstring>
#include <string_view>
#include <vector>

#include "mog/grasp/candidates.hpp"
#include "mog/io/library_json.hpp"
#include "mog/io/scene_json.hpp"
#include "mog/model/input_error.hpp"

namespace mog::fuzz {

int run_scene_input(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const model::Scene scene = io::parse_scene(text, "fuzz.json", io::builtin_library());
    std::vector<std::size_t> group(scene.size());
    for (std::size_t i = 0; i < group.size(); ++i) group[i] = i;
    const grasp::GraspEvaluator ev(scene, group);
    // grasps at each object and at points drawn from the input bytes.
    std::vector<double> areas(group.size());
    for (const model::SceneObject& o : scene.objects()) {
      for (const double theta : {0.0, 1.0, 2.5}) {
        const grasp::ConditionResult r = ev.evaluate({o.pose().x, o.pose().y, theta}, areas);
        if (!std::isfinite(r.h0) || !std::isfinite(r.total_area) || r.total_area < 0.0) __builtin_trap();
      }
    }
    for (std::size_t k = 0; k + 3 * sizeof(float) <= size && k < std::size_t{192}; k += 3 * sizeof(float)) {
      float v[3];
      std::memcpy(v, data + k, sizeof v);
      if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2])) continue;
      (void)ev.evaluate({std::fmod(double(v[0]), 1.0), std::fmod(double(v[1]), 1.0), std::fmod(double(v[2]), 7.0)}, areas);
      (void)ev.colliding_objects({std::fmod(double(v[0]), 1.0), std::fmod(double(v[1]), 1.0), 0.0});
    }
    grasp::CandidateOptions options;
    options.num_positions = 20;
    options.num_orientations = 3;
    const grasp::CandidateSet set = grasp::generate_candidates(ev, options);
    for (std::size_t i = 1; i < set.ranked.size(); ++i) {
      if (set.ranked[i - 1].conditions.total_area < set.ranked[i].conditions.total_area) __builtin_trap();
    }
    options.scheme = grasp::PositionScheme::random;
    (void)grasp::generate_candidates(ev, options);
    // the normalised scene must itself be valid and normalise to itself.
    const std::string again = io::scene_to_json(scene).dump();
    const model::Scene reparsed = io::parse_scene(again, "normalised.json", io::builtin_library());
    if (io::scene_to_json(reparsed).dump() != again) __builtin_trap();
    return 1;
  } catch (const InputError&) {
    return 0;
  }
}

}  // namespace mog::fuzz
