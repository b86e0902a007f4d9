#include "kecra/harness/step_monitor.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "kecra/core/text.hpp"
#include "kecra/motion/grasp.hpp"
#include "kecra/scenario/predicates.hpp"

namespace kecra::harness {

StepMonitor::StepMonitor(const scenario::Scenario& scenario, const sim::SceneModel& scene) : scenario_(scenario), scene_(scene) {}

void StepMonitor::Observe(const sim::SceneState& world) {
  if (done_times_.size() == scenario_.steps.size()) return;
  // A step is done when it holds with its objects let go: an object carried past the right spot
  // does not count.
  std::vector<std::string> held;
  for (const sim::ArmSide arm : sim::kArmSides) {
    if (const auto object = motion::GraspedObject(world, arm)) held.push_back(scene_.objects()[static_cast<std::size_t>(*object)].name);
  }
  const auto is_held = [&](const std::string& name) { return std::find(held.begin(), held.end(), name) != held.end(); };
  while (done_times_.size() < scenario_.steps.size()) {
    for (const scenario::Predicate& p : scenario_.steps[done_times_.size()].predicates) {
      if (is_held(p.reference) || std::any_of(p.objects.begin(), p.objects.end(), is_held)) return;
      if (!scenario::EvaluatePredicate(p, scene_, world).holds) return;
    }
    done_times_.push_back(world.time());
  }
}

std::vector<GoalVerdict> StepMonitor::Verdicts() const {
  std::vector<GoalVerdict> out;
  const std::size_t n = scenario_.steps.size();
  for (std::size_t k = 0; k < n; ++k) {
    std::vector<std::string> what;
    for (const scenario::Predicate& p : scenario_.steps[k].predicates) what.push_back(p.Describe());
    GoalVerdict v;
    v.predicate = "step " + std::to_string(k + 1) + " of " + std::to_string(n) + ": " + Join(what, " and ");
    v.holds = k < done_times_.size();
    std::ostringstream reason;
    if (v.holds) {
      reason << "step " << k + 1 << " done at t = " << std::fixed << std::setprecision(2) << done_times_[k] << " s";
    } else if (k == done_times_.size()) {
      reason << "step " << k + 1 << " never held" << (k == 0 ? "" : " after step " + std::to_string(k) + " was done");
    } else {
      reason << "step " << k + 1 << " waits for step " << done_times_.size() + 1;
    }
    v.reason = reason.str();
    out.push_back(v);
  }
  return out;
}

}  // namespace kecra::harness
