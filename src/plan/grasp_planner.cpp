#include "mog/plan/grasp_planner.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <exception>
#include <stdexcept>
#include <thread>

#include "mog/grasp/landing_risk.hpp"
#include "mog/model/rng.hpp"
#include "mog/model/timing.hpp"
#include "mog/physics/mujoco_simulator.hpp"

namespace mog::plan {

std::string_view to_string(Method m) {
  switch (m) {
    case Method::gp: return "gp";
    case Method::rand_phys: return "rand-phys";
    case Method::rank_phys: return "rank-phys";
    case Method::rand_fil_phys: return "rand-fil-phys";
  }
  return "unknown";
}

std::optional<Method> parse_method(std::string_view text) {
  for (const auto m : {Method::gp, Method::rand_phys, Method::rank_phys, Method::rand_fil_phys}) {
    if (to_string(m) == text) return m;
  }
  return std::nullopt;
}

bool ranks(Method m) { return m == Method::gp || m == Method::rank_phys; }
bool filters(Method m) { return m == Method::gp || m == Method::rand_fil_phys; }

namespace {

using Clock = std::chrono::steady_clock;

using model::seconds_since;

// simulates the batch, the first in the calling thread and the rest in their own.
std::vector<physics::SimulationResult> simulate_batch(const physics::GraspSimulator& sim,
                                                      std::span<const grasp::Candidate* const> batch,
                                                      std::span<const std::size_t> group) {
  std::vector<physics::SimulationResult> results(batch.size());
  std::vector<std::exception_ptr> errors(batch.size());
  const auto run = [&](std::size_t i) {
    try {
      results[i] = sim.simulate(batch[i]->grasp, group);
    } catch (...) {
      errors[i] = std::current_exception();
    }
  };
  {
    // jthreads join on every way out of this block, exceptions included.
    std::vector<std::jthread> workers;
    workers.reserve(batch.size());
    for (std::size_t i = 1; i < batch.size(); ++i) workers.emplace_back(run, i);
    run(0);
  }
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  return results;
}

// What a filtering method does with a candidate.
enum class Filter : std::uint8_t { pass, conditions, landing };

Filter filter_of(const grasp::Candidate& c, const PlannerOptions& o) {
  if (c.conditions.reason != grasp::Reason::admissible) return Filter::conditions;
  if (o.min_predicted_success > 0.0 && c.predicted_success && *c.predicted_success < o.min_predicted_success) {
    return Filter::conditions;
  }
  if (c.landing_risk && *c.landing_risk > o.max_landing_risk) return Filter::landing;
  return Filter::pass;
}

// stands in where plan_with will simulate nothing.
class NoSimulator final : public physics::GraspSimulator {
 public:
  explicit NoSimulator(const physics::PhysicsOptions& options) : options_(options) {}
  physics::SimulationResult simulate(const grasp::Grasp&, std::span<const std::size_t>, bool) const override {
    throw std::logic_error("plan_grasp: a candidate was simulated without a simulator");
  }
  physics::SimulationResult rest(double) const override {
    throw std::logic_error("plan_grasp: no simulator was built");
  }
  const physics::PhysicsOptions& options() const override { return options_; }

