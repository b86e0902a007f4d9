// Wall and simulated time of a pick-and-place and of a handover sequence, physics steps per second
// during execution next to a bare mj_step loop, and the share of time outside mj_step (IK,
// control, grasp checks). Usage: manipulation_bench [repeats]
#include <cstdlib>
#include <iomanip>
#include <iostream>

#include "../tests/motion/plan_helpers.hpp"
#include "bench_context.hpp"
#include "kecra/motion/executor.hpp"

namespace kecra::bench {
namespace {

struct Figures {
  double wall = 0, sim = 0, steps_per_second = 0, outside_step_share = 0;
};

Figures Measure(const sim::SceneModel& scene, bool handover) {
  sim::SceneState state(scene);
  state.StepFor(0.3);
  const auto position = [&](const char* name) { return state.ObjectPose(*scene.FindObject(name)).position; };
  std::vector<motion::Pose> poses;
  if (handover) {
    testing::AppendHandover(poses, scene, sim::ArmSide::kRight, position("red_cube"), Vec3(0.35, 0, 1.15));
    testing::AppendPlace(poses, scene, sim::ArmSide::kLeft, testing::OnTop(position("purple_cube")));
  } else {
    testing::AppendPick(poses, scene, sim::ArmSide::kRight, position("red_cube"));
    testing::AppendPlace(poses, scene, sim::ArmSide::kRight, testing::OnTop(position("blue_cube")));
  }
  motion::Executor executor(scene);
  const motion::ExecutionReport report = executor.Execute(state, poses);
  if (!report.ok()) std::cerr << report.Summary();
  return {report.wall_seconds, report.sim_seconds, report.steps / report.wall_seconds,
          1.0 - report.step_wall_seconds / report.wall_seconds};
}

}  // namespace
}  // namespace kecra::bench

int main(int argc, char** argv) {
  using namespace kecra;
  using namespace kecra::bench;
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  PrintContext("manipulation_bench");
  auto scene = sim::SceneModel::LoadDefault();
  std::vector<double> bare;
  for (int r = 0; r < repeats; ++r) bare.push_back(BareStepsPerSecond(*scene));
  const double bare_rate = Median(bare);
  std::cout << std::fixed << std::setprecision(0) << "bare mj_step: " << bare_rate << " steps/s\n";
  for (bool handover : {false, true}) {
    std::vector<double> wall, sim, rate, share;
    for (int r = 0; r < repeats; ++r) {
      const Figures f = Measure(*scene, handover);
      wall.push_back(f.wall), sim.push_back(f.sim), rate.push_back(f.steps_per_second), share.push_back(f.outside_step_share);
    }
    std::cout << std::setprecision(2) << (handover ? "handover + place" : "pick-and-place") << ": wall "
              << Median(wall) << " s, simulated " << Median(sim) << " s, " << std::setprecision(0) << Median(rate)
              << " steps/s (" << std::setprecision(2) << Median(rate) / bare_rate << "x bare), outside mj_step "
              << std::setprecision(1) << 100 * Median(share) << "%\n";
  }
  return 0;
}
