// The dual-UR5e tabletop world: an immutable compiled model (SceneModel) shared by all episodes
// of a worker, and a mutable per-episode state (SceneState) that owns MuJoCo's mjData.
// World frame: x forward (away from the arms), y left, z up; metres, radians, seconds.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kecra/core/geometry.hpp"
#include "kecra/vocab/arm.hpp"

namespace kecra::sim {

// The two arms, numbered as in the paper's pose format: 0 = right, 1 = left (the vocabulary's Arm).
using ArmSide = vocab::Arm;
inline constexpr std::array<ArmSide, 2> kArmSides = vocab::kArms;
using vocab::ArmName;
inline constexpr int kArmJoints = 6;

// Ids and addresses of one arm in the compiled model.
struct ArmInfo {
  ArmSide side{};
  std::string prefix;                      // "left_" or "right_"
  int base_body = -1;                      // body whose frame is the arm's base frame
  std::array<int, kArmJoints> joints{};    // joint ids, base to wrist
  std::array<int, kArmJoints> qpos_adr{};  // their addresses in qpos
  std::array<int, kArmJoints> dof_adr{};   // their addresses in qvel
  std::array<int, kArmJoints> actuators{};
  std::array<int, 2> finger_joints{};
  std::array<int, 2> finger_actuators{};
  std::array<int, 2> pad_geoms{};
  int tcp_site = -1;
  // Base frame in the world: x forward, z up (the MJCF's DH chain starts rotated π about z).
  Transform world_from_base = Transform::Identity();
  std::array<double, kArmJoints> ready{};  // the ready pose, rad
  double finger_open = 0.0;                // finger travel when fully open, m
};

// Shape of a movable object.
enum class ObjectShape { kBox, kCylinder, kSphere };

// A movable object of the scene (a body with a free joint): a cube or a distractor.
struct ObjectInfo {
  std::string name;          // MJCF body name, e.g. "red_cube"
  std::string display_name;  // as people write it, e.g. "red cube"
  int body = -1;
  int geom = -1;
  int qpos_adr = -1;  // 7 values: position (m), quaternion (w, x, y, z)
  int dof_adr = -1;   // 6 values
  ObjectShape shape = ObjectShape::kBox;
  Vec3 extents = Vec3::Zero();  // full size along the object's own x, y, z, m
  std::array<float, 4> rgba{};
  double mass = 0.0;  // kg
};

// Immutable compiled model of the world plus the indices the harness needs. Build once per
// worker; any number of SceneStates can run on it.
class SceneModel {
 public:
  // Loads and compiles an MJCF file. Throws InputError naming the file and MuJoCo's message.
  static std::unique_ptr<SceneModel> Load(const std::filesystem::path& mjcf_path);
  // Loads the default scene, assets/mjcf/scene.xml.
  static std::unique_ptr<SceneModel> LoadDefault();

  ~SceneModel();
  SceneModel(const SceneModel&) = delete;
  SceneModel& operator=(const SceneModel&) = delete;

  // MuJoCo's model. Treat it as read-only.
  const mjModel* mj() const { return model_; }
  const std::filesystem::path& path() const { return path_; }

  const ArmInfo& arm(ArmSide side) const { return arms_[static_cast<int>(side)]; }
  const std::vector<ObjectInfo>& objects() const { return objects_; }
  // Index into objects() of the object with this body or display name, or nullopt.
  std::optional<int> FindObject(std::string_view name) const;
  // Index into objects() of the object owning this body, or nullopt.
  std::optional<int> ObjectOfBody(int body) const;

  int table_geom() const { return table_geom_; }
  double table_top_z() const { return table_top_z_; }  // world z of the table's top face, m
  int camera() const { return camera_; }               // the scene camera's id
  int ready_key() const { return ready_key_; }

 private:
  SceneModel(mjModel* model, std::filesystem::path path);
  void IndexArms();
  void IndexObjects();

  mjModel* model_ = nullptr;
  std::filesystem::path path_;
  std::array<ArmInfo, 2> arms_;
  std::vector<ObjectInfo> objects_;
  int table_geom_ = -1;
  double table_top_z_ = 0.0;
  int camera_ = -1;
  int ready_key_ = -1;
};

// Pose of a rigid body in the world frame.
struct BodyPose {
  Vec3 position = Vec3::Zero();      // m
  Quat orientation = Quat::Identity();
};

// Mutable state of one episode: MuJoCo's mjData plus the arms' position targets. The SceneModel
// must outlive it. Not thread safe; one per thread.
class SceneState {
 public:
  explicit SceneState(const SceneModel& model);
  ~SceneState();
  SceneState(const SceneState&) = delete;
  SceneState& operator=(const SceneState&) = delete;

  const SceneModel& model() const { return model_; }
  const mjData* mj() const { return data_; }
  mjData* mutable_mj() { return data_; }

  // Resets to the "ready" keyframe (arms in the ready pose, grippers open, default layout).
  void ResetToReady();
  // Places an object at rest (zero velocity); orientation defaults to upright.
  void SetObjectPose(int object, const Vec3& position, const Quat& orientation = Quat::Identity());
  // World pose of an object's body.
  BodyPose ObjectPose(int object) const;
  // Recomputes positions and derived quantities (mj_forward) after a direct change of qpos.
  void Forward();

  // Joint positions of an arm, base to wrist, rad.
  std::array<double, kArmJoints> ArmJoints(ArmSide side) const;
  // Sets an arm's joint positions (and velocities to zero) and its targets to them.
  void SetArmJoints(ArmSide side, const std::array<double, kArmJoints>& q);
  // Position targets the arm's actuators track, rad.
  void SetArmTarget(ArmSide side, const std::array<double, kArmJoints>& q);
  const std::array<double, kArmJoints>& ArmTarget(ArmSide side) const;
  // Gripper target: opening in [0, 1] (1 = fully open) mapped onto the finger travel.
  void SetGripperOpening(ArmSide side, double opening);

  // TCP pose in the world frame (from the current kinematics; call Forward() after edits).
  Transform TcpInWorld(ArmSide side) const;
  // TCP pose in the arm's base frame.
  Transform TcpInBase(ArmSide side) const;
  // Transforms a world-frame transform into an arm's base frame, and back.
  Transform WorldToBase(ArmSide side, const Transform& world_pose) const;
  Transform BaseToWorld(ArmSide side, const Transform& base_pose) const;

  // The whole dynamic state (time, qpos, qvel, act, ctrl, warm start, arm targets) as bytes, for
  // checkpoints; RestoreSnapshot puts it back exactly. Throws InputError for bytes of another model.
  std::string SaveSnapshot() const;
  void RestoreSnapshot(const std::string& bytes);

  // Advances the physics by `steps` timesteps. Before each step the arms' controls are their
  // targets plus gravity and Coriolis feed-forward (q* + qfrc_bias/kp), so that the position
  // actuators hold poses against gravity. Throws SimulationError if the state diverges (MuJoCo's
  // bad-qpos/qvel/qacc warnings), naming the time and the degree of freedom.
  void Step(int steps = 1);
  // Advances by a duration in seconds (rounded to whole timesteps).
  void StepFor(double seconds);
  double time() const;

 private:
  void ApplyArmControl(ArmSide side);

  const SceneModel& model_;
  mjData* data_ = nullptr;
  std::array<std::array<double, kArmJoints>, 2> targets_{};
};

}  // namespace kecra::sim
