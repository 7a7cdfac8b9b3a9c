#pragma once
// What every mog command shares: the object library of --library, the output streams,
// reading scene files and printing results.

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "mog/io/json_read.hpp"
#include "mog/model/object_shape.hpp"
#include "mog/model/observation.hpp"
#include "mog/model/scene.hpp"

namespace mog::cli {

struct ObservationFlags;

/// An observed scene and what was done to it.
struct ObservedScene {
  model::ResolvedObservation resolved;
  double overlap_tolerance_m = 0.0;  ///< 1 um with --strict
  /// `result["observation"]` = the adjustments, when any object was moved.
  void report_into(io::Json& result) const;
};

/// What every command shares: the library files given with --library.
struct Context {
  std::vector<std::string> library_files;
  std::ostream* out = nullptr;
  std::ostream* err = nullptr;  ///< progress and notes

  /// The built-in library plus --library files.
  [[nodiscard]] model::ObjectLibrary library() const;
  /// The scene of a --scene value, strictly; the built-in default scene when `path` is empty.
  [[nodiscard]] model::Scene scene(const std::string& path, const model::ObjectLibrary& library) const;
  /// The scene of a --scene value read by the observation flags (scene_flags.hpp). Moved
  /// objects are also noted on `err`, one line each.
  [[nodiscard]] ObservedScene observe(const std::string& path, const model::ObjectLibrary& library,
                                      const ObservationFlags& flags) const;
  /// The same with library().
  [[nodiscard]] ObservedScene observe(const std::string& path, const ObservationFlags& flags) const;
  /// Notes each object the observation's resolution moved on `err`, one line each.
  void note_adjustments(const model::ResolvedObservation& resolved) const;
  /// Writes a result document to `out`, pretty-printed.
  void print(const io::Json& result) const;
};

/// What a command does once its flags are parsed.
using Action = std::function<void()>;

}  // namespace mog::cli
