#include "mog/io/grasp_json.hpp"

#include <algorithm>

#include "mog/model/input_error.hpp"

namespace mog::io {

Json grasp_to_json(const grasp::Grasp& g) { return Json::array({g.x, g.y, g.theta}); }

Json ids_to_json(const model::Scene& scene, std::span<const std::size_t> indices) {
  Json ids = Json::array();
  for (const std::size_t i : indices) ids.push_back(scene.object(i).id());
  return ids;
}

Json areas_to_json(const model::Scene& scene, std::span<const std::size_t> group, std::span<const double> areas) {
  Json j = Json::object();
  for (std::size_t k = 0; k < group.size(); ++k) j[scene.object(group[k]).id()] = areas[k];
  return j;
}

Json check_to_json(const grasp::GraspEvaluator& ev, const grasp::Grasp& g, const grasp::LandingRisk* landing) {
  std::vector<double> areas(ev.group().size());
  const grasp::ConditionResult r = ev.evaluate(g, areas);
  Json j = Json::object();
  j["grasp"] = grasp_to_json(g);
  j["group"] = ids_to_json(ev.scene(), ev.group());
  j["collision"] = r.collision;
  j["colliding"] = ids_to_json(ev.scene(), ev.colliding_objects(g));
  j["h0"] = r.h0;
  j["h_fmin"] = ev.h_fmin();
  j["diameter_ok"] = r.diameter_ok;
  j["areas"] = areas_to_json(ev.scene(), ev.group(), areas);
  j["total_area"] = r.total_area;
  j["area_ok"] = r.area_ok;
  j["admissible"] = r.reason == grasp::Reason::admissible;
  j["reason"] = std::string(grasp::to_string(r.reason));
  if (landing != nullptr) {
    j["landing_risk"] = landing->risk(g);
    Json objects = Json::object();
    for (const grasp::ObjectLanding& l : landing->by_object(g)) {
      objects[ev.scene().object(l.object).id()] = Json{{"left", l.left}, {"right", l.right}};
    }
    j["landing_objects"] = std::move(objects);
  }
  return j;
}

Json candidate_to_json(const grasp::GraspEvaluator& ev, const grasp::CandidateSet& set, const grasp::Candidate& c) {
  Json j = Json::object();
  j["grasp"] = grasp_to_json(c.grasp);
  j["total_area"] = c.conditions.total_area;
  j["h0"] = c.conditions.h0;
  j["areas"] = areas_to_json(ev.scene(), ev.group(), set.areas(c));
  j["reason"] = std::string(grasp::to_string(c.conditions.reason));
  if (c.predicted_success) j["predicted_success"] = *c.predicted_success;
  if (c.landing_risk) j["landing_risk"] = *c.landing_risk;
  return j;
}

Json candidates_to_json(const grasp::GraspEvaluator& ev, const grasp::CandidateSet& set,
                        const grasp::CandidateOptions& options, double time_s) {
  Json list = Json::array();
  std::size_t admissible = 0;
  for (const grasp::Candidate& c : set.ranked) {
    list.push_back(candidate_to_json(ev, set, c));
    admissible += c.conditions.reason == grasp::Reason::admissible ? 1 : 0;
  }
  for (const grasp::Candidate& c : set.colliding) list.push_back(candidate_to_json(ev, set, c));
  Json j = Json::object();
  j["group"] = ids_to_json(ev.scene(), ev.group());
  j["h_fmin"] = set.h_fmin;
  j["time_s"] = time_s;
  j["scheme"] = std::string(grasp::to_string(options.scheme));
  j["positions"] = set.positions;
  j["orientations"] = options.num_orientations;
  j["object_orientations"] = options.object_orientations;
  j["generated"] = set.generated();
  j["collision_free"] = set.ranked.size();
  j["admissible"] = admissible;
  j["candidates"] = std::move(list);
  return j;
}

std::vector<std::size_t> resolve_group(const model::Scene& scene, std::span<const std::string> ids,
                                       const std::string& flag) {
  std::vector<std::size_t> group;
  if (ids.empty()) {
    for (std::size_t i = 0; i < scene.size(); ++i) group.push_back(i);
    return group;
  }
  for (const std::string& id : ids) {
    const auto i = scene.find(id);
    if (!i) {
      std::string message = "unknown object id \"" + id + "\" (the scene has: ";
      for (std::size_t k = 0; k < scene.size(); ++k) {
        if (k > 0) message += ", ";
        message += scene.object(k).id();
      }
      message += ")";
      throw InputError(flag, {}, message);
    }
    if (std::find(group.begin(), group.end(), *i) != group.end()) {
      throw InputError(flag, {}, "object id \"" + id + "\" is listed twice");
    }
    group.push_back(*i);
  }
  return group;
}

}  // namespace mog::io
