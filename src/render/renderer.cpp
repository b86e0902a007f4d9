#include "kecra/render/renderer.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "gl_context.hpp"
#include "kecra/core/error.hpp"
#include "kecra/core/stage_clock.hpp"

namespace kecra::render {
namespace {

constexpr int kMaxSceneGeoms = 2000;
constexpr int kMaxSize = 8192;

// Label of every geom of the model: object index, table, robot or background.
std::vector<int> GeomLabels(const sim::SceneModel& scene) {
  const mjModel* m = scene.mj();
  std::vector<int> robot_roots;
  for (sim::ArmSide side : sim::kArmSides) robot_roots.push_back(m->body_rootid[scene.arm(side).base_body]);
  std::vector<int> labels(m->ngeom, kLabelBackground);
  for (int g = 0; g < m->ngeom; ++g) {
    const int body = m->geom_bodyid[g];
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    if (auto object = scene.ObjectOfBody(body)) {
      labels[g] = *object;
    } else if (std::find(robot_roots.begin(), robot_roots.end(), m->body_rootid[body]) != robot_roots.end()) {
      labels[g] = kLabelRobot;
    } else if (name && std::strncmp(name, "table", 5) == 0) {
      labels[g] = kLabelTable;
    }
  }
  return labels;
}

}  // namespace

std::string GlBackendName() { return GlContext::BackendName(); }

void RenderOptions::Validate() const {
  if (width <= 0 || height <= 0 || width > kMaxSize || height > kMaxSize) {
    throw InputError("render resolution " + std::to_string(width) + "x" + std::to_string(height) +
                     " is invalid; width and height must be between 1 and " + std::to_string(kMaxSize));
  }
  if (msaa_samples < 0 || msaa_samples > 16) {
    throw InputError("msaa samples " + std::to_string(msaa_samples) + " is invalid; use 0 to 16");
  }
}

struct Renderer::Impl {
  std::unique_ptr<GlContext> gl;
  mjModel* model = nullptr;  // private copy whose off-screen buffer size matches the options
  mjvScene scene;
  mjvCamera camera;
  mjvOption option;
  mjrContext context;
  // With multisampling, labels come from a second single-sample buffer so that edges never blend.
  std::unique_ptr<mjrContext> label_context;
  mjModel* label_model = nullptr;
  std::vector<int> geom_labels;
  std::vector<unsigned char> rgb_buffer;
  std::vector<float> depth_buffer;

  ~Impl() {
    if (gl) {
      gl->MakeCurrent();
      mjr_freeContext(&context);
      if (label_context) mjr_freeContext(label_context.get());
      gl->Release();
    }
    mjv_freeScene(&scene);
    if (model) mj_deleteModel(model);
    if (label_model) mj_deleteModel(label_model);
  }
};

std::unique_ptr<Renderer> Renderer::Create(const sim::SceneModel& scene, const RenderOptions& options) {
  options.Validate();
  return std::unique_ptr<Renderer>(new Renderer(scene, options));
}

Renderer::Renderer(const sim::SceneModel& scene, const RenderOptions& options)
    : scene_(scene), options_(options), impl_(std::make_unique<Impl>()) {
  Impl& r = *impl_;
  mjv_defaultScene(&r.scene);
  mjr_defaultContext(&r.context);
  mjv_defaultOption(&r.option);
  mjv_defaultCamera(&r.camera);
  r.camera.type = mjCAMERA_FIXED;
  r.camera.fixedcamid = scene.camera();

  r.model = mj_copyModel(nullptr, scene.mj());
  r.model->vis.global.offwidth = options.width;
  r.model->vis.global.offheight = options.height;
  r.model->vis.quality.offsamples = options.msaa_samples;
  r.gl = GlContext::Create();
  r.gl->MakeCurrent();
  mjv_makeScene(r.model, &r.scene, kMaxSceneGeoms);
  mjr_makeContext(r.model, &r.context, mjFONTSCALE_100);
  if (options.msaa_samples > 0) {
    r.label_model = mj_copyModel(nullptr, r.model);
    r.label_model->vis.quality.offsamples = 0;
    r.label_context = std::make_unique<mjrContext>();
    mjr_defaultContext(r.label_context.get());
    mjr_makeContext(r.label_model, r.label_context.get(), mjFONTSCALE_100);
    mjr_setBuffer(mjFB_OFFSCREEN, r.label_context.get());
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &r.context);
  if (r.context.currentBuffer != mjFB_OFFSCREEN || r.context.offWidth < options.width ||
      r.context.offHeight < options.height) {
    throw RenderError("GL off-screen framebuffer of " + std::to_string(options.width) + "x" +
                      std::to_string(options.height) + " is not available with the " +
                      GlContext::BackendName() + " backend");
  }
  r.gl->Release();
  r.geom_labels = GeomLabels(scene);
  r.rgb_buffer.resize(3 * static_cast<std::size_t>(options.width) * options.height);
  r.depth_buffer.resize(static_cast<std::size_t>(options.width) * options.height);
}

Renderer::~Renderer() = default;

CameraModel Renderer::Camera(const sim::SceneState& state) const {
  const mjModel* m = scene_.mj();
  const int cam = scene_.camera();
  CameraModel model = CameraModel::FromFovy(m->cam_fovy[cam], options_.width, options_.height);
  const mjtNum* p = state.mj()->cam_xpos + 3 * cam;
  const mjtNum* x = state.mj()->cam_xmat + 9 * cam;
  Eigen::Matrix3d mj_rotation;
  mj_rotation << x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8];
  // MuJoCo's camera looks along -z with y up; the optical frame looks along +z with y down.
  const Eigen::Matrix3d optical = mj_rotation * Eigen::Vector3d(1, -1, -1).asDiagonal();
  model.world_from_camera = MakeTransform(Vec3(p[0], p[1], p[2]), optical);
  model.znear = m->vis.map.znear * m->stat.extent;
  model.zfar = m->vis.map.zfar * m->stat.extent;
  return model;
}

