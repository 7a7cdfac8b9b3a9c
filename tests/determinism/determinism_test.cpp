// The same inputs and seed give byte-identical results (timings aside), in every run and
// with any thread count: hashes of a ranked candidate list and of plans, compared with
// committed values (tests/data/determinism.json). After an intended change of results,
// run with MOG_PRINT_HASHES=1 and commit the printed values.

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "mog/io/timing_json.hpp"
#include "mog/io/grasp_json.hpp"
#include "mog/io/json_read.hpp"
#include "mog/io/library_json.hpp"
#include "mog/io/plan_json.hpp"
#include "mog/io/scene_json.hpp"
#include "mog/io/file_io.hpp"

namespace mog {
namespace {

std::string fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (const char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  std::ostringstream os;
  os << std::hex << h;
  return os.str();
}

model::Scene scene(const char* name) {
  return io::load_scene(std::string(MOG_SOURCE_DIR) + "/data/scenes/" + name, io::builtin_library());
}

std::string candidates_text(const model::Scene& s, grasp::CandidateOptions o) {
  std::vector<std::size_t> group(s.size());
  for (std::size_t i = 0; i < group.size(); ++i) group[i] = i;
  const grasp::GraspEvaluator ev(s, group);
  const grasp::CandidateSet set = grasp::generate_candidates(ev, o);
  io::Json list = io::Json::array();
  for (const auto& c : set.ranked) list.push_back(io::candidate_to_json(ev, set, c));
  for (const auto& c : set.colliding) list.push_back(io::candidate_to_json(ev, set, c));
  return list.dump();
}

std::string plan_text(const model::Scene& s, plan::Method m, std::size_t threads,
                      grasp::Ranking ranking = grasp::Ranking::area) {
  std::vector<std::size_t> group(s.size());
  for (std::size_t i = 0; i < group.size(); ++i) group[i] = i;
  plan::PlannerOptions o;
  o.method = m;
  o.seed = 7;
  o.threads = threads;
  o.ranking = ranking;
  return io::without_timing(io::plan_to_json(s, plan::plan_grasp(s, group, o), physics::SuccessCriterion::lift)).dump();
}

class Determinism : public ::testing::Test {
 protected:
  void SetUp() override {
    golden_ = io::parse_json(io::read_text_file(std::string(MOG_TEST_DATA_DIR) + "/determinism.json"), "determinism.json");
  }
  void expect(const char* key, const std::string& text) {
    const std::string h = fnv1a(text);
    if (std::getenv("MOG_PRINT_HASHES") != nullptr) std::cout << "\"" << key << "\": \"" << h << "\",\n";
    ASSERT_TRUE(golden_.contains(key)) << key;
    EXPECT_EQ(golden_[key].get<std::string>(), h) << key << ": results changed (or differ on this platform)";
  }
  io::Json golden_;
};

TEST_F(Determinism, RankedCandidatesMatchTheCommittedHash) {
  const model::Scene s = scene("default.json");
  const std::string grid = candidates_text(s, {});
  EXPECT_EQ(grid, candidates_text(s, {}));
  expect("candidates_default_grid", grid);
  grasp::CandidateOptions random;
  random.scheme = grasp::PositionScheme::random;
  random.seed = 11;
  expect("candidates_default_random_seed11", candidates_text(s, random));
  expect("candidates_seven_thin_grid", candidates_text(scene("seven_thin.json"), {}));
}

TEST_F(Determinism, PlansMatchTheCommittedHashWithAnyThreadCount) {
  const model::Scene s = scene("default.json");
  const std::string one = plan_text(s, plan::Method::gp, 1);
  EXPECT_EQ(one, plan_text(s, plan::Method::gp, 1));
  EXPECT_EQ(one, plan_text(s, plan::Method::gp, 2));
  EXPECT_EQ(one, plan_text(s, plan::Method::gp, 4));
  expect("plan_default_gp", one);
  const std::string rand = plan_text(s, plan::Method::rand_phys, 1);
  EXPECT_EQ(rand, plan_text(s, plan::Method::rand_phys, 2));
  expect("plan_default_rand_phys_seed7", rand);
  expect("plan_three_in_a_row_gp", plan_text(scene("three_in_a_row.json"), plan::Method::gp, 1));
}

TEST_F(Determinism, PredictedRankingPlansMatchTheCommittedHash) {
  const model::Scene s = scene("default.json");
  const std::string one = plan_text(s, plan::Method::gp, 1, grasp::Ranking::predicted);
  EXPECT_EQ(one, plan_text(s, plan::Method::gp, 3, grasp::Ranking::predicted));
  expect("plan_default_gp_predicted", one);
  expect("plan_seven_thin_gp_predicted", plan_text(scene("seven_thin.json"), plan::Method::gp, 1, grasp::Ranking::predicted));
}

}  // namespace
}  // namespace mog
