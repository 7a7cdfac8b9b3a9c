#include "physics_flags.hpp"

#include <optional>
#include <string>

namespace mog::cli {

void add_physics_flags(CLI::App& cmd, physics::PhysicsOptions& physics, PhysicsChoice* chosen) {
  // declared first, so CLI11 applies the preset before the flags that override it.
  cmd.add_option_function<std::string>(
         "--physics", [&physics](const std::string& v) { physics = *physics::physics_preset(v); },
         "physics settings: mog (mog's model, docs/physics.md) or reference (the paper's released "
         "script: 2 kg objects, 1 ms Euler steps, 3 s of closing, the gap criterion); the other physics "
         "flags override the preset")
      ->type_name("PRESET")
      ->check(CLI::Validator(
          [](const std::string& v) {
            return physics::physics_preset(v) ? std::string() : "must be mog or reference, got \"" + v + "\"";
          },
          "mog|reference"))
      ->default_str("mog");  // PhysicsOptions{}
  cmd.add_option_function<std::string>(
         "--friction-model",
         [&physics, chosen](const std::string& v) {
           const physics::FrictionModel m = *physics::parse_friction_model(v);
           physics = physics::with_friction_model(physics, m);
           if (chosen != nullptr) chosen->friction_model = m;
         },
         std::string("friction between objects in the planner's world: frictionless (the paper's) or frictional (an "
                     "estimate of 0.2 while closing and lifting, criterion lift-frictional: groups that friction holds "
                     "before they line up; docs/design.md)") +
             (chosen != nullptr ? " (default: frictional for multi+push, frictionless otherwise)" : ""))
      ->check(CLI::IsMember({"frictionless", "frictional"}));
  if (chosen == nullptr) cmd.get_option("--friction-model")->default_str("frictionless");
  cmd.add_option_function<std::string>(
         "--criterion",
         [&physics, chosen](const std::string& v) {
           physics.criterion = *physics::parse_criterion(v);
           if (chosen != nullptr) chosen->criterion = true;
         },
         "what a successful simulated grasp is: lift (close near-frictionless, then lift every group "
         "object), gap (the paper's released code), lift-frictionless, lift-frictional (close and lift with "
         "friction, no line required) (default: the preset's, lift for mog, gap for reference)")
      ->check(CLI::IsMember({"lift", "gap", "lift-frictionless", "lift-frictional"}));
  cmd.add_option_function<std::string>(
         "--object-model", [&physics](const std::string& v) { physics.hollow_objects = v == "hollow"; },
         "objects as solid prisms or hollow frames of 1 mm walls (the released script's model) "
         "(default: the preset's)")
      ->check(CLI::IsMember({"solid", "hollow"}));
}

}  // namespace mog::cli
