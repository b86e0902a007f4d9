// OSMesa backend: software rendering (llvmpipe), no display or GPU needed.
#include <GL/osmesa.h>

#include <vector>

#include "gl_context.hpp"
#include "kecra/core/error.hpp"

namespace kecra::render {
namespace {

// MuJoCo renders into its own framebuffer object; OSMesa only needs a small default buffer.
constexpr int kBufferSize = 16;

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() : buffer_(kBufferSize * kBufferSize * 4) {
    context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
    if (!context_) {
      throw RenderError(
          "OSMesa could not create a GL context; install libosmesa6 (scripts/setup.sh) or build "
          "with -DKECRA_GL_BACKEND=egl");
    }
  }
  ~OsMesaContext() override { OSMesaDestroyContext(context_); }

  void MakeCurrent() override {
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kBufferSize, kBufferSize)) {
      throw RenderError("OSMesaMakeCurrent failed");
    }
  }
  void Release() override {}  // OSMesa contexts are rebound by the next MakeCurrent

 private:
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<GlContext> GlContext::Create() { return std::make_unique<OsMesaContext>(); }
std::string GlContext::BackendName() { return "osmesa"; }

}  // namespace kecra::render
