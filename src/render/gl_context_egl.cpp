// EGL backend: a surfaceless context on a GPU (NVIDIA's EGL device platform) or on Mesa.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <string>

#include "gl_context.hpp"
#include "kecra/core/error.hpp"

namespace kecra::render {
namespace {

std::string EglErrorText(const char* what) {
  char code[16];
  std::snprintf(code, sizeof(code), "0x%04X", static_cast<unsigned>(eglGetError()));
  return std::string("EGL: ") + what + " failed (error " + code + ")";
}

EGLDisplay OpenDisplay() {
#ifdef EGL_PLATFORM_SURFACELESS_MESA
  EGLDisplay display = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr)) return display;
#endif
  EGLDisplay fallback = eglGetDisplay(EGL_DEFAULT_DISPLAY);  // NVIDIA's headless device display
  if (fallback == EGL_NO_DISPLAY || !eglInitialize(fallback, nullptr, nullptr)) {
    throw RenderError(EglErrorText("opening a display (no EGL device; build with the default "
                                   "-DKECRA_GL_BACKEND=osmesa for CPU rendering)"));
  }
  return fallback;
}

class EglContext final : public GlContext {
 public:
  EglContext() : display_(OpenDisplay()) {
    const EGLint config_attribs[] = {EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                                     EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8,
                                     EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE,
                                     EGL_PBUFFER_BIT, EGL_NONE};
    EGLConfig config;
    EGLint count = 0;
    if (!eglChooseConfig(display_, config_attribs, &config, 1, &count) || count < 1) {
      throw RenderError(EglErrorText("choosing a config"));
    }
    if (!eglBindAPI(EGL_OPENGL_API)) throw RenderError(EglErrorText("binding the OpenGL API"));
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, nullptr);
    if (context_ == EGL_NO_CONTEXT) throw RenderError(EglErrorText("creating a context"));
  }
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
  }

  void MakeCurrent() override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      throw RenderError(EglErrorText("making the context current"));
    }
  }
  void Release() override { eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT); }

 private:
  EGLDisplay display_;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> GlContext::Create() { return std::make_unique<EglContext>(); }
std::string GlContext::BackendName() { return "egl"; }

}  // namespace kecra::render