Frame Renderer::Render(const sim::SceneState& state, Channels channels) {
  const StageTimer timer(Stage::kRendering);
  Impl& r = *impl_;
  const int w = options_.width, h = options_.height;
  const mjrRect viewport{0, 0, w, h};
  // mjv_updateScene takes a non-const mjData but only reads it.
  mjData* data = const_cast<mjData*>(state.mj());

  Frame frame;
  frame.camera = Camera(state);
  frame.sim_time = state.time();
  r.gl->MakeCurrent();
  r.scene.flags[mjRND_SHADOW] = options_.shadows;
  r.scene.flags[mjRND_SKYBOX] = 1;
  r.scene.flags[mjRND_SEGMENT] = 0;
  r.scene.flags[mjRND_IDCOLOR] = 0;

  if (channels.rgb || channels.depth) {
    mjv_updateScene(r.model, data, &r.option, nullptr, &r.camera, mjCAT_ALL, &r.scene);
    mjr_setBuffer(mjFB_OFFSCREEN, &r.context);
    mjr_render(viewport, &r.scene, &r.context);
    mjr_readPixels(channels.rgb ? r.rgb_buffer.data() : nullptr,
                   channels.depth ? r.depth_buffer.data() : nullptr, viewport, &r.context);
    if (channels.rgb) {
      frame.rgb.create(h, w, CV_8UC3);
      for (int row = 0; row < h; ++row) {  // GL rows run bottom-up
        std::memcpy(frame.rgb.ptr(row), r.rgb_buffer.data() + 3 * static_cast<std::size_t>(h - 1 - row) * w, 3 * w);
      }
    }
    if (channels.depth) {
      frame.depth.create(h, w, CV_32FC1);
      const double znear = frame.camera.znear, zfar = frame.camera.zfar;
      for (int row = 0; row < h; ++row) {
        const float* src = r.depth_buffer.data() + static_cast<std::size_t>(h - 1 - row) * w;
        float* dst = frame.depth.ptr<float>(row);
        for (int col = 0; col < w; ++col) {
          // Non-linear depth buffer value z in [0, 1] to metres along the optical axis.
          dst[col] = static_cast<float>(znear / (1.0 - src[col] * (1.0 - znear / zfar)));
        }
      }
    }
  }
  if (channels.labels) {
    // A second pass with segment colours: each scene geom drawn flat in colour segid + 1.
    r.scene.flags[mjRND_SEGMENT] = 1;
    r.scene.flags[mjRND_IDCOLOR] = 1;
    r.scene.flags[mjRND_SHADOW] = 0;
    r.scene.flags[mjRND_SKYBOX] = 0;
    mjv_updateScene(r.model, data, &r.option, nullptr, &r.camera, mjCAT_ALL, &r.scene);
    mjrContext& label_context = r.label_context ? *r.label_context : r.context;
    mjr_setBuffer(mjFB_OFFSCREEN, &label_context);
    mjr_render(viewport, &r.scene, &label_context);
    mjr_readPixels(r.rgb_buffer.data(), nullptr, viewport, &label_context);
    frame.labels.create(h, w, CV_32SC1);
    for (int row = 0; row < h; ++row) {
      const unsigned char* src = r.rgb_buffer.data() + 3 * static_cast<std::size_t>(h - 1 - row) * w;
      int* dst = frame.labels.ptr<int>(row);
      for (int col = 0; col < w; ++col) {
        const int segid = src[3 * col] + (src[3 * col + 1] << 8) + (src[3 * col + 2] << 16) - 1;
        int label = kLabelBackground;
        if (segid >= 0 && segid < r.scene.ngeom) {
          const mjvGeom& g = r.scene.geoms[segid];
          if (g.objtype == mjOBJ_GEOM && g.objid >= 0 && g.objid < static_cast<int>(r.geom_labels.size())) {
            label = r.geom_labels[g.objid];
          }
        }
        dst[col] = label;
      }
    }
  }
  r.gl->Release();
  return frame;
}

}  // namespace kecra::render
