// Plans a multi-object push-grasp of every object of a scene file with mog's planner
// (the paper's Alg. 2) and prints the plan as JSON, as `mog plan` does.
//
// usage: plan_grasp SCENE.json

#include <iostream>

#include "mog/io/json_write.hpp"
#include "mog/io/library_json.hpp"
#include "mog/io/plan_json.hpp"
#include "mog/io/scene_json.hpp"
#include "mog/model/input_error.hpp"
#include "mog/plan/grasp_planner.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: plan_grasp SCENE.json\n";
    return 2;
  }
  try {
    const mog::model::Scene scene = mog::io::load_scene(argv[1], mog::io::builtin_library());
    std::vector<std::size_t> group;
    for (std::size_t i = 0; i < scene.size(); ++i) group.push_back(i);
    const mog::plan::PlannerOptions options;  // method gp, the paper's 70 x 7 candidates
    const mog::physics::PhysicsOptions physics;
    const mog::plan::PlanResult plan = mog::plan::plan_grasp(scene, group, options, physics);
    std::cout << mog::io::to_pretty_json(mog::io::plan_to_json(scene, plan, physics.criterion));
    return 0;
  } catch (const mog::InputError& e) {
    std::cerr << "plan_grasp: " << e.what() << '\n';
    return 2;
  }
}
