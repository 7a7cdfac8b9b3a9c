#pragma once
// The picking cell's overhead RGB-D camera: MuJoCo's own renderer draws the cell's true
// table offscreen and headless (OpenGL in software: no display, no GPU needed), and a
// model of an Astra-like structured-light sensor turns the ideal images into the frames
// such a camera delivers. See docs/perception.md ("The cell's camera").

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "mog/model/camera.hpp"
#include "mog/model/color.hpp"
#include "mog/model/rgbd_frame.hpp"
#include "mog/model/scene.hpp"
#include "mog/physics/picking_cell.hpp"

namespace mog::physics {

/// Where the OpenGL context comes from.
enum class GlBackend : std::uint8_t {
  automatic,  ///< the MOG_GL environment variable (egl, osmesa) when set; else EGL, then OSMesa
  egl,        ///< EGL's surfaceless platform (libEGL, Mesa's software rasteriser without a GPU)
  osmesa,     ///< Mesa's off-screen rendering library (libOSMesa)
};

/// "automatic", "egl", "osmesa".
std::string_view to_string(GlBackend b);
/// The backend of "auto" / "automatic", "egl" or "osmesa"; nullopt otherwise.
std::optional<GlBackend> parse_gl_backend(std::string_view text);

/// The cell's lights: a directional key light and an ambient light (which also lights the
/// key light's shadows). Intensities are fractions of full white, 0..1; a surface facing
/// the key light shows its colour times ambient + key_intensity.
struct Lighting {
  model::Vec3 key_direction{0.25, 0.15, -1.0};  ///< the way the key light shines, table frame (any length)
  double key_intensity = 0.62;   ///< diffuse intensity of the key light
  double ambient = 0.4;          ///< ambient intensity
  double specular = 0.05;        ///< specular intensity of the key light (plastic highlights)
  bool shadows = true;           ///< the key light casts shadows
};

/// The lighting presets: "overhead" (the default: a key light nearly straight down),
/// "window" (a low key light from the side: long shadows), "dim" (a dark room) and "flat"
/// (ambient light only, no shadows).
std::optional<Lighting> lighting_preset(std::string_view name);
/// The preset names, in the order above.
std::span<const std::string_view> lighting_preset_names();

/// An Astra-like structured-light depth sensor's errors, seeded (docs/perception.md).
struct DepthNoise {
  /// Axial noise: a normal error of standard deviation sigma_at_1m_m * (z / 1 m)^2 (m), the
  /// z^2 growth of triangulation with a fixed disparity error (Khoshelham and Oude
  /// Elberink 2012): 1.0 mm at 0.85 m.
  double sigma_at_1m_m = 0.0014;
  /// The projector sits this far along the camera's +x axis (m): surfaces it cannot light
  /// behind a nearer edge (a band on the other side of the edge) have no depth.
  double baseline_m = 0.075;
  /// A depth step larger than this between neighbouring pixels is an edge (m).
  double edge_jump_m = 0.005;
  /// Pixels within edge_band_px of an edge lose their depth with this probability.
  double edge_dropout_probability = 0.5;
  int edge_band_px = 1;
  /// Random holes of missing depth: uniformly 0 to 2 * holes_per_frame of them, each a
  /// disc of radius 1 to max_hole_radius_px pixels.
  double holes_per_frame = 3.0;
  int max_hole_radius_px = 3;
  double min_range_m = 0.4;  ///< nearer than this: no reading
  double max_range_m = 8.0;  ///< farther than this: no reading
};

/// The colour sensor's noise: a normal error per channel (8-bit levels).
struct ColorNoise {
  double sigma_levels = 2.0;
};

/// How the cell and its camera look.
struct CameraRenderOptions {
  Lighting lighting;
  model::Rgb table_color{0xd8, 0xd2, 0xc4};  ///< the table top: light grey laminate
  model::Rgb floor_color{0x4d, 0x4d, 0x4d};
  model::Rgb bin_color{0x5b, 0x6f, 0x86};
  /// The table (its top at z = 0) and the bin beside it, as in the cell.
  CellLayout layout;
  double table_height_m = 0.75;  ///< the floor lies this far below the table top
  double bin_depth_m = 0.10;     ///< the bin's floor lies this far below its rim at z = 0
  /// The sensor's errors; false: ideal images (the depth still in whole depth_scale units).
  bool noise = true;
  DepthNoise depth_noise;
  ColorNoise color_noise;
  GlBackend backend = GlBackend::automatic;
};

/// Why rendering failed.
enum class RenderFailure : std::uint8_t {
  no_gl_context,  ///< no OpenGL context could be made (no EGL and no OSMesa that work)
  gl_error,       ///< MuJoCo's renderer failed in a context (its message says how)
};

/// Rendering failed for want of a working OpenGL, not because of the input.
class RenderError : public std::runtime_error {
 public:
  RenderError(RenderFailure failure, const std::string& message) : std::runtime_error(message), failure_(failure) {}
  [[nodiscard]] RenderFailure failure() const { return failure_; }

 private:
  RenderFailure failure_;
};

/// How the last frame was made.
struct RenderStats {
  bool compiled = false;      ///< the visual model was compiled for it (not reused)
  bool resampled = false;     ///< rendered as an ideal pinhole and resampled to K and D
  int render_width = 0;       ///< size of the ideal image (pixels)
  int render_height = 0;
  double render_s = 0.0;      ///< wall time of MuJoCo's rendering and read-back (s)
  double total_s = 0.0;       ///< wall time of the whole frame (s)
};

/// The cell's camera. Owns its OpenGL context and the compiled visual model of the last
/// table it drew (frames of the same objects, or of some of them, reuse it); no global
/// state of its own. Not copyable; one thread at a time (renderers on other threads have
/// their own contexts).
class CameraRenderer {
 public:
  /// Makes the OpenGL context: throws RenderError(no_gl_context) saying what was tried
  /// when none can be made, InputError for a bad MOG_GL value, std::invalid_argument for
  /// options out of range.
  explicit CameraRenderer(const CameraRenderOptions& options = {});
  ~CameraRenderer();
  CameraRenderer(const CameraRenderer&) = delete;
  CameraRenderer& operator=(const CameraRenderer&) = delete;

  /// The frame `camera` takes of `table` (its objects on the cell's table, table frame):
  /// each object an extruded prism of its footprint and height in its colour. The same
  /// seed gives the same frame. Throws InputError (source "camera") for a camera that
  /// validate_camera refuses or whose distortion is too strong to render, RenderError
  /// when MuJoCo's renderer fails.
  model::RgbdFrame render(const model::Scene& table, const model::CameraModel& camera, std::uint64_t seed);

  [[nodiscard]] const CameraRenderOptions& options() const;
  /// The backend in use (egl or osmesa).
  [[nodiscard]] GlBackend backend() const;
  /// OpenGL's renderer string, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  [[nodiscard]] const std::string& gl_renderer() const;
  /// How the last frame was made.
  [[nodiscard]] const RenderStats& last_stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mog::physics
