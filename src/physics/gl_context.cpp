#include "gl_context.hpp"

#include <dlfcn.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>

#include <array>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <vector>

#include "mog/model/input_error.hpp"

namespace mog::physics::detail {

namespace {

// MuJoCo's GL loader is process-wide (see the header): which backend it is bound to, and
// a lock for making contexts. The only process-wide state of the camera.
struct LoaderBinding {
  std::mutex mutex;
  GlBackend bound = GlBackend::automatic;  // automatic: not bound yet
};
LoaderBinding& loader_binding() {
  static LoaderBinding b;
  return b;
}

template <typename F>
F symbol(void* library, const char* name) {
  return reinterpret_cast<F>(dlsym(library, name));
}

std::string dl_error() {
  // NOLINTNEXTLINE(concurrency-mt-unsafe): called with the loader's mutex held (loader_binding)
  const char* e = dlerror();
  return e != nullptr ? e : "unknown error";
}

using GetStringFn = const GLubyte* (*)(GLenum);

std::string renderer_of(GetStringFn get_string) {
  if (get_string == nullptr) return "unknown";
  const GLubyte* r = get_string(GL_RENDERER);
  return r != nullptr ? reinterpret_cast<const char*>(r) : "unknown";
}

// Promotes an opened library's symbols to the process's global ones, where MuJoCo's
// loader looks first.
bool promote(const char* soname) { return dlopen(soname, RTLD_NOW | RTLD_GLOBAL | RTLD_NOLOAD) != nullptr; }

//------------------------------------------------------------------------------------------
// EGL, surfaceless platform

constexpr const char* kEglLibrary = "libEGL.so.1";

struct EglApi {
  PFNEGLGETPROCADDRESSPROC get_proc_address = nullptr;
  PFNEGLQUERYSTRINGPROC query_string = nullptr;
  PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display = nullptr;
  PFNEGLINITIALIZEPROC initialize = nullptr;
  PFNEGLCHOOSECONFIGPROC choose_config = nullptr;
  PFNEGLBINDAPIPROC bind_api = nullptr;
  PFNEGLCREATECONTEXTPROC create_context = nullptr;
  PFNEGLDESTROYCONTEXTPROC destroy_context = nullptr;
  PFNEGLMAKECURRENTPROC make_current = nullptr;
  PFNEGLGETERRORPROC get_error = nullptr;
};

std::string egl_error(const EglApi& api) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "EGL error 0x%04x", static_cast<unsigned>(api.get_error()));
  return buf;
}

class EglContext final : public GlContext {
 public:
  EglContext(const EglApi& api, EGLDisplay display, EGLContext context) : api_(api), display_(display), context_(context) {
    make_current();
    renderer_ = renderer_of(reinterpret_cast<GetStringFn>(api_.get_proc_address("glGetString")));
    release();
  }
  // the display stays initialised: other contexts of the process may share it, and EGL
  // terminates a display for all of them at once.
  ~EglContext() override { api_.destroy_context(display_, context_); }
  void make_current() override {
    // the current context is per client API and thread.
    api_.bind_api(EGL_OPENGL_API);
    if (api_.make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) != EGL_TRUE) {
      throw RenderError(RenderFailure::gl_error, "eglMakeCurrent failed: " + egl_error(api_));
    }
  }
  void release() override {
    api_.bind_api(EGL_OPENGL_API);
    api_.make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  [[nodiscard]] GlBackend backend() const override { return GlBackend::egl; }

 private:
  EglApi api_;
  EGLDisplay display_;
  EGLContext context_;
};

