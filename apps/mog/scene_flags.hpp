#pragma once
// The flags of the scene a command reads: --scene, --group, and how a scene file is
// read as a camera's observation (--overlap-tolerance, --strict, --pose-sigma).

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "mog/model/observation.hpp"
#include "mog/model/scene.hpp"

namespace mog::cli {

/// How a command reads a scene file: as a camera's observation, whose overlaps up to a
/// tolerance are separated (the default), or strictly (--strict: no overlap beyond
/// 1 um). See model/observation.hpp.
struct ObservationFlags {
  std::string overlap_tolerance;  ///< --overlap-tolerance M; empty: from --pose-sigma, or the default
  std::string pose_sigma;         ///< --pose-sigma SXY,STH; empty: exact poses
  bool strict = false;            ///< --strict
};
/// --overlap-tolerance M and --strict.
void add_overlap_flags(CLI::App& cmd, ObservationFlags& flags);
/// --pose-sigma SXY,STH (m, rad): the standard deviation of the observation's position
/// (each of x and y) and yaw error.
void add_pose_sigma_flag(CLI::App& cmd, std::string& text);
/// --overlap-tolerance, --strict and --pose-sigma.
void add_observation_flags(CLI::App& cmd, ObservationFlags& flags);
/// The sigma of a --pose-sigma value; nullopt when empty. Throws InputError naming the flag.
std::optional<model::PoseSigma> pose_sigma_of(const std::string& text);
/// The options the flags ask for: --overlap-tolerance when given, else the tolerance of
/// --pose-sigma when given, else the default (model::ObservationOptions).
model::ObservationOptions observation_options(const ObservationFlags& flags);

/// --scene FILE (optional: the built-in default scene without it).
void add_scene_flag(CLI::App& cmd, std::string& path);
/// --grasp X,Y,THETA (m, m, rad), saying what the command does with it.
CLI::Option* add_grasp_flag(CLI::App& cmd, std::string& text, const std::string& what);
/// --group ID,ID,... (optional: every object without it).
void add_group_flag(CLI::App& cmd, std::string& ids);
/// --group ID,ID,...: the scene indices of those ids, or every object without the flag.
std::vector<std::size_t> group_of(const model::Scene& scene, const std::string& group_flag);

}  // namespace mog::cli
