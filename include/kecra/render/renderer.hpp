// Off-screen rendering of the scene camera into RGB, metric depth and per-pixel object labels.
// One Renderer per thread: each owns its GL context (OSMesa by default, EGL as a build option).
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "kecra/render/camera.hpp"
#include "kecra/sim/scene.hpp"

namespace kecra::render {

// Values of the label image that are not object indices (object indices are >= 0).
inline constexpr int kLabelBackground = -1;  // floor, sky, anything else
inline constexpr int kLabelTable = -2;
inline constexpr int kLabelRobot = -3;  // arms, grippers, mounts

struct RenderOptions {
  int width = 640;   // px
  int height = 360;  // px
  int msaa_samples = 0;  // multisampling of RGB and depth; labels are always exact
  bool shadows = false;

  // Throws InputError when a size is not positive or exceeds 8192, or samples are outside [0, 16].
  void Validate() const;
};

// Which images a Render call produces.
struct Channels {
  bool rgb = true;
  bool depth = false;
  bool labels = false;
  static Channels All() { return {true, true, true}; }
};

// One rendered frame. Rows run top to bottom (row 0 is the top of the image).
struct Frame {
  cv::Mat rgb;     // CV_8UC3, R-G-B order (not OpenCV's B-G-R)
  cv::Mat depth;   // CV_32FC1, metres along the optical axis; zfar where nothing was hit
  cv::Mat labels;  // CV_32SC1, object index into SceneModel::objects(), or a kLabel* value
  CameraModel camera;
  double sim_time = 0.0;  // s
};

// The name of the GL backend compiled in: "osmesa" or "egl".
std::string GlBackendName();

class Renderer {
 public:
  // Creates a GL context and MuJoCo's rendering resources for `scene`. Throws RenderError with the
  // backend's message when no GL backend can be set up, InputError for bad options.
  static std::unique_ptr<Renderer> Create(const sim::SceneModel& scene, const RenderOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders the scene camera for the given state.
  Frame Render(const sim::SceneState& state, Channels channels = {});
  // The camera model (intrinsics and the camera's current pose) for a state.
  CameraModel Camera(const sim::SceneState& state) const;
  const RenderOptions& options() const { return options_; }

 private:
  struct Impl;
  Renderer(const sim::SceneModel& scene, const RenderOptions& options);
  const sim::SceneModel& scene_;
  RenderOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kecra::render
