// The benchmark's scripted operator: a seeded stand-in for the person at the two checkpoints, in
// the words of its phrase book (assets/operator/phrases.yaml, written apart from the planner). It
// knows the scenario's goal and its hidden preferences (what "beside", "next to" and "in front of"
// mean to it, how close "next to" is), and it sees only what a person would: the proposed task
// list, the table (the physics state) and the execution events. It never sees prompts or a
// model's raw text. World frame: x forward (away from the arms), y left, z up; metres.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "kecra/core/enum_names.hpp"
#include "kecra/dialogue/operator.hpp"
#include "kecra/operators/phrasebook.hpp"
#include "kecra/scenario/scenario.hpp"
#include "kecra/sim/scene.hpp"
#include "kecra/vocab/task.hpp"

namespace kecra::operators {

// What is wrong with a proposed task list (closed set).
enum class TaskProblemKind {
  kEmptyPlan,        // no tasks at all
  kUnknownObject,    // a task names an object that is not on the table
  kUnreachable,      // an arm picks (or moves) an object on the other arm's side
  kMissingHandover,  // an arm places an object where only the other arm reaches
  kNotHeld,          // a place or handover of an object that arm does not hold
  kPreference,       // an ambiguous word resolved against this operator's preference
  kWrongRelation,    // an explicit relation got wrong (left for right, on top for beside)
  kWrongReference,   // the right object placed relative to the wrong reference
  kWrongObject,      // another object moved instead of the goal's
  kMissingStep,      // a step of the instruction is not in the plan
};
inline constexpr EnumName<TaskProblemKind> kTaskProblemKindNames[] = {
    {TaskProblemKind::kEmptyPlan, "empty plan"},
    {TaskProblemKind::kUnknownObject, "unknown object"},
    {TaskProblemKind::kUnreachable, "unreachable"},
    {TaskProblemKind::kMissingHandover, "missing handover"},
    {TaskProblemKind::kNotHeld, "not held"},
    {TaskProblemKind::kPreference, "preference"},
    {TaskProblemKind::kWrongRelation, "wrong relation"},
    {TaskProblemKind::kWrongReference, "wrong reference"},
    {TaskProblemKind::kWrongObject, "wrong object"},
    {TaskProblemKind::kMissingStep, "missing step"}};
static_assert(IsCompleteTable(kTaskProblemKindNames));
// "empty plan", "unknown object", "unreachable", ... for records.
const char* TaskProblemKindName(TaskProblemKind kind);

// One problem found in a task list, with what the correction needs to say.
struct TaskProblem {
  TaskProblemKind kind = TaskProblemKind::kEmptyPlan;
  int task = -1;           // 0-based index of the offending task (-1: the plan as a whole)
  std::string object;      // display name of the object concerned
  vocab::Arm arm = vocab::Arm::kRight;  // the arm the task used (where the kind concerns an arm)
  std::string reference;   // the reference the goal wants
  std::string got;         // what the plan has instead (a relation, a reference or an object)
  scenario::PredicateKind want = scenario::PredicateKind::kOnTop;  // the relation the goal wants
  std::string word;        // kPreference: the ambiguous word of the instruction, e.g. "beside"
  std::optional<scenario::PredicateKind> got_kind;  // kWrongRelation, kPreference: the relation the plan used
};

// What is wrong with the executed result (closed set).
enum class PoseProblemKind {
  kNoWorld, kDropped, kOffTable, kMissedOnTop, kWrongSide, kTooClose, kTooFar, kOffLine, kTipped, kNotOnTable, kMissedPoint,
  kStepUndone,  // the end looks right, but an earlier step's cube dropped on the way and that step never held
};
inline constexpr EnumName<PoseProblemKind> kPoseProblemKindNames[] = {
    {PoseProblemKind::kNoWorld, "no world"},       {PoseProblemKind::kDropped, "dropped"},
    {PoseProblemKind::kOffTable, "off table"},     {PoseProblemKind::kMissedOnTop, "missed on top"},
    {PoseProblemKind::kWrongSide, "wrong side"},   {PoseProblemKind::kTooClose, "too close"},
    {PoseProblemKind::kTooFar, "too far"},         {PoseProblemKind::kOffLine, "off line"},
    {PoseProblemKind::kTipped, "tipped"},          {PoseProblemKind::kNotOnTable, "not on table"},
    {PoseProblemKind::kMissedPoint, "missed point"},
    {PoseProblemKind::kStepUndone, "step undone"}};
static_assert(IsCompleteTable(kPoseProblemKindNames));
// "dropped", "missed on top", ... for records.
const char* PoseProblemKindName(PoseProblemKind kind);

// One problem of the executed result, measured in the physics state.
struct PoseProblem {
  PoseProblemKind kind = PoseProblemKind::kNoWorld;
  std::string object;      // display name
  std::string reference;   // display name (may be empty)
  double distance = 0.0;   // m: the miss, the shortfall or the excess
  Vec3 offset = Vec3::Zero();  // world, m: where the object is relative to where it should be
  std::string text;        // the sentence the operator says
};

// The scripted operator. Construct one per trial (the seed picks its words).
class ScriptedOperator : public dialogue::Operator {
 public:
  // `scene` and `scenario` must outlive the operator. `seed` seeds the template choices, per review
  // (SeedFor(seed, "operator/<scenario>/<tasks|poses>/<round>")): the same seed and review give the
  // same words, also after a resume or a rewind.
  ScriptedOperator(const sim::SceneModel& scene, const scenario::Scenario& scenario, std::uint64_t seed);

