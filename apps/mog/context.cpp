#include "context.hpp"

#include <cstdio>
#include <ostream>

#include "scene_flags.hpp"
#include "mog/io/json_write.hpp"
#include "mog/io/library_json.hpp"
#include "mog/io/scene_json.hpp"
#include "mog/model/input_error.hpp"
#include "mog/model/limits.hpp"

namespace mog::cli {

model::ObjectLibrary Context::library() const { return io::load_library(library_files); }

model::Scene Context::scene(const std::string& path, const model::ObjectLibrary& lib) const {
  if (path.empty()) return io::parse_scene(io::default_scene_text(), "<default scene>", lib);
  return io::load_scene(path, lib);
}

ObservedScene Context::observe(const std::string& path, const model::ObjectLibrary& lib,
                               const ObservationFlags& flags) const {
  if (flags.strict) {
    if (!flags.overlap_tolerance.empty()) {
      throw InputError("--overlap-tolerance", {}, "cannot be combined with --strict (which allows no overlap)");
    }
    return {model::ResolvedObservation{scene(path, lib), {}, {}, 0.0, 0}, model::kOverlapTolerance};
  }
  const model::ObservationOptions options = observation_options(flags);
  ObservedScene s{path.empty() ? io::parse_observation(io::default_scene_text(), "<default scene>", lib, options)
                               : io::load_observation(path, lib, options),
                  options.overlap_tolerance_m};
  note_adjustments(s.resolved);
  return s;
}

ObservedScene Context::observe(const std::string& path, const ObservationFlags& flags) const {
  return observe(path, library(), flags);
}

void Context::note_adjustments(const model::ResolvedObservation& resolved) const {
  if (err == nullptr) return;
  for (const model::PoseAdjustment& a : resolved.adjustments) {
    char mm[32];
    std::snprintf(mm, sizeof mm, "%.3f mm", 1e3 * a.distance_m);
    *err << "mog: note: moved object \"" << resolved.scene.object(a.index).id() << "\" by " << mm
         << " to separate overlapping objects\n";
  }
}

void ObservedScene::report_into(io::Json& result) const {
  if (!resolved.adjustments.empty()) result["observation"] = io::observation_to_json(resolved, overlap_tolerance_m);
}

void Context::print(const io::Json& result) const {
  *out << io::to_pretty_json(result);
  out->flush();
}

}  // namespace mog::cli
