// Step-by-step judging of a multi-step family: step k counts as done at the first observed moment
// at which all its predicates hold with none of their objects in a gripper, after step k-1 was
// done. The harness observes the world at
// every executor frame (30 Hz during execution, so after every gripper release), at every review
// and at the end; a trial whose steps were not all done in order does not meet its goal, even when
// the final state does.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "kecra/harness/trial_result.hpp"
#include "kecra/scenario/scenario.hpp"
#include "kecra/sim/scene.hpp"

namespace kecra::harness {

class StepMonitor {
 public:
  // `scenario` and `scene` must outlive the monitor. A scenario without steps has nothing to watch.
  StepMonitor(const scenario::Scenario& scenario, const sim::SceneModel& scene);

  // Looks at the world now: marks done every next step whose predicates all hold.
  void Observe(const sim::SceneState& world);
  // Steps done so far, in order.
  std::size_t done() const { return done_times_.size(); }
  // True when there are no steps or every step was done in order.
  bool AllDone() const { return done_times_.size() == scenario_.steps.size(); }
  // One verdict per step: "step 1 of 2: green cube on top of blue cube (...)", done or not, with
  // when (simulated s) or which step it waited for.
  std::vector<GoalVerdict> Verdicts() const;

 private:
  const scenario::Scenario& scenario_;
  const sim::SceneModel& scene_;
  std::vector<double> done_times_;  // simulated time each step was first seen done, s
};

}  // namespace kecra::harness