// a context, or null with `why` set. The library stays loaded once a context works
// (MuJoCo keeps pointers into it).
std::unique_ptr<GlContext> try_egl(std::string& why) {
  void* lib = dlopen(kEglLibrary, RTLD_NOW | RTLD_LOCAL);
  if (lib == nullptr) {
    why = "cannot load " + std::string(kEglLibrary) + " (" + dl_error() + ")";
    return nullptr;
  }
  const auto fail = [&](std::string reason) -> std::unique_ptr<GlContext> {
    why = std::move(reason);
    dlclose(lib);
    return nullptr;
  };
  EglApi api;
  api.get_proc_address = symbol<PFNEGLGETPROCADDRESSPROC>(lib, "eglGetProcAddress");
  api.query_string = symbol<PFNEGLQUERYSTRINGPROC>(lib, "eglQueryString");
  api.initialize = symbol<PFNEGLINITIALIZEPROC>(lib, "eglInitialize");
  api.choose_config = symbol<PFNEGLCHOOSECONFIGPROC>(lib, "eglChooseConfig");
  api.bind_api = symbol<PFNEGLBINDAPIPROC>(lib, "eglBindAPI");
  api.create_context = symbol<PFNEGLCREATECONTEXTPROC>(lib, "eglCreateContext");
  api.destroy_context = symbol<PFNEGLDESTROYCONTEXTPROC>(lib, "eglDestroyContext");
  api.make_current = symbol<PFNEGLMAKECURRENTPROC>(lib, "eglMakeCurrent");
  api.get_error = symbol<PFNEGLGETERRORPROC>(lib, "eglGetError");
  if (api.get_proc_address == nullptr || api.query_string == nullptr || api.initialize == nullptr ||
      api.choose_config == nullptr || api.bind_api == nullptr || api.create_context == nullptr ||
      api.destroy_context == nullptr || api.make_current == nullptr || api.get_error == nullptr) {
    return fail(std::string(kEglLibrary) + " lacks EGL 1.4's functions");
  }
  const char* client = api.query_string(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (client == nullptr || std::strstr(client, "EGL_MESA_platform_surfaceless") == nullptr) {
    return fail("no surfaceless platform (EGL_MESA_platform_surfaceless: Mesa's libegl-mesa0 is needed)");
  }
  api.get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(api.get_proc_address("eglGetPlatformDisplayEXT"));
  if (api.get_platform_display == nullptr) return fail("no eglGetPlatformDisplayEXT");
  EGLDisplay display = api.get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY) return fail("no surfaceless display (" + egl_error(api) + ")");
  EGLint major = 0;
  EGLint minor = 0;
  if (api.initialize(display, &major, &minor) != EGL_TRUE) {
    return fail("cannot initialise the surfaceless display (" + egl_error(api) +
                "; Mesa's software rasteriser comes with libgl1-mesa-dri)");
  }
  // no window or pixel buffer is ever made: MuJoCo draws into its own framebuffer object.
  const std::array<std::array<EGLint, 5>, 2> wanted{{{EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE},
                                                     {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE, EGL_NONE, EGL_NONE}}};
  EGLConfig config = nullptr;
  EGLint count = 0;
  for (const auto& attributes : wanted) {
    if (api.choose_config(display, attributes.data(), &config, 1, &count) == EGL_TRUE && count > 0) break;
  }
  if (count < 1) return fail("no desktop OpenGL configuration on the surfaceless display");
  if (api.bind_api(EGL_OPENGL_API) != EGL_TRUE) return fail("no desktop OpenGL API (" + egl_error(api) + ")");
  // no attributes: a compatibility context, which MuJoCo 2.2's fixed-function renderer needs.
  EGLContext context = api.create_context(display, config, EGL_NO_CONTEXT, nullptr);
  if (context == EGL_NO_CONTEXT) return fail("cannot create an OpenGL context (" + egl_error(api) + ")");
  if (api.make_current(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) != EGL_TRUE) {
    api.destroy_context(display, context);
    return fail("cannot make a context current without a surface (" + egl_error(api) + ")");
  }
  api.make_current(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (!promote(kEglLibrary)) {
    api.destroy_context(display, context);
    return fail("cannot make " + std::string(kEglLibrary) + "'s symbols global (" + dl_error() + ")");
  }
  return std::make_unique<EglContext>(api, display, context);
}

//------------------------------------------------------------------------------------------
// OSMesa

constexpr std::array<const char*, 2> kOsmesaLibraries{"libOSMesa.so.8", "libOSMesa.so.6"};

using CreateAttribsFn = OSMesaContext (*)(const int*, OSMesaContext);
using CreateExtFn = OSMesaContext (*)(GLenum, GLint, GLint, GLint, OSMesaContext);
using DestroyFn = void (*)(OSMesaContext);
using MakeCurrentFn = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
using GetProcFn = OSMESAproc (*)(const char*);

// OSMesa draws into a buffer of the caller's; MuJoCo draws into its own framebuffer
// object, so a small one does.
constexpr int kOsmesaBufferSide = 16;
constexpr std::size_t kOsmesaBufferBytes =
    std::size_t{4} * static_cast<std::size_t>(kOsmesaBufferSide) * static_cast<std::size_t>(kOsmesaBufferSide);  // RGBA

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext(MakeCurrentFn make, DestroyFn destroy, GetProcFn get_proc, OSMesaContext context)
      : make_(make), destroy_(destroy), context_(context), buffer_(kOsmesaBufferBytes) {
    make_current();
    renderer_ = renderer_of(reinterpret_cast<GetStringFn>(get_proc("glGetString")));
    release();
  }
  ~OsmesaContext() override { destroy_(context_); }
  void make_current() override {
    if (make_(context_, buffer_.data(), GL_UNSIGNED_BYTE, kOsmesaBufferSide, kOsmesaBufferSide) != GL_TRUE) {
      throw RenderError(RenderFailure::gl_error, "OSMesaMakeCurrent failed");
    }
  }
  void release() override { make_(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0); }
  [[nodiscard]] GlBackend backend() const override { return GlBackend::osmesa; }

 private:
  MakeCurrentFn make_;
  DestroyFn destroy_;
  OSMesaContext context_;
  std::vector<unsigned char> buffer_;
};