 private:
  physics::PhysicsOptions options_;
};

}  // namespace

PlanResult plan_with(const grasp::GraspEvaluator& ev, const grasp::CandidateSet& set,
                     const physics::GraspSimulator& sim, const PlannerOptions& options, const GraspVerifier* verifier) {
  const auto start = Clock::now();
  PlanResult r;
  r.method = options.method;
  r.ranking = options.ranking;
  r.group.assign(ev.group().begin(), ev.group().end());
  r.h_fmin = set.h_fmin;
  r.generated = set.generated();
  r.collision_free = set.ranked.size();
  for (const grasp::Candidate& c : set.ranked) {
    if (c.conditions.reason == grasp::Reason::admissible && c.landing_risk) {
      r.least_landing_risk = std::min(r.least_landing_risk.value_or(1.0), *c.landing_risk);
    }
  }

  // the method's order over the collision-free candidates.
  std::vector<const grasp::Candidate*> order;
  order.reserve(set.ranked.size());
  if (ranks(options.method)) {
    for (const grasp::Candidate& c : set.ranked) order.push_back(&c);
  } else {
    // a random order independent of the ranking: shuffle the generation order.
    std::vector<const grasp::Candidate*> by_index(set.generated(), nullptr);
    for (const grasp::Candidate& c : set.ranked) by_index[c.index] = &c;
    for (const grasp::Candidate* c : by_index) {
      if (c != nullptr) order.push_back(c);
    }
    model::Rng rng(options.seed);
    rng.shuffle(std::span<const grasp::Candidate*>(order));
  }

  const std::size_t threads = std::max<std::size_t>(1, options.threads);
  const grasp::Candidate* best_unverified = nullptr;  // the success held on most copies so far
  std::size_t best_held = 0, best_rank = 0;
  std::array<std::size_t, 2> best_filtered{};
  physics::SimulationResult best_result;
  // skipped before a candidate: by the conditions (or the predicted filter), and of
  // those for their landing risk.
  using Skipped = std::array<std::size_t, 2>;
  const auto answer = [&](const grasp::Candidate* c, std::size_t rank, Skipped filtered,
                          const physics::SimulationResult& sim_result) {
    r.found = true;
    r.grasp = c->grasp;
    r.predicted_success = c->predicted_success;
    r.landing_risk = c->landing_risk;
    r.rank = rank;
    r.filtered = filtered[0];
    r.landing_filtered = filtered[1];
    r.simulation = sim_result;
    r.timing.planning_s = seconds_since(start);
  };
  std::vector<const grasp::Candidate*> batch;
  std::vector<std::size_t> batch_rank;
  Skipped filtered_before{};
  std::vector<Skipped> filtered_at;  // skipped before each batch member
  for (std::size_t i = 0; i <= order.size(); ++i) {
    if (i < order.size()) {
      const grasp::Candidate* c = order[i];
      const Filter f = filters(options.method) ? filter_of(*c, options) : Filter::pass;
      if (f != Filter::pass) {
        ++filtered_before[0];
        if (f == Filter::landing) ++filtered_before[1];
        continue;
      }
      batch.push_back(c);
      batch_rank.push_back(i);
      filtered_at.push_back(filtered_before);
      if (batch.size() < threads) continue;
    }
    if (batch.empty()) break;
    const std::vector<physics::SimulationResult> results = simulate_batch(sim, batch, ev.group());
    for (std::size_t k = 0; k < results.size(); ++k) {
      ++r.simulated;
      r.timing.simulations_s.push_back(results[k].timing.wall_s);
      if (results[k].verdict == physics::Verdict::inconclusive) ++r.inconclusive;
      if (results[k].verdict != physics::Verdict::success) continue;
      if (verifier == nullptr) {
        answer(batch[k], batch_rank[k], filtered_at[k], results[k]);
        return r;
      }
      // the grasp holds on the observed poses; does it on tables the camera could have seen so?
      const std::size_t held = verifier->held(batch[k]->grasp, ev.group(), threads);
      ++r.verified;
      r.simulated += verifier->copies();
      r.verification_simulations += verifier->copies();
      if (best_unverified == nullptr || held > best_held) {
        best_unverified = batch[k];
        best_held = held;
        best_rank = batch_rank[k];
        best_filtered = filtered_at[k];
        best_result = results[k];
      }
      if (held == verifier->copies() || r.verified >= std::max<std::size_t>(1, options.verify_candidates)) {
        answer(best_unverified, best_rank, best_filtered, best_result);
        r.copies_held = best_held;
        return r;
      }
    }
    batch.clear();
    batch_rank.clear();
    filtered_at.clear();
  }
  if (best_unverified != nullptr) {
    // every success was verified and none held on all copies: the sturdiest one.
    answer(best_unverified, best_rank, best_filtered, best_result);
    r.copies_held = best_held;
    return r;
  }
  r.filtered = filtered_before[0];
  r.landing_filtered = filtered_before[1];
  r.timing.planning_s = seconds_since(start);
  return r;
}

grasp::ConditionSet condition_set(const physics::PhysicsOptions& physics) {
  return physics.criterion == physics::SuccessCriterion::lift_frictional ? grasp::ConditionSet::frictional
                                                                         : grasp::ConditionSet::frictionless;
}

namespace {

// The analytic stage of plan_grasp: `ev`'s candidates with their landing risks (when
// some pose is uncertain) in the options' ranking. Sets `landing` when a pose is uncertain.
grasp::CandidateSet prepared_candidates(const grasp::GraspEvaluator& ev, const model::Scene& scene,
                                        const PlannerOptions& options, std::optional<grasp::LandingRisk>& landing) {
  grasp::CandidateSet set = grasp::generate_candidates(ev, options.candidates);
  // objects without a sigma of their own are off by the scene-wide one.
  const bool uncertain = grasp::has_pose_uncertainty(scene, options.pose_sigma);
  const model::PoseSigma scene_sigma = options.pose_sigma.value_or(model::PoseSigma{});
  if (uncertain) {
    landing.emplace(scene, options.pose_sigma);
    // a filtering method simulates admissible candidates only; the others need every one.
    grasp::set_landing_risks(*landing, set, filters(options.method));
  }
  if (ranks(options.method)) {
    grasp::RankingOptions ranking{options.ranking, options.success_model, std::nullopt};
    if (uncertain) {
      // other copies than the verifier's, so that verification is an independent check.
      ranking.robustness = grasp::RobustnessOptions{scene_sigma, options.robustness_samples, ~options.verify_seed};
      if (filters(options.method)) ranking.max_landing_risk = options.max_landing_risk;
    }
    grasp::rank_candidates(ev, set, ranking);
  }
  return set;
}

}  // namespace

std::optional<double> predict_grasp(const model::Scene& scene, std::vector<std::size_t> group,
                                    const PlannerOptions& options, const physics::PhysicsOptions& physics_options) {
  const grasp::GraspEvaluator ev(scene, std::move(group), condition_set(physics_options));
  std::optional<grasp::LandingRisk> landing;
  const grasp::CandidateSet set = prepared_candidates(ev, scene, options, landing);
  std::optional<double> best;
  for (const grasp::Candidate& c : set.ranked) {
    if (filters(options.method) && filter_of(c, options) != Filter::pass) continue;
    best = std::max(best.value_or(0.0), c.predicted_success.value_or(1.0));
  }
  return best;
}

PlanResult plan_grasp(const model::Scene& scene, std::vector<std::size_t> group, const PlannerOptions& options,
                      const physics::PhysicsOptions& physics_options) {
  const auto start = Clock::now();
  const grasp::GraspEvaluator ev(scene, std::move(group), condition_set(physics_options));
  std::optional<grasp::LandingRisk> landing;
  const grasp::CandidateSet set = prepared_candidates(ev, scene, options, landing);
  const bool uncertain = landing.has_value();
  const model::PoseSigma scene_sigma = options.pose_sigma.value_or(model::PoseSigma{});
  const double candidates_time = seconds_since(start);
  std::vector<geom::Vec2> focus;
  for (const std::size_t i : ev.group()) {
    const auto v = scene.object(i).footprint().vertices();
    focus.insert(focus.end(), v.begin(), v.end());
  }
  // no candidate passes the filters: nothing to simulate, so no simulator to build (the
  // picking system plans many groups that are too wide for the gripper, or whose every
  // grasp would land a jaw on a neighbour).
  const bool nothing_to_simulate =
      set.ranked.empty() || (filters(options.method) && std::none_of(set.ranked.begin(), set.ranked.end(), [&](const grasp::Candidate& c) {
        return filter_of(c, options) == Filter::pass;
      }));
  const auto setup_start = Clock::now();
  const std::unique_ptr<physics::GraspSimulator> sim =
      nothing_to_simulate ? std::make_unique<NoSimulator>(physics_options)
                          : physics::make_mujoco_simulator(scene, physics_options, focus);
  std::unique_ptr<GraspVerifier> verifier;
  if (!nothing_to_simulate && uncertain && options.verify_copies > 0) {
    verifier = make_mujoco_verifier(scene, ev.group(), scene_sigma, options.verify_copies, options.verify_seed,
                                    physics_options);
  }
  const double setup_time = seconds_since(setup_start);
  PlanResult r = plan_with(ev, set, *sim, options, verifier.get());
  // methods that simulate inadmissible candidates may answer with one whose risk is not set.
  if (landing && r.grasp && !r.landing_risk) r.landing_risk = landing->risk(*r.grasp);
  r.timing.candidates_s = candidates_time;
  r.timing.simulator_setup_s = setup_time;
  r.timing.planning_s = seconds_since(start);
  return r;
}

}  // namespace mog::plan
