// Goal predicates evaluated on the physics state (ground truth, never perception). Reasons
// state the measured numbers in cm (angles in degrees).
//
// Directions of the directional predicates, by frame (displacement d = subject − reference,
// projected onto the horizontal plane):
//   world:      left = +y, right = −y, in front = +x (away from the arms), behind = −x.
//   left_arm / right_arm: the same words along that arm's base-frame axes (x forward, y left).
//   camera:     left / right = −/+ the camera's x axis (image left / right); in front = toward
//               the camera, behind = away from it (along the horizontal viewing direction).
// A directional predicate holds when min ≤ d·u ≤ max along the direction u and
// |d·v| ≤ lateral_tolerance across it (v horizontal, perpendicular to u).
#pragma once

#include <string>
#include <vector>

#include "kecra/scenario/scenario.hpp"
#include "kecra/sim/scene.hpp"

namespace kecra::scenario {

// Outcome of one predicate.
struct PredicateResult {
  bool holds = false;
  std::string reason;  // e.g. "red cube is 3.1 cm from blue cube's top centre, tolerance 1.5 cm"
};

// Outcome of a whole goal.
struct GoalResult {
  std::vector<PredicateResult> results;  // one per predicate, in goal order
  bool all_hold = true;
  // The reasons of the failing predicates, one per line (empty when all hold).
  std::string Summary() const;
};

// Object `a` rests on top of `b`: a's centre within `tolerance` (horizontal, m) of b's top
// centre and a's bottom within `vertical_tolerance` (m) of b's top face.
PredicateResult OnTop(const sim::SceneModel& scene, const sim::SceneState& state, int a, int b,
                      double tolerance, double vertical_tolerance);

// Object `a` lies in `direction` (kLeftOf, kRightOf, kInFrontOf or kBehind) of `b` in `frame`,
// at a distance in [min, max] (m) along it and within lateral_tolerance (m) across it.
PredicateResult Directional(const sim::SceneModel& scene, const sim::SceneState& state,
                            PredicateKind direction, Frame frame, int a, int b, double min,
                            double max, double lateral_tolerance);

// Object `a`'s centre is within `tolerance` (m) of the world-frame point `position` (m).
PredicateResult At(const sim::SceneModel& scene, const sim::SceneState& state, int a,
                   const Vec3& position, double tolerance);

// Objects form a stack, bottom first: each rests on top of the one before (OnTop).
PredicateResult Stacked(const sim::SceneModel& scene, const sim::SceneState& state,
                        const std::vector<int>& objects, double tolerance,
                        double vertical_tolerance);

// Object `a`'s z axis is within `tolerance` (rad) of world z.
PredicateResult Upright(const sim::SceneModel& scene, const sim::SceneState& state, int a,
                        double tolerance);

// Object `a` rests on the table: its bottom within `tolerance` (m) of the table top and its
// centre inside the table top's extent (so not dropped to the floor).
PredicateResult OnTable(const sim::SceneModel& scene, const sim::SceneState& state, int a,
                        double tolerance);

// Evaluates one predicate (names resolved through scene.FindObject). Throws InputError for an
// object name the scene lacks.
PredicateResult EvaluatePredicate(const Predicate& predicate, const sim::SceneModel& scene,
                                  const sim::SceneState& state);

// Evaluates every predicate of a goal on the current state (call state.Forward() after edits).
GoalResult EvaluateGoal(const std::vector<Predicate>& goal, const sim::SceneModel& scene,
                        const sim::SceneState& state);

}  // namespace kecra::scenario