std::unique_ptr<GlContext> try_osmesa(std::string& why) {
  // MuJoCo's loader would take EGL's functions, which cannot drive an OSMesa context.
  if (dlsym(RTLD_DEFAULT, "eglGetProcAddress") != nullptr) {
    why = "this process has EGL's symbols loaded globally, so MuJoCo would load EGL's functions, not OSMesa's";
    return nullptr;
  }
  void* lib = nullptr;
  const char* name = nullptr;
  for (const char* candidate : kOsmesaLibraries) {
    lib = dlopen(candidate, RTLD_NOW | RTLD_LOCAL);
    if (lib != nullptr) {
      name = candidate;
      break;
    }
  }
  if (lib == nullptr) {
    why = "cannot load " + std::string(kOsmesaLibraries[0]) + " or " + kOsmesaLibraries[1] + " (" + dl_error() +
          "; they come with libosmesa6)";
    return nullptr;
  }
  const auto fail = [&](std::string reason) -> std::unique_ptr<GlContext> {
    why = std::move(reason);
    dlclose(lib);
    return nullptr;
  };
  const auto create_attribs = symbol<CreateAttribsFn>(lib, "OSMesaCreateContextAttribs");
  const auto create_ext = symbol<CreateExtFn>(lib, "OSMesaCreateContextExt");
  const auto destroy = symbol<DestroyFn>(lib, "OSMesaDestroyContext");
  const auto make = symbol<MakeCurrentFn>(lib, "OSMesaMakeCurrent");
  const auto get_proc = symbol<GetProcFn>(lib, "OSMesaGetProcAddress");
  if ((create_attribs == nullptr && create_ext == nullptr) || destroy == nullptr || make == nullptr || get_proc == nullptr) {
    return fail(std::string(name) + " lacks OSMesa's functions");
  }
  OSMesaContext context = nullptr;
  if (create_attribs != nullptr) {
    // a compatibility profile: MuJoCo 2.2's renderer uses fixed-function OpenGL.
    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                              OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
    context = create_attribs(attributes, nullptr);
  }
  if (context == nullptr && create_ext != nullptr) context = create_ext(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (context == nullptr) return fail("cannot create an OSMesa context");
  std::vector<unsigned char> probe(kOsmesaBufferBytes);
  if (make(context, probe.data(), GL_UNSIGNED_BYTE, kOsmesaBufferSide, kOsmesaBufferSide) != GL_TRUE) {
    destroy(context);
    return fail("cannot make an OSMesa context current");
  }
  make(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  if (!promote(name)) {
    destroy(context);
    return fail("cannot make " + std::string(name) + "'s symbols global (" + dl_error() + ")");
  }
  return std::make_unique<OsmesaContext>(make, destroy, get_proc, context);
}

std::string backend_label(GlBackend b) { return b == GlBackend::egl ? "EGL" : "OSMesa"; }

}  // namespace

std::unique_ptr<GlContext> make_gl_context(GlBackend requested) {
  LoaderBinding& binding = loader_binding();
  const std::lock_guard<std::mutex> lock(binding.mutex);
  if (requested == GlBackend::automatic) {
    // NOLINTNEXTLINE(concurrency-mt-unsafe): mog never sets the environment, and the loader's mutex is held
    if (const char* env = std::getenv("MOG_GL"); env != nullptr && env[0] != '\0') {
      const std::optional<GlBackend> b = parse_gl_backend(env);
      if (!b) throw InputError("MOG_GL", {}, "must be egl, osmesa or auto, got \"" + std::string(env) + "\"");
      requested = *b;
    }
  }
  if (binding.bound != GlBackend::automatic) {
    if (requested == GlBackend::automatic) requested = binding.bound;
    if (requested != binding.bound) {
      throw RenderError(RenderFailure::no_gl_context,
                        "no " + backend_label(requested) + " context for the camera: MuJoCo's renderer in this process is bound to " +
                            backend_label(binding.bound) + ", which made the first context (one backend per process)");
    }
  }
  std::vector<GlBackend> order;
  if (requested == GlBackend::automatic) {
    order = {GlBackend::egl, GlBackend::osmesa};
  } else {
    order = {requested};
  }
  std::string reasons;
  for (const GlBackend b : order) {
    std::string why;
    std::unique_ptr<GlContext> c = b == GlBackend::egl ? try_egl(why) : try_osmesa(why);
    if (c) {
      binding.bound = b;
      return c;
    }
    reasons += (reasons.empty() ? "" : "; ") + backend_label(b) + ": " + why;
  }
  throw RenderError(RenderFailure::no_gl_context,
                    "no OpenGL context for the camera (" + reasons +
                        "); the packages libegl1, libegl-mesa0 and libgl1-mesa-dri (EGL) or libosmesa6 (OSMesa) provide one");
}

}  // namespace mog::physics::detail
