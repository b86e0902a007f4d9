// A private off-screen OpenGL context: one per Renderer (and so per thread).
#pragma once

#include <memory>
#include <string>

namespace kecra::render {

class GlContext {
 public:
  virtual ~GlContext() = default;
  // Makes the context current on the calling thread. Throws RenderError on failure.
  virtual void MakeCurrent() = 0;
  // Releases the context from the calling thread.
  virtual void Release() = 0;

  // Creates a context with the backend compiled in. Throws RenderError naming the backend.
  static std::unique_ptr<GlContext> Create();
  // "osmesa" or "egl".
  static std::string BackendName();
};

}  // namespace kecra::render
