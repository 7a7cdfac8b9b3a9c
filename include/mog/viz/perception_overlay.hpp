#pragma once
// The estimate of `mog perceive` over the frame's colour image, as SVG: the image
// embedded (PNG), each object's projected bottom (black) and top (yellow) outlines and
// its id, and a reference scene's tops (white, dashed) when given.

#include <string>

#include "mog/model/rgbd_frame.hpp"
#include "mog/model/scene.hpp"
#include "mog/perception/perceive.hpp"

namespace mog::viz {

/// The SVG document, one page pixel per image pixel times `scale` (1..8).
std::string perception_overlay_svg(const model::RgbdFrame& frame, const perception::Perception& perception,
                                   const model::Scene* reference = nullptr, int scale = 2);

}  // namespace mog::viz
