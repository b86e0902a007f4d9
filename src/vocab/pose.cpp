#include "kecra/vocab/pose.hpp"

#include "kecra/vocab/answer.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "kecra/core/error.hpp"
#include "kecra/core/text.hpp"
#include "kecra/core/units.hpp"

namespace kecra::vocab {
namespace {

std::string PoseLabel(int index) { return "pose " + std::to_string(index); }

// "pose 3 (right arm)" for validation kinds, "pose 3" otherwise.
std::string Label(const PoseIssue& issue) {
  std::string label = PoseLabel(issue.index);
  if (issue.arm) label += std::string(" (") + ArmName(*issue.arm) + " arm)";
  return label;
}

double Value(const PoseIssue& issue, std::size_t i) { return i < issue.values.size() ? issue.values[i] : 0.0; }

}  // namespace

Transform Pose::TargetInBase() const { return MakeTransform(position, RotationFromRpy(rpy.x(), rpy.y(), rpy.z())); }

std::vector<double> Pose::ToValues() const {
  return {position.x(), position.y(), position.z(), rpy.x(), rpy.y(), rpy.z(), arm == Arm::kLeft ? 1.0 : 0.0,
          gripper_closed ? 1.0 : 0.0};
}

void to_json(nlohmann::json& j, const Pose& pose) { j = pose.ToValues(); }

void from_json(const nlohmann::json& j, Pose& pose) {
  const PoseListParse parse = ParsePoseList(nlohmann::json::array({j}).dump());
  if (!parse.ok()) throw InputError("malformed pose " + Abbreviated(j.dump()) + ": " + parse.issues.front().Text());
  pose = parse.poses.front();
}

namespace {

// The index (3, 4 or 5) of the first of roll, pitch and yaw outside [-kMaxAngleRad, kMaxAngleRad]; -1 when none is.
int FirstAngleOutOfRange(const double (&values)[8]) {
  for (int k = 3; k < 6; ++k) {
    if (std::abs(values[k]) > kMaxAngleRad) return k;
  }
  return -1;
}

// A number as people write it: 180, 0.5, 1e+308.
std::string Plain(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

std::string PoseIssue::Text() const {
  const std::string label = Label(*this);
  switch (kind) {
    case PoseIssueKind::kNotJson: return "the pose list is not valid JSON: " + detail;
    case PoseIssueKind::kNotAList:
      return "the pose list must be a JSON array of [x, y, z, roll, pitch, yaw, arm, gripper] arrays, got " + detail;
    case PoseIssueKind::kEmptyList: return "the pose list is empty";
    case PoseIssueKind::kWrongShape:
      return label + " must have 8 numbers [x, y, z, roll, pitch, yaw, arm, gripper], got " + detail;
    case PoseIssueKind::kNotANumber: return label + " value " + std::to_string(value) + " is not a number: " + detail;
    case PoseIssueKind::kValueNotFinite: return label + " value " + std::to_string(value) + " is not finite";
    case PoseIssueKind::kBadArm: return label + ": arm must be 0 (right) or 1 (left), got " + detail;
    case PoseIssueKind::kBadGripper: return label + ": gripper must be 0 (open) or 1 (closed), got " + detail;
    case PoseIssueKind::kNonFinitePose: return label + ": values must be finite numbers";
    case PoseIssueKind::kBelowTable:
      return label + ": z = " + std::to_string(Value(*this, 0)) + " m puts the TCP " + Cm(Value(*this, 1)) +
             " cm below the lowest allowed height (table top + " + Cm(Value(*this, 2)) + " cm)";
    case PoseIssueKind::kOutsideWorkspace:
      return label + ": (" + std::to_string(Value(*this, 0)) + ", " + std::to_string(Value(*this, 1)) + ", " +
             std::to_string(Value(*this, 2)) + ") is outside the arm's workspace: " + Cm(Value(*this, 3)) +
             " cm from the shoulder, workspace " + Cm(Value(*this, 4)) + " cm to " + Cm(Value(*this, 5)) + " cm";
    case PoseIssueKind::kNoIkSolution: return label + ": no inverse-kinematics solution within joint limits: " + detail;
    case PoseIssueKind::kTrackingFailure:
      return PoseLabel(index) + ": the " + (arm ? ArmName(*arm) : "?") + " arm cannot follow the straight path at " +
             std::to_string(static_cast<int>(100 * Value(*this, 0))) + "% of the segment: " + detail;
    case PoseIssueKind::kSimulation: return detail;
    case PoseIssueKind::kAnswerTooLong: return AnswerTooLongProblem();
    case PoseIssueKind::kAngleOutOfRange: {
      static const char* const kAngleNames[] = {"roll", "pitch", "yaw"};
      const char* name = value >= 4 && value <= 6 ? kAngleNames[value - 4] : "an angle";
      return label + ": " + name + " = " + Plain(Value(*this, 0)) + " rad is outside [-" + Plain(Value(*this, 1)) + ", " +
             Plain(Value(*this, 1)) + "]; angles are in radians";
    }
    case PoseIssueKind::kTooManyPoses:
      return "the pose list holds " + std::to_string(values.empty() ? 0 : static_cast<long long>(values[0])) + " poses; at most " +
             std::to_string(values.size() > 1 ? static_cast<long long>(values[1]) : static_cast<long long>(kMaxPosesPerList)) +
             " poses per list";
  }
  return detail;
}

void to_json(nlohmann::json& j, const PoseIssue& issue) {
  j = {{"kind", NameOf(kPoseIssueKindNames, issue.kind)}, {"index", issue.index}, {"value", issue.value},
       {"values", issue.values}, {"detail", issue.detail}, {"text", issue.Text()}};
  j["arm"] = issue.arm ? nlohmann::json(ArmName(*issue.arm)) : nlohmann::json(nullptr);
}

void from_json(const nlohmann::json& j, PoseIssue& issue) {
  const std::string kind = j.at("kind").get<std::string>();
  const auto parsed = ValueOf(kPoseIssueKindNames, kind);
  if (!parsed) throw InputError("unknown pose issue kind '" + kind + "'; expected " + NameList(kPoseIssueKindNames));
  issue.kind = *parsed;
  issue.index = j.at("index").get<int>();
  issue.value = j.value("value", 0);
  issue.values = j.value("values", std::vector<double>{});
  issue.detail = j.value("detail", "");
  issue.arm.reset();
  if (j.contains("arm") && j["arm"].is_string()) issue.arm = ParseArm(j["arm"].get<std::string>());
}

PoseListParse ParsePoseList(std::string_view json_text) {
  PoseListParse parse;
  if (json_text.size() > kMaxAnswerBytes) {
    parse.issues.push_back({PoseIssueKind::kAnswerTooLong, -1, std::nullopt, 0,
                            {static_cast<double>(json_text.size()), static_cast<double>(kMaxAnswerBytes)}, ""});
    return parse;
  }
  nlohmann::json document;
  try {
    document = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::exception& e) {  // a syntax error, or a number out of range (1e400)
    parse.issues.push_back({PoseIssueKind::kNotJson, -1, std::nullopt, 0, {}, e.what()});
    return parse;
  }
  if (document.is_object() && document.contains("poses")) document = document["poses"];
  if (!document.is_array()) {
    parse.issues.push_back({PoseIssueKind::kNotAList, -1, std::nullopt, 0, {}, document.type_name()});
    return parse;
  }
  if (document.size() > kMaxPosesPerList) {
    parse.issues.push_back({PoseIssueKind::kTooManyPoses, -1, std::nullopt, 0,
                            {static_cast<double>(document.size()), static_cast<double>(kMaxPosesPerList)}, ""});
    return parse;
  }
  if (document.empty()) parse.issues.push_back({PoseIssueKind::kEmptyList, -1, std::nullopt, 0, {}, ""});
  for (std::size_t i = 0; i < document.size(); ++i) {
    const int index = static_cast<int>(i);
    const nlohmann::json& item = document[i];
    if (!item.is_array() || item.size() != 8) {
      parse.issues.push_back({PoseIssueKind::kWrongShape, index, std::nullopt, 0, {},
                              item.is_array() ? std::to_string(item.size()) + " values" : std::string(item.type_name())});
      continue;
    }
    double v[8];
    bool numeric = true;
    for (int k = 0; k < 8; ++k) {
      if (!item[k].is_number()) {
        parse.issues.push_back({PoseIssueKind::kNotANumber, index, std::nullopt, k + 1, {}, Abbreviated(item[k].dump())});
        numeric = false;
        break;
      }
      v[k] = item[k].get<double>();
      if (!std::isfinite(v[k])) {
        parse.issues.push_back({PoseIssueKind::kValueNotFinite, index, std::nullopt, k + 1, {}, ""});
        numeric = false;
        break;
      }
    }
    if (!numeric) continue;
    const int wild_angle = FirstAngleOutOfRange(v);
    if (wild_angle >= 0) {
      parse.issues.push_back({PoseIssueKind::kAngleOutOfRange, index, std::nullopt, wild_angle + 1, {v[wild_angle], kMaxAngleRad}, ""});
      continue;
    }
    if (v[6] != 0.0 && v[6] != 1.0) {
      parse.issues.push_back({PoseIssueKind::kBadArm, index, std::nullopt, 7, {}, Abbreviated(item[6].dump())});
      continue;
    }
    if (v[7] != 0.0 && v[7] != 1.0) {
      parse.issues.push_back({PoseIssueKind::kBadGripper, index, std::nullopt, 8, {}, Abbreviated(item[7].dump())});
      continue;
    }
    Pose pose;
    pose.position = Vec3(v[0], v[1], v[2]);
    pose.rpy = Vec3(v[3], v[4], v[5]);
    pose.arm = v[6] == 1.0 ? Arm::kLeft : Arm::kRight;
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

}  // namespace kecra::vocab
