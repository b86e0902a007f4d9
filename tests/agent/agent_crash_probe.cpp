// Runs an episode on the checkpoint file given as argv[1] and kills itself (SIGKILL) when the
// operator is asked at Confirm Poses: a process dying in the middle of an episode.
#include <csignal>
#include <iostream>

#include "kecra/agent/agent.hpp"
#include "kecra/graph/checkpointer.hpp"
#include "scripted_chat.hpp"

namespace {

class DieAtConfirmPoses final : public kecra::agent::Operator {
 public:
  kecra::agent::OperatorAnswer ReviewTasks(const kecra::agent::TaskReview&) override {
    return kecra::agent::OperatorAnswer::Approve();
  }
  kecra::agent::OperatorAnswer ReviewPoses(const kecra::agent::PoseReview&) override {
    std::raise(SIGKILL);
    return kecra::agent::OperatorAnswer::Approve();
  }
  std::string Describe() const override { return "dies at confirm poses"; }
};

}  // namespace

int main(int argc, char** argv) {
  using namespace kecra;
  if (argc != 2) return 2;
  auto loaded = scenario::LoadScenarioWithModel(scenario::ScenarioPath("default"));
  sim::SceneState world(*loaded.model);
  world.StepFor(0.3);
  auto renderer = render::Renderer::Create(*loaded.model, {640, 360});
  auto perceiver = perception::Perceiver::CreateDefault();
  graph::Checkpointer checkpoints(argv[1]);
  agent::testing::ScriptedChatModel chat({agent::testing::Text(
      R"({"tasks": [{"action": "pick", "object": "red cube", "arm": "right"}, {"action": "place", "object": "red cube", "arm": "right", "relation": "on_top", "reference": "blue cube"}]})"),
                                          agent::testing::RedOnBlueFromWorld(*loaded.model, world)});
  agent::AgentParts parts{loaded.model.get(), &world, renderer.get(), perceiver.get(), &chat, &checkpoints, nullptr,
                          &loaded.scenario.goal, {}};
  agent::AgentConfig config;
  config.queries = {"red cube", "blue cube", "green cube", "purple cube"};
  agent::KecraAgent agent(parts, config, agent::PromptLibrary::LoadDefault());
  DieAtConfirmPoses op;
  agent.RunEpisode("crash", "put the red cube on the blue cube", op);
  std::cerr << "the probe was meant to die\n";
  return 1;
}
