// Test helper: a chat model that replays a scripted list of answers (each computed when asked).
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "../motion/plan_helpers.hpp"
#include "kecra/llm/chat_model.hpp"
#include "kecra/llm/llm_error.hpp"
#include "kecra/motion/executor.hpp"
#include "kecra/motion/pose.hpp"
#include "kecra/scenario/scenario.hpp"

namespace kecra::agent::testing {

using Answer = std::function<std::string(const llm::ChatRequest&)>;

// Replays answers in order and keeps every request; throws when it runs out.
class ScriptedChatModel final : public llm::ChatModel {
 public:
  explicit ScriptedChatModel(std::deque<Answer> answers) : answers_(std::move(answers)) {}
  llm::ChatResponse Complete(const llm::ChatRequest& request) override {
    requests.push_back(request);
    if (answers_.empty()) throw llm::LlmError(llm::LlmErrorKind::kEmptyAnswer, "the scripted model has no more answers");
    Answer next = std::move(answers_.front());
    answers_.pop_front();
    llm::ChatResponse response;
    response.text = next(request);
    response.finish_reason = "stop";
    return response;
  }
  std::string Describe() const override { return "scripted"; }
  // The user message of request i (the last one).
  std::string UserPrompt(std::size_t i) const { return requests.at(i).messages.back().content; }
  std::vector<llm::ChatRequest> requests;

 private:
  std::deque<Answer> answers_;
};

// The default scenario's layout (seed 0), settled for 0.3 s: the world every agent test starts from.
inline std::unique_ptr<sim::SceneState> SettledWorld(const scenario::LoadedScenario& loaded) {
  auto world = std::make_unique<sim::SceneState>(*loaded.model);
  scenario::ApplyLayout(scenario::SampleLayout(loaded.scenario, *loaded.model, 0), *loaded.model, *world);
  world->StepFor(0.3);
  return world;
}

// A slip of the red cube from the right gripper while it is carried toward the blue cube (pose 3).
inline motion::SlipEvent RedSlipsWhileCarried(const sim::SceneModel& scene) {
  motion::SlipEvent slip;
  slip.object = *scene.FindObject("red_cube");
  slip.during_pose = 3;
  return slip;
}

// The seed of the scripted operator that reads the reviews in the resume and rewind tests.
inline constexpr std::uint64_t kReviewOperatorSeed = 17;

inline Answer Text(std::string text) {
  return [text](const llm::ChatRequest&) { return text; };
}

inline const char* kRedOnBlueTasks =
    R"({"tasks": [{"action": "pick", "object": "red cube", "arm": "right", "description": "pick up the red cube"},
                  {"action": "place", "object": "red cube", "arm": "right", "relation": "on_top", "reference": "blue cube", "description": "put it on the blue cube"}]})";

// Poses that move red onto blue from where they are in `world` now (what a model would read).
inline Answer RedOnBlueFromWorld(const sim::SceneModel& scene, const sim::SceneState& world) {
  return [&scene, &world](const llm::ChatRequest&) {
    const auto at = [&](const char* name) { return world.ObjectPose(*scene.FindObject(name)).position; };
    std::vector<motion::Pose> poses;
    kecra::testing::AppendPick(poses, scene, sim::ArmSide::kRight, at("red_cube"));
    kecra::testing::AppendPlace(poses, scene, sim::ArmSide::kRight, kecra::testing::OnTop(at("blue_cube")));
    return "{\"poses\": " + motion::FormatPoseList(poses) + "}";
  };
}

}  // namespace kecra::agent::testing
