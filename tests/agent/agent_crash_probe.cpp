// Runs an episode on the checkpoint file given as argv[1] (the red cube slips while it is carried)
// and kills itself (SIGKILL) when the operator is asked at Confirm Poses: a process dying in the
// middle of an episode. The review it was shown is written to argv[2] first, so that the test can
// compare it with what a resumed thread shows.
#include <csignal>
#include <fstream>
#include <iostream>

#include "kecra/agent/agent.hpp"
#include "kecra/graph/checkpointer.hpp"
#include "kecra/operators/scripted_operator.hpp"
#include "scripted_chat.hpp"

namespace {

class DieAtConfirmPoses final : public kecra::dialogue::Operator {
 public:
  DieAtConfirmPoses(kecra::dialogue::Operator& inner, const char* review_file) : inner_(inner), review_file_(review_file) {}
  kecra::dialogue::OperatorAnswer ReviewTasks(const kecra::dialogue::TaskReview& review) override {
    return inner_.ReviewTasks(review);
  }
  kecra::dialogue::OperatorAnswer ReviewPoses(const kecra::dialogue::PoseReview& review) override {
    std::ofstream(review_file_) << kecra::dialogue::FormatPoseReview(review);
    std::raise(SIGKILL);
    return kecra::dialogue::OperatorAnswer::Approve();
  }
  std::string Describe() const override { return "dies at confirm poses"; }

 private:
  kecra::dialogue::Operator& inner_;
  const char* review_file_;
};

}  // namespace

int main(int argc, char** argv) {
  using namespace kecra;
  if (argc != 3) return 2;
  auto loaded = scenario::LoadScenarioWithModel(scenario::ScenarioPath("default"));
  auto world = agent::testing::SettledWorld(loaded);
  auto renderer = render::Renderer::Create(*loaded.model, {640, 360});
  auto perceiver = perception::Perceiver::CreateDefault();
  graph::Checkpointer checkpoints(argv[1]);
  agent::testing::ScriptedChatModel chat({agent::testing::Text(agent::testing::kRedOnBlueTasks),
                                          agent::testing::RedOnBlueFromWorld(*loaded.model, *world)});
  agent::AgentParts parts{loaded.model.get(), world.get(), renderer.get(), perceiver.get(), &chat, &checkpoints, nullptr,
                          {agent::testing::RedSlipsWhileCarried(*loaded.model)}};
  agent::AgentConfig config;
  config.queries = {"red cube", "blue cube", "green cube", "purple cube"};
  agent::KecraAgent agent(parts, config, agent::PromptLibrary::LoadDefault());
  operators::ScriptedOperator scripted(*loaded.model, loaded.scenario, agent::testing::kReviewOperatorSeed);
  DieAtConfirmPoses op(scripted, argv[2]);
  agent.RunEpisode("crash", "put the red cube on the blue cube", op);
  std::cerr << "the probe was meant to die\n";
  return 1;
}
