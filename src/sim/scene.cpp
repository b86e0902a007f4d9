#include "kecra/sim/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "kecra/core/error.hpp"
#include "kecra/core/paths.hpp"
#include "kecra/core/stage_clock.hpp"
#include "kecra/core/units.hpp"
#include "kecra/sim/mujoco_handlers.hpp"

namespace kecra::sim {
namespace {

constexpr std::array<const char*, kArmJoints> kJointNames = {
    "shoulder_pan", "shoulder_lift", "elbow", "wrist_1", "wrist_2", "wrist_3"};

// Id of a named element, or an InputError naming what the model lacks.
int RequireId(const mjModel* m, mjtObj type, const std::string& name, const char* what) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) {
    throw InputError(std::string("scene model has no ") + what + " named '" + name + "'");
  }
  return id;
}

Transform TransformFromMj(const mjtNum* pos, const mjtNum* mat) {
  Eigen::Matrix3d r;
  r << mat[0], mat[1], mat[2], mat[3], mat[4], mat[5], mat[6], mat[7], mat[8];
  return MakeTransform(Vec3(pos[0], pos[1], pos[2]), r);
}

// MuJoCo warnings that mean the state is no longer physical.
constexpr std::array<int, 3> kDivergenceWarnings = {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC};

}  // namespace

// ---------------------------------------------------------------- SceneModel

std::unique_ptr<SceneModel> SceneModel::Load(const std::filesystem::path& mjcf_path) {
  InstallMujocoHandlers();
  if (const std::string why = WhyNotAFile(mjcf_path); !why.empty()) {
    throw InputError("scene model file '" + mjcf_path.string() + "' " + why + "; pass an MJCF file (default: assets/mjcf/scene.xml)");
  }
  char error[1024] = "";
  mjModel* model = mj_loadXML(mjcf_path.c_str(), nullptr, error, sizeof(error));
  if (!model) {
    throw InputError("cannot load scene model '" + mjcf_path.string() + "': " + error);
  }
  std::unique_ptr<SceneModel> scene(new SceneModel(model, mjcf_path));
  scene->IndexArms();
  scene->IndexObjects();
  return scene;
}

std::unique_ptr<SceneModel> SceneModel::LoadDefault() { return Load(DefaultSceneModelPath()); }

SceneModel::SceneModel(mjModel* model, std::filesystem::path path)
    : model_(model), path_(std::move(path)) {}

SceneModel::~SceneModel() { mj_deleteModel(model_); }

void SceneModel::IndexArms() {
  const mjModel* m = model_;
  ready_key_ = RequireId(m, mjOBJ_KEY, "ready", "keyframe");
  camera_ = RequireId(m, mjOBJ_CAMERA, "scene_camera", "camera");
  table_geom_ = RequireId(m, mjOBJ_GEOM, "table", "geom");
  if (m->body_parentid[m->geom_bodyid[table_geom_]] != 0 && m->geom_bodyid[table_geom_] != 0) {
    throw InputError("scene model's table must be fixed to the world");
  }

  mjData* d = mj_makeData(m);
  mj_resetDataKeyframe(m, d, ready_key_);
  mj_kinematics(m, d);
  table_top_z_ = d->geom_xpos[3 * table_geom_ + 2] + m->geom_size[3 * table_geom_ + 2];

  for (ArmSide side : kArmSides) {
    ArmInfo& arm = arms_[static_cast<int>(side)];
    arm.side = side;
    arm.prefix = std::string(ArmName(side)) + "_";
    arm.base_body = RequireId(m, mjOBJ_BODY, arm.prefix + "base", "body");
    for (int i = 0; i < kArmJoints; ++i) {
      const std::string name = arm.prefix + kJointNames[i];
      arm.joints[i] = RequireId(m, mjOBJ_JOINT, name, "joint");
      arm.qpos_adr[i] = m->jnt_qposadr[arm.joints[i]];
      arm.dof_adr[i] = m->jnt_dofadr[arm.joints[i]];
      arm.actuators[i] = RequireId(m, mjOBJ_ACTUATOR, name, "actuator");
      arm.ready[i] = m->key_qpos[ready_key_ * m->nq + arm.qpos_adr[i]];
    }
    const char* finger_sides[2] = {"a", "b"};
    for (int f = 0; f < 2; ++f) {
      arm.finger_joints[f] = RequireId(m, mjOBJ_JOINT, arm.prefix + "finger_" + finger_sides[f], "joint");
      arm.finger_actuators[f] =
          RequireId(m, mjOBJ_ACTUATOR, arm.prefix + "finger_" + finger_sides[f], "actuator");
      arm.pad_geoms[f] = RequireId(m, mjOBJ_GEOM, arm.prefix + "pad_" + finger_sides[f], "geom");
    }
    arm.finger_open = m->jnt_range[2 * arm.finger_joints[0] + 1];
    arm.tcp_site = RequireId(m, mjOBJ_SITE, arm.prefix + "tcp", "site");
    // The DH chain starts rotated π about z; the arm's base frame faces +x like the world.
    const Transform body = TransformFromMj(d->xpos + 3 * arm.base_body, d->xmat + 9 * arm.base_body);
    arm.world_from_base = body * Eigen::AngleAxisd(kPi, Vec3::UnitZ());
  }
  mj_deleteData(d);
}

