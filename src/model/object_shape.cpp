#include "mog/model/object_shape.hpp"

#include <cmath>
#include <sstream>

#include "mog/geom/antipodal.hpp"
#include "mog/model/input_error.hpp"
#include "mog/model/limits.hpp"

namespace mog::model {

namespace {

std::string num(double v) { return format_number(v); }

}  // namespace

void validate_shape(const ObjectShape& shape, const std::string& path) {
  if (!std::isfinite(shape.height_m) || !(shape.height_m > 0.0) || shape.height_m > kMaxLength) {
    throw InputError({}, path + ".height",
                     "must be a positive length of at most " + num(kMaxLength) + " m, got " +
                         num(shape.height_m));
  }
  const auto v = shape.footprint.vertices();
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (std::abs(v[i].x) > kMaxAbsCoordinate || std::abs(v[i].y) > kMaxAbsCoordinate) {
      throw InputError({}, path + ".vertices",
                       "vertex (" + num(v[i].x) + ", " + num(v[i].y) + ") is farther than " +
                           num(kMaxAbsCoordinate) + " m from the object origin");
    }
  }
  if (shape.footprint.area() < kMinObjectArea) {
    throw InputError({}, path + ".vertices",
                     "footprint area " + num(shape.footprint.area()) + " m^2 is below the minimum " +
                         num(kMinObjectArea) + " m^2 (1 mm^2); are the vertices in metres?");
  }
  const double w = geom::min_final_diameter(shape.footprint);
  if (w < kMinObjectWidth) {
    throw InputError({}, path + ".vertices",
                     "footprint is a sliver: minimum width " + num(w) + " m is below " +
                         num(kMinObjectWidth) + " m");
  }
}

void ObjectLibrary::add(ObjectShape shape, const std::string& path) {
  if (shape.name.empty()) throw InputError({}, path + ".name", "a library shape needs a non-empty name");
  if (find(shape.name) != nullptr) {
    throw InputError({}, path + ".name", "shape \"" + shape.name + "\" is defined twice");
  }
  shapes_.push_back(std::move(shape));
}

const ObjectShape* ObjectLibrary::find(std::string_view name) const {
  for (const ObjectShape& s : shapes_) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

namespace {
constexpr double kTypeVertexTolerance = 1e-4;  // m
constexpr double kTypeHeightTolerance = 5e-4;  // m
}  // namespace

bool same_type(const model::ObjectShape& a, const model::ObjectShape& b) {
  if (!(a.color == b.color) || std::abs(a.height_m - b.height_m) > kTypeHeightTolerance) return false;
  const auto va = a.footprint.vertices();
  const auto vb = b.footprint.vertices();
  if (va.size() != vb.size()) return false;
  // the same ring, possibly starting at another vertex
  for (std::size_t shift = 0; shift < vb.size(); ++shift) {
    bool all = true;
    for (std::size_t i = 0; i < va.size() && all; ++i) {
      all = geom::norm(va[i] - vb[(i + shift) % vb.size()]) <= kTypeVertexTolerance;
    }
    if (all) return true;
  }
  return false;
}

}  // namespace mog::model
