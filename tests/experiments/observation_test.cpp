// The overlap tolerance of an observation at pose noise sigma accepts at least 99 % of
// noisy observations of the paper's protocol scenes (docs/design.md, "Observations"),
// and resolving them leaves no overlap.

#include <numbers>

#include <gtest/gtest.h>

#include "mog/experiments/protocol.hpp"
#include "mog/geom/polygon_ops.hpp"
#include "mog/io/library_json.hpp"
#include "mog/model/input_error.hpp"
#include "mog/model/observation.hpp"

namespace mog::experiments {
namespace {

struct Acceptance {
  std::size_t observations = 0;
  std::size_t overlapping = 0;
  std::size_t accepted = 0;
};

Acceptance observe_protocol_scenes(const model::PoseSigma& sigma, std::uint64_t seed) {
  const model::ObjectLibrary lib = io::builtin_library();
  const model::ObservationOptions options{.overlap_tolerance_m = model::overlap_tolerance_for(sigma)};
  model::Rng rng(seed);
  Acceptance a;
  for (std::size_t n = 2; n <= 7; ++n) {
    for (const model::Scene& truth : protocol_scenes(n, 10, 10, seed + n, lib)) {
      ++a.observations;
      try {
        const model::ResolvedObservation r =
            model::resolve_observation(model::perturb_objects(truth.objects(), sigma, rng), truth.gripper(), options);
        ++a.accepted;
        a.overlapping += r.overlaps.empty() ? 0u : 1u;
        for (std::size_t i = 0; i < r.scene.size(); ++i) {
          for (std::size_t j = i + 1; j < r.scene.size(); ++j) {
            EXPECT_LE(geom::minimum_translation(r.scene.object(i).footprint().vertices(),
                                                r.scene.object(j).footprint().vertices()).depth_m,
                      options.touch_tolerance_m);
          }
        }
      } catch (const InputError&) {
      }
    }
  }
  return a;
}

TEST(Observation, ToleranceAcceptsNinetyNinePercentOfNoisyProtocolScenes) {
  for (const double s : {1.0, 2.0}) {
    const model::PoseSigma sigma{0.001 * s, s * std::numbers::pi / 180.0};
    const Acceptance a = observe_protocol_scenes(sigma, 99);
    EXPECT_EQ(a.observations, 600u);
    EXPECT_GE(static_cast<double>(a.accepted), 0.99 * static_cast<double>(a.observations)) << s;
    // most observations of these touching rows do overlap: the tolerance is what lets them in.
    EXPECT_GT(static_cast<double>(a.overlapping), 0.5 * static_cast<double>(a.observations)) << s;
  }
}

TEST(Observation, TheStrictLimitRejectsMostNoisyObservations) {
  const Acceptance strict = [] {
    const model::ObjectLibrary lib = io::builtin_library();
    model::Rng rng(99);
    Acceptance a;
    for (const model::Scene& truth : protocol_scenes(7, 5, 10, 7, lib)) {
      ++a.observations;
      try {
        (void)model::Scene::make(model::perturb_objects(truth.objects(), model::kCameraPoseSigma, rng));
        ++a.accepted;
      } catch (const InputError&) {
      }
    }
    return a;
  }();
  EXPECT_LT(static_cast<double>(strict.accepted), 0.5 * static_cast<double>(strict.observations));
}

}  // namespace
}  // namespace mog::experiments