void SceneModel::IndexObjects() {
  const mjModel* m = model_;
  for (int body = 1; body < m->nbody; ++body) {
    if (m->body_jntnum[body] != 1 || m->jnt_type[m->body_jntadr[body]] != mjJNT_FREE) continue;
    if (m->body_geomnum[body] < 1) continue;
    ObjectInfo obj;
    obj.name = mj_id2name(m, mjOBJ_BODY, body);
    obj.display_name = obj.name;
    std::replace(obj.display_name.begin(), obj.display_name.end(), '_', ' ');
    obj.body = body;
    obj.geom = m->body_geomadr[body];
    obj.qpos_adr = m->jnt_qposadr[m->body_jntadr[body]];
    obj.dof_adr = m->jnt_dofadr[m->body_jntadr[body]];
    const mjtNum* size = m->geom_size + 3 * obj.geom;
    switch (m->geom_type[obj.geom]) {
      case mjGEOM_BOX:
        obj.shape = ObjectShape::kBox;
        obj.extents = Vec3(2 * size[0], 2 * size[1], 2 * size[2]);
        break;
      case mjGEOM_CYLINDER:
        obj.shape = ObjectShape::kCylinder;
        obj.extents = Vec3(2 * size[0], 2 * size[0], 2 * size[1]);
        break;
      case mjGEOM_SPHERE:
        obj.shape = ObjectShape::kSphere;
        obj.extents = Vec3::Constant(2 * size[0]);
        break;
      default:
        throw InputError("object '" + obj.name + "' has a geom type kecra does not handle (" +
                         std::to_string(m->geom_type[obj.geom]) + "); use box, cylinder or sphere");
    }
    std::copy_n(m->geom_rgba + 4 * obj.geom, 4, obj.rgba.begin());
    obj.mass = m->body_mass[body];
    objects_.push_back(std::move(obj));
  }
}

std::optional<int> SceneModel::FindObject(std::string_view name) const {
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i].name == name || objects_[i].display_name == name) return static_cast<int>(i);
  }
  return std::nullopt;
}

std::optional<int> SceneModel::ObjectOfBody(int body) const {
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i].body == body) return static_cast<int>(i);
  }
  return std::nullopt;
}

// ---------------------------------------------------------------- SceneState

SceneState::SceneState(const SceneModel& model) : model_(model), data_(mj_makeData(model.mj())) {
  ResetToReady();
}

SceneState::~SceneState() { mj_deleteData(data_); }

void SceneState::ResetToReady() {
  mj_resetDataKeyframe(model_.mj(), data_, model_.ready_key());
  for (ArmSide side : kArmSides) {
    targets_[static_cast<int>(side)] = model_.arm(side).ready;
    SetGripperOpening(side, 1.0);
  }
  Forward();
}

void SceneState::Forward() { mj_forward(model_.mj(), data_); }

void SceneState::SetObjectPose(int object, const Vec3& position, const Quat& orientation) {
  const ObjectInfo& obj = model_.objects().at(object);
  mjtNum* q = data_->qpos + obj.qpos_adr;
  const Quat unit = orientation.normalized();
  q[0] = position.x();
  q[1] = position.y();
  q[2] = position.z();
  q[3] = unit.w();
  q[4] = unit.x();
  q[5] = unit.y();
  q[6] = unit.z();
  std::fill_n(data_->qvel + obj.dof_adr, 6, 0.0);
  Forward();
}

BodyPose SceneState::ObjectPose(int object) const {
  const ObjectInfo& obj = model_.objects().at(object);
  const mjtNum* p = data_->xpos + 3 * obj.body;
  const mjtNum* q = data_->xquat + 4 * obj.body;
  return {Vec3(p[0], p[1], p[2]), Quat(q[0], q[1], q[2], q[3])};
}

std::array<double, kArmJoints> SceneState::ArmJoints(ArmSide side) const {
  std::array<double, kArmJoints> q{};
  const ArmInfo& arm = model_.arm(side);
  for (int i = 0; i < kArmJoints; ++i) q[i] = data_->qpos[arm.qpos_adr[i]];
  return q;
}

void SceneState::SetArmJoints(ArmSide side, const std::array<double, kArmJoints>& q) {
  const ArmInfo& arm = model_.arm(side);
  for (int i = 0; i < kArmJoints; ++i) {
    data_->qpos[arm.qpos_adr[i]] = q[i];
    data_->qvel[arm.dof_adr[i]] = 0.0;
  }
  SetArmTarget(side, q);
  Forward();
}

void SceneState::SetArmTarget(ArmSide side, const std::array<double, kArmJoints>& q) {
  targets_[static_cast<int>(side)] = q;
}

const std::array<double, kArmJoints>& SceneState::ArmTarget(ArmSide side) const {
  return targets_[static_cast<int>(side)];
}

