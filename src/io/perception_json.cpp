#include "mog/io/perception_json.hpp"

#include "mog/io/scene_json.hpp"

namespace mog::io {

Json table_plane_to_json(const perception::TablePlane& p) {
  Json rows = Json::array();
  for (std::size_t r = 0; r < 4; ++r) {
    rows.push_back({p.table_from_camera[4 * r], p.table_from_camera[4 * r + 1], p.table_from_camera[4 * r + 2],
                    p.table_from_camera[4 * r + 3]});
  }
  Json j = Json::object();
  j["normal"] = {p.normal.x, p.normal.y, p.normal.z};
  j["offset"] = p.offset_m;
  j["tilt"] = p.tilt_rad;
  j["height"] = p.height_m;
  j["inliers"] = p.inliers;
  j["samples"] = p.samples;
  j["rms"] = p.rms_m;
  j["table_from_camera"] = std::move(rows);
  return j;
}

Json perception_to_json(const perception::PerceptionResult& r) {
  const perception::Perception& p = r.perception;
  Json doc = scene_to_json(p.scene);
  Json block = Json::object();
  block["plane"] = table_plane_to_json(p.plane);
  block["unexplained"] = {{"foreground", p.unexplained.foreground},
                          {"unsupported", p.unexplained.unsupported},
                          {"foreground_total", p.unexplained.foreground_total},
                          {"share", p.unexplained.share}};
  Json objects = Json::array();
  for (const perception::ObjectEvidence& e : p.evidence) {
    objects.push_back({{"id", e.id},
                       {"candidates", e.candidates},
                       {"visible_share", e.visible_share},
                       {"support", e.support},
                       {"boundary_rms", e.boundary_rms_m},
                       {"height", e.measured_height_m}});
  }
  block["objects"] = std::move(objects);
  block["missing"] = p.missing;
  block["unexpected"] = p.unexpected;
  block["time_s"] = {{"points", r.timings.points_s},
                     {"grid", r.timings.grid_s},
                     {"identification", r.timings.identification_s},
                     {"refinement", r.timings.refinement_s},
                     {"total", r.timings.total_s}};
  doc["perception"] = std::move(block);
  return doc;
}

}  // namespace mog::io
