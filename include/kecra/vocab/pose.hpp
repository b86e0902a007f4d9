// The paper's 8-value pose, [x, y, z, roll, pitch, yaw, arm, gripper], its parsing and the
// problems a pose list can have. Position (m) and roll-pitch-yaw (rad, R = Rz(yaw)·Ry(pitch)·
// Rx(roll)) of the TCP in the chosen arm's base frame; arm 1 = left, 0 = right; gripper 1 =
// closed, 0 = open; x = y = z = 0 means "go to the ready pose". Downward grasp orientation is
// (0, π, 0).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "kecra/core/geometry.hpp"
#include "kecra/vocab/arm.hpp"

namespace kecra::vocab {

struct Pose {
  Vec3 position = Vec3::Zero();  // TCP in the arm's base frame, m
  Vec3 rpy = Vec3::Zero();       // roll, pitch, yaw, rad
  Arm arm = Arm::kRight;
  bool gripper_closed = false;

  // True when the pose asks for the ready pose (x, y, z all zero).
  bool IsReady() const { return position.isZero(0.0); }
  // TCP target as a transform in the arm's base frame.
  Transform TargetInBase() const;
  // The pose as the 8 values of the paper's format.
  std::vector<double> ToValues() const;
};

// The 8 values of the paper's format (an array).
void to_json(nlohmann::json& j, const Pose& pose);
// From the 8 values; throws InputError for anything ParsePoseList would reject.
void from_json(const nlohmann::json& j, Pose& pose);

// What is wrong with a pose list or one of its poses (closed set). The wording of each kind is
// written once, in PoseIssue::Text; Pose Fix shows that text to the model.
enum class PoseIssueKind {
  kNotJson,           // the text is not JSON; detail: the parser's message
  kNotAList,          // the document is not a list; detail: its JSON type
  kEmptyList,         // no poses at all
  kWrongShape,        // a pose is not 8 values; detail: "5 values" or its JSON type
  kNotANumber,        // value `value` (1-based) is not a number; detail: its JSON text
  kValueNotFinite,    // value `value` (1-based) is infinite or NaN
  kBadArm,            // the arm value is not 0 or 1; detail: its JSON text
  kBadGripper,        // the gripper value is not 0 or 1; detail: its JSON text
  kNonFinitePose,     // validation: the pose holds a non-finite number
  kBelowTable,        // validation: values = {z in the base frame, shortfall, clearance}, m
  kOutsideWorkspace,  // validation: values = {x, y, z (base frame), distance from the shoulder, min, max}, m
  kNoIkSolution,      // validation: detail: the IK's account of why
  kTrackingFailure,   // execution: the arm lost the straight path; values = {fraction of the segment}; detail: the IK's account
  kSimulation,        // execution: the physics went unstable; detail: the simulator's message
  kTooManyPoses,      // the list holds more than kMaxPosesPerList poses; values = {count, limit}
  kAnswerTooLong,     // the text is longer than kMaxAnswerBytes (vocab/answer.hpp); values = {bytes, limit}
  kAngleOutOfRange,   // roll, pitch or yaw (value 4, 5 or 6) beyond ±kMaxAngleRad; values = {angle, limit}, rad
};

inline constexpr EnumName<PoseIssueKind> kPoseIssueKindNames[] = {
    {PoseIssueKind::kNotJson, "not_json"},
    {PoseIssueKind::kNotAList, "not_a_list"},
    {PoseIssueKind::kEmptyList, "empty_list"},
    {PoseIssueKind::kWrongShape, "wrong_shape"},
    {PoseIssueKind::kNotANumber, "not_a_number"},
    {PoseIssueKind::kValueNotFinite, "value_not_finite"},
    {PoseIssueKind::kBadArm, "bad_arm"},
    {PoseIssueKind::kBadGripper, "bad_gripper"},
    {PoseIssueKind::kNonFinitePose, "non_finite_pose"},
    {PoseIssueKind::kBelowTable, "below_table"},
    {PoseIssueKind::kOutsideWorkspace, "outside_workspace"},
    {PoseIssueKind::kNoIkSolution, "no_ik_solution"},
    {PoseIssueKind::kTrackingFailure, "tracking_failure"},
    {PoseIssueKind::kSimulation, "simulation"},
    {PoseIssueKind::kTooManyPoses, "too_many_poses"},
    {PoseIssueKind::kAnswerTooLong, "answer_too_long"},
    {PoseIssueKind::kAngleOutOfRange, "angle_out_of_range"},
};
static_assert(IsCompleteTable(kPoseIssueKindNames));

// One problem, as data: what, which pose (0-based; -1 the list as a whole), on which arm, and the
// offending values. Text() words it.
struct PoseIssue {
  PoseIssueKind kind = PoseIssueKind::kEmptyList;
  int index = -1;
  std::optional<Arm> arm;       // validation kinds: the pose's arm
  int value = 0;                // kNotANumber, kValueNotFinite: 1-based position in the 8 values
  std::vector<double> values;   // see the kind
  std::string detail;           // see the kind

  // The sentence for people and for the model, e.g. "pose 3 (right arm): z = -0.020000 m puts the
  // TCP 3.5 cm below the lowest allowed height (table top + 2.0 cm)".
  std::string Text() const;
};

void to_json(nlohmann::json& j, const PoseIssue& issue);
void from_json(const nlohmann::json& j, PoseIssue& issue);

// Result of reading a pose list: the poses that parsed, and every problem found.
struct PoseListParse {
  std::vector<Pose> poses;
  std::vector<PoseIssue> issues;
  bool ok() const { return issues.empty(); }
};

// The most poses one list may hold (docs/limits.md): a Table 1 plan needs at most about 40, and
// each pose costs about 0.1 s of wall time in physics.
inline constexpr std::size_t kMaxPosesPerList = 256;
// The largest |roll|, |pitch|, |yaw| a pose may give, rad (2π): a larger one is a number in
// degrees or nonsense (1e308), not an orientation.
inline constexpr double kMaxAngleRad = 6.283185307179586;

// Parses a JSON pose list: an array of 8-number arrays, or an object {"poses": [...]}. A list of
// more than kMaxPosesPerList poses is one kTooManyPoses issue, a text over kMaxAnswerBytes one
// kAnswerTooLong issue (nothing is parsed); an angle beyond ±kMaxAngleRad is a kAngleOutOfRange issue.
// Never throws on bad content: malformed JSON, wrong shapes, non-numbers, non-finite values and
// arm/gripper values outside {0, 1} become issues naming the pose's index.
PoseListParse ParsePoseList(std::string_view json_text);

// Pose list as JSON text (an array of 8-number arrays), fixed 4 decimals.
std::string FormatPoseList(const std::vector<Pose>& poses);

}  // namespace kecra::vocab
