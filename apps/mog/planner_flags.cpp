#include "planner_flags.hpp"

#include "mog/io/parse_text.hpp"
#include "mog/plan/grasp_planner.hpp"

namespace mog::cli {

void add_candidate_flags(CLI::App& cmd, CandidateFlags& f) {
  cmd.add_option("--positions", f.positions, "N_p: position samples (grid cells or random points)")
      ->check(CLI::Range(std::size_t{1}, grasp::kMaxPositions))
      ->capture_default_str();
  cmd.add_option("--orientations", f.orientations, "N_theta: orientations evenly over [0, pi)")
      ->check(CLI::Range(std::size_t{1}, grasp::kMaxOrientations))
      ->capture_default_str();
  cmd.add_flag("--object-orientations", f.object_orientations,
               "also close along each object's narrowest direction and along the group's line (beyond the paper; "
               "multi+push always does)");
  cmd.add_option("--scheme", f.scheme, "position samples: grid (the paper's) or random")
      ->check(CLI::IsMember({"grid", "random"}))
      ->capture_default_str();
  cmd.add_option("--seed", f.seed, "seed of every random choice (a non-negative integer)")->capture_default_str();
}

grasp::CandidateOptions candidate_options(const CandidateFlags& f) {
  grasp::CandidateOptions o;
  o.scheme = f.scheme == "random" ? grasp::PositionScheme::random : grasp::PositionScheme::grid;
  o.num_positions = f.positions;
  o.num_orientations = f.orientations;
  o.object_orientations = f.object_orientations;
  o.seed = io::parse_uint(f.seed, "--seed");
  return o;
}

void add_ranking_flag(CLI::App& cmd, grasp::Ranking& ranking, const std::string& what) {
  cmd.add_option_function<std::string>(
         "--ranking", [&ranking](const std::string& v) { ranking = *grasp::parse_ranking(v); },
         "the order candidates are simulated in: " + what)
      ->check(CLI::IsMember({"area", "predicted"}))
      ->default_str(std::string(grasp::to_string(ranking)));
}

void add_landing_risk_flag(CLI::App& cmd, double& limit) {
  cmd.add_option("--landing-risk", limit,
                 "when poses are uncertain (--pose-sigma, or objects' own pose sigmas), skip candidates whose open "
                 "jaws land on an object with a larger probability (1: none skipped)")
      ->check(CLI::Range(0.0, 1.0))
      ->type_name("P")
      ->capture_default_str();
}

}  // namespace mog::cli
