#include "kecra/motion/pose.hpp"

#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

namespace kecra::motion {
namespace {

std::string PoseLabel(int index) { return "pose " + std::to_string(index); }

}  // namespace

Transform Pose::TargetInBase() const {
  return MakeTransform(position, RotationFromRpy(rpy.x(), rpy.y(), rpy.z()));
}

std::vector<double> Pose::ToValues() const {
  return {position.x(), position.y(), position.z(), rpy.x(), rpy.y(), rpy.z(),
          arm == sim::ArmSide::kLeft ? 1.0 : 0.0, gripper_closed ? 1.0 : 0.0};
}

PoseListParse ParsePoseList(std::string_view json_text) {
  PoseListParse parse;
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::parse_error& e) {
    parse.issues.push_back({-1, std::string("the pose list is not valid JSON: ") + e.what()});
    return parse;
  }
  if (document.is_object() && document.contains("poses")) document = document["poses"];
  if (!document.is_array()) {
    parse.issues.push_back({-1, "the pose list must be a JSON array of [x, y, z, roll, pitch, yaw, arm, gripper] "
                                "arrays, got " + std::string(document.type_name())});
    return parse;
  }
  if (document.empty()) parse.issues.push_back({-1, "the pose list is empty"});
  for (std::size_t i = 0; i < document.size(); ++i) {
    const int index = static_cast<int>(i);
    const nlohmann::json& item = document[i];
    if (!item.is_array() || item.size() != 8) {
      parse.issues.push_back({index, PoseLabel(index) + " must have 8 numbers [x, y, z, roll, pitch, yaw, arm, gripper], got " +
                                         (item.is_array() ? std::to_string(item.size()) + " values" : std::string(item.type_name()))});
      continue;
    }
    double v[8];
    bool numeric = true;
    for (int k = 0; k < 8; ++k) {
      if (!item[k].is_number()) {
        parse.issues.push_back({index, PoseLabel(index) + " value " + std::to_string(k + 1) + " is not a number: " + item[k].dump()});
        numeric = false;
        break;
      }
      v[k] = item[k].get<double>();
      if (!std::isfinite(v[k])) {
        parse.issues.push_back({index, PoseLabel(index) + " value " + std::to_string(k + 1) + " is not finite"});
        numeric = false;
        break;
      }
    }
    if (!numeric) continue;
    if (v[6] != 0.0 && v[6] != 1.0) {
      parse.issues.push_back({index, PoseLabel(index) + ": arm must be 0 (right) or 1 (left), got " + item[6].dump()});
      continue;
    }
    if (v[7] != 0.0 && v[7] != 1.0) {
      parse.issues.push_back({index, PoseLabel(index) + ": gripper must be 0 (open) or 1 (closed), got " + item[7].dump()});
      continue;
    }
    Pose pose;
    pose.position = Vec3(v[0], v[1], v[2]);
    pose.rpy = Vec3(v[3], v[4], v[5]);
    pose.arm = v[6] == 1.0 ? sim::ArmSide::kLeft : sim::ArmSide::kRight;
    pose.gripper_closed = v[7] == 1.0;
    parse.poses.push_back(pose);
  }
  return parse;
}

std::string FormatPoseList(const std::vector<Pose>& poses) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(4) << "[";
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const auto values = poses[i].ToValues();
    out << (i ? ",\n " : "") << "[";
    for (std::size_t k = 0; k < values.size(); ++k) {
      if (k >= 6) out << (k ? ", " : "") << static_cast<int>(values[k]);
      else out << (k ? ", " : "") << values[k];
    }
    out << "]";
  }
  out << "]";
  return out.str();
}

Pose PoseFromWorld(const sim::SceneModel& scene, sim::ArmSide arm, const Vec3& world_position,
                   const Vec3& rpy, bool gripper_closed) {
  Pose pose;
  pose.position = scene.arm(arm).world_from_base.inverse() * world_position;
  pose.rpy = rpy;
  pose.arm = arm;
  pose.gripper_closed = gripper_closed;
  return pose;
}

}  // namespace kecra::motion