void SceneState::SetGripperOpening(ArmSide side, double opening) {
  const ArmInfo& arm = model_.arm(side);
  const double target = std::clamp(opening, 0.0, 1.0) * arm.finger_open;
  for (int actuator : arm.finger_actuators) data_->ctrl[actuator] = target;
}

Transform SceneState::TcpInWorld(ArmSide side) const {
  const int site = model_.arm(side).tcp_site;
  return TransformFromMj(data_->site_xpos + 3 * site, data_->site_xmat + 9 * site);
}

Transform SceneState::TcpInBase(ArmSide side) const { return WorldToBase(side, TcpInWorld(side)); }

Transform SceneState::WorldToBase(ArmSide side, const Transform& world_pose) const {
  return model_.arm(side).world_from_base.inverse() * world_pose;
}

Transform SceneState::BaseToWorld(ArmSide side, const Transform& base_pose) const {
  return model_.arm(side).world_from_base * base_pose;
}

void SceneState::ApplyArmControl(ArmSide side) {
  const mjModel* m = model_.mj();
  const ArmInfo& arm = model_.arm(side);
  const auto& target = targets_[static_cast<int>(side)];
  for (int i = 0; i < kArmJoints; ++i) {
    const int a = arm.actuators[i];
    const double kp = m->actuator_gainprm[a * mjNGAIN];
    // Gravity and Coriolis feed-forward: the actuator then holds the target with no sag.
    data_->ctrl[a] = target[i] + data_->qfrc_bias[arm.dof_adr[i]] / kp;
  }
}

void SceneState::Step(int steps) {
  const StageTimer timer(Stage::kPhysics);
  const mjModel* m = model_.mj();
  for (int s = 0; s < steps; ++s) {
    std::array<int, kDivergenceWarnings.size()> before{};
    for (std::size_t w = 0; w < kDivergenceWarnings.size(); ++w) {
      before[w] = data_->warning[kDivergenceWarnings[w]].number;
    }
    mj_step1(m, data_);  // positions and velocities: qfrc_bias for the current state
    for (ArmSide side : kArmSides) ApplyArmControl(side);
    mj_step2(m, data_);
    for (std::size_t w = 0; w < kDivergenceWarnings.size(); ++w) {
      if (data_->warning[kDivergenceWarnings[w]].number != before[w]) {
        throw SimulationError("simulation became unstable at t = " + std::to_string(data_->time) +
                              " s (MuJoCo " + (w == 0 ? "bad qpos" : w == 1 ? "bad qvel" : "bad qacc") +
                              " warning, dof " +
                              std::to_string(data_->warning[kDivergenceWarnings[w]].lastinfo) + ")");
      }
    }
  }
}

void SceneState::StepFor(double seconds) {
  Step(static_cast<int>(std::lround(seconds / model_.mj()->opt.timestep)));
}

double SceneState::time() const { return data_->time; }

namespace {

// Sizes of the snapshot's arrays, in the order they are written.
std::array<int, 6> SnapshotSizes(const mjModel* m) {
  return {1, m->nq, m->nv, m->na, m->nu, m->nv};
}

}  // namespace

std::string SceneState::SaveSnapshot() const {
  const mjModel* m = model_.mj();
  const std::array<int, 6> sizes = SnapshotSizes(m);
  const mjtNum* arrays[6] = {&data_->time, data_->qpos, data_->qvel, data_->act, data_->ctrl, data_->qacc_warmstart};
  std::string bytes;
  const auto append = [&bytes](const void* p, std::size_t n) { bytes.append(static_cast<const char*>(p), n); };
  for (int size : sizes) append(&size, sizeof(size));
  for (std::size_t i = 0; i < sizes.size(); ++i) append(arrays[i], sizeof(mjtNum) * sizes[i]);
  for (const auto& target : targets_) append(target.data(), sizeof(double) * target.size());
  return bytes;
}

void SceneState::RestoreSnapshot(const std::string& bytes) {
  const mjModel* m = model_.mj();
  const std::array<int, 6> sizes = SnapshotSizes(m);
  std::size_t expected = sizes.size() * sizeof(int) + sizeof(targets_);
  for (int size : sizes) expected += sizeof(mjtNum) * size;
  std::array<int, 6> stored{};
  if (bytes.size() == expected) std::memcpy(stored.data(), bytes.data(), sizeof(stored));
  if (bytes.size() != expected || stored != sizes) {
    throw InputError("world snapshot of " + std::to_string(bytes.size()) + " bytes does not fit this model (nq " +
                     std::to_string(m->nq) + ", nv " + std::to_string(m->nv) + ", expected " +
                     std::to_string(expected) + " bytes)");
  }
  mjtNum* arrays[6] = {&data_->time, data_->qpos, data_->qvel, data_->act, data_->ctrl, data_->qacc_warmstart};
  std::size_t offset = sizeof(stored);
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    std::memcpy(arrays[i], bytes.data() + offset, sizeof(mjtNum) * sizes[i]);
    offset += sizeof(mjtNum) * sizes[i];
  }
  std::memcpy(targets_.data(), bytes.data() + offset, sizeof(targets_));
  Forward();
}

}  // namespace kecra::sim
