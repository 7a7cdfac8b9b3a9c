#pragma once
// An OpenGL context without a display, for MuJoCo's renderer: EGL's surfaceless platform
// or OSMesa, each loaded at run time (dlopen), so mog links no OpenGL library and runs
// where either is missing. Private to physics.
//
// Why the loading is careful: Debian's libmujoco 2.2.2 links no OpenGL either. The first
// mjr_makeContext of a process loads every GL function once, through the first of
// eglGetProcAddress, OSMesaGetProcAddress and glXGetProcAddressARB that the process's
// global symbols hold (else through the first GL platform library loaded), and keeps them
// for the life of the process (src/render/glad/glad.c and loader.cc of MuJoCo 2.2.2). So
// each library is opened with local symbols, promoted to global ones only once its
// context works, and the process keeps to the backend it first bound MuJoCo to.

#include <memory>
#include <string>

#include "mog/physics/camera_renderer.hpp"

namespace mog::physics::detail {

/// One context. Not copyable; current on at most one thread at a time.
class GlContext {
 public:
  GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;
  virtual ~GlContext() = default;

  /// Makes the context current on the calling thread; throws RenderError(gl_error).
  virtual void make_current() = 0;
  /// Leaves the calling thread without a current context.
  virtual void release() = 0;
  [[nodiscard]] virtual GlBackend backend() const = 0;
  /// GL_RENDERER of the context.
  [[nodiscard]] const std::string& renderer() const { return renderer_; }

 protected:
  std::string renderer_;
};

/// A new context of `requested` (automatic: the MOG_GL environment variable, else the
/// backend this process already bound MuJoCo to, else EGL, then OSMesa). Throws
/// RenderError(no_gl_context) naming what each backend lacked, InputError("MOG_GL") for a
/// value other than egl, osmesa or auto.
std::unique_ptr<GlContext> make_gl_context(GlBackend requested);

/// Makes `context` current for a scope and releases it on the way out.
class CurrentContext {
 public:
  explicit CurrentContext(GlContext& c) : c_(c) { c_.make_current(); }
  ~CurrentContext() { c_.release(); }
  CurrentContext(const CurrentContext&) = delete;
  CurrentContext& operator=(const CurrentContext&) = delete;

 private:
  GlContext& c_;
};

}  // namespace mog::physics::detail
