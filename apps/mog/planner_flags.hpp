#pragma once
// The flags of how candidates are generated and ordered: the candidate grid, --ranking
// and --landing-risk (candidates, render, plan, and the picking runs' planner).

#include <string>

#include <CLI/CLI.hpp>

#include "mog/grasp/candidates.hpp"
#include "mog/grasp/ranking.hpp"

namespace mog::cli {

/// Flags of candidate generation, shared by candidates, render and plan.
/// --positions etc.; the defaults are grasp::CandidateOptions'.
struct CandidateFlags {
  std::size_t positions = grasp::CandidateOptions{}.num_positions;
  std::size_t orientations = grasp::CandidateOptions{}.num_orientations;
  std::string seed = "0";
  std::string scheme = "grid";
  bool object_orientations = false;
};
/// --positions, --orientations, --object-orientations, --scheme, --seed.
void add_candidate_flags(CLI::App& cmd, CandidateFlags& flags);
/// The options of the flags; throws InputError for a bad --seed.
grasp::CandidateOptions candidate_options(const CandidateFlags& flags);

/// --ranking area|predicted into `ranking` (which holds the default); `what` is the help.
void add_ranking_flag(CLI::App& cmd, grasp::Ranking& ranking, const std::string& what);
/// --landing-risk P: the planner's landing limit (plan::PlannerOptions::max_landing_risk).
void add_landing_risk_flag(CLI::App& cmd, double& limit);

}  // namespace mog::cli