  // Checks a task list against the goal, the steps and the arms' reach on the table `world` (the
  // object positions decide which arm reaches what; null: the scenario's default layout); empty
  // when it is right.
  std::vector<TaskProblem> CheckTasks(const std::vector<vocab::SubTask>& tasks, const std::string& instruction,
                                      const sim::SceneState* world) const;
  // Measures the goal's predicates in `world` and says what is wrong; empty when the goal holds.
  std::vector<PoseProblem> CheckResult(const sim::SceneState& world, const motion::ExecutionReport* execution);

  // Approves the task list, or corrects its first problem in words.
  dialogue::OperatorAnswer ReviewTasks(const dialogue::TaskReview& review) override;
  // Approves the executed result, or says what is wrong with numbers and directions.
  dialogue::OperatorAnswer ReviewPoses(const dialogue::PoseReview& review) override;
  // e.g. "scripted(seed 7, beside=left_of next_to=left_of@0.09 in_front_of=in_front_of)".
  std::string Describe() const override;

  // The problems behind the last ReviewTasks answer (for records and tests).
  const std::vector<TaskProblem>& last_task_problems() const { return last_task_problems_; }
  // The problems behind the last ReviewPoses answer.
  const std::vector<PoseProblem>& last_pose_problems() const { return last_pose_problems_; }

 private:
  // The correction for one task problem, in the words of the phrase book.
  std::string Say(const TaskProblem& problem);
  // A template of `kind` chosen by the seeded generator, filled with `values`.
  std::string Say(const std::string& kind, const std::map<std::string, std::string>& values);
  // One of the phrase book's ways to say a relation before "the blue cube".
  std::string Rel(scenario::PredicateKind kind);
  // Where an object is against where it should be ("2.5 cm towards the arms and 1.0 cm to the
  // right"); `offset` = actual - wanted, world, m.
  std::string Where(const Vec3& offset);
  // One of the templates, chosen by the seeded generator.
  const std::string& Pick(const std::vector<std::string>& templates);
  // Seeds the generator for one review from the operator's seed, the stage and the round, so that
  // the same review (resumed or rewound) gets the same words.
  void Reseed(const char* stage, int round);
  // World position (m) of an object as the operator sees it on the table `world` (null: the
  // scenario's default layout).
  Vec3 SeenPosition(int object, const sim::SceneState* world) const;

  const sim::SceneModel& scene_;
  const scenario::Scenario& scenario_;
  const Phrasebook& book_;
  std::uint64_t seed_;
  std::mt19937_64 rng_;
  std::vector<TaskProblem> last_task_problems_;
  std::vector<PoseProblem> last_pose_problems_;
};

}  // namespace kecra::operators
