#pragma once
// The shape of an extruded convex object and the library of known shapes.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mog/geom/convex_polygon.hpp"
#include "mog/model/color.hpp"

namespace mog::model {

/// An extruded convex polygon. The footprint is in the object frame (origin and axes of
/// the pose that places it); the prism spans z in [0, height_m] above the table.
struct ObjectShape {
  std::string name;              ///< library name; empty for a scene's inline shape
  std::string object_class;      ///< "t1", "t2", "t3" for the paper's set; may be empty
  geom::ConvexPolygon footprint; ///< object frame, metres, counter-clockwise
  double height_m = 0.0;         ///< extrusion height (m), > 0
  std::string color_name;        ///< as written: "blue" or "#336699"; empty for default
  Rgb color = kDefaultObjectColor;
  /// Half-spacing used to line objects up in the paper's protocol (sec. 7.2), m; 0 when
  /// the shape has none.
  double spacing_width_m = 0.0;
};

/// Checks the dimensions of a shape: height in (0, kMaxLength], vertices within
/// kMaxAbsCoordinate, area >= kMinObjectArea, minimum width >= kMinObjectWidth.
/// Throws InputError naming `path` + ".height" / ".vertices" and the value.
void validate_shape(const ObjectShape& shape, const std::string& path);

/// Shapes that no camera can tell apart are one type: the same colour, the same height
/// (to 0.5 mm) and the same footprint (the same vertices, to 0.1 mm, in the object frame).
/// The library's copies (gr_1..gr_4, blp_1..blp_3, ...) are one type each.
bool same_type(const model::ObjectShape& a, const model::ObjectShape& b);

/// Shapes by name, in the order added. Copyable value type.
class ObjectLibrary {
 public:
  /// Adds a shape; throws InputError (at `path`) if the name is empty or taken.
  void add(ObjectShape shape, const std::string& path = {});
  /// The shape of that name, or nullptr.
  [[nodiscard]] const ObjectShape* find(std::string_view name) const;
  [[nodiscard]] std::span<const ObjectShape> shapes() const { return shapes_; }
  [[nodiscard]] std::size_t size() const { return shapes_.size(); }

 private:
  std::vector<ObjectShape> shapes_;
};

}  // namespace mog::model
