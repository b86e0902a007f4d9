// Test fixture: the real scene, renderer, perception and executor under the agent, with a chat
// model that replays a scripted list of answers (each computed when it is asked for). The agent
// never sees the scenario: the tests judge the physics themselves.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <deque>
#include <filesystem>
#include <functional>

#include "scripted_chat.hpp"
#include "kecra/agent/agent.hpp"
#include "kecra/graph/checkpointer.hpp"
#include "kecra/operators/scripted_answers.hpp"

namespace kecra::agent::testing {

class AgentTest : public ::testing::Test {
 protected:
  void SetUp() override {
    loaded_ = scenario::LoadScenarioWithModel(scenario::ScenarioPath("default"));
    world_ = SettledWorld(loaded_);
    renderer_ = render::Renderer::Create(*loaded_.model, {640, 360});
    perceiver_ = perception::Perceiver::CreateDefault();
    db_path_ = std::filesystem::temp_directory_path() /
               ("kecra_agent_test_" + std::to_string(::getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".db");
    std::filesystem::remove(db_path_);
    checkpoints_ = std::make_unique<graph::Checkpointer>(db_path_);
  }
  void TearDown() override {
    checkpoints_.reset();
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(db_path_.string() + suffix);
  }

  Answer RedOnBluePoses() { return RedOnBlueFromWorld(*loaded_.model, *world_); }

  Vec3 Position(const char* name) const { return world_->ObjectPose(*loaded_.model->FindObject(name)).position; }

  // An agent over the fixture's world; `store` defaults to the fixture's checkpoint database.
  std::unique_ptr<KecraAgent> MakeAgent(llm::ChatModel& chat, AgentMode mode = AgentMode::kKecra,
                                        std::vector<motion::SlipEvent> slips = {}, graph::Checkpointer* store = nullptr) {
    AgentParts parts;
    parts.scene = loaded_.model.get();
    parts.world = world_.get();
    parts.renderer = renderer_.get();
    parts.perceiver = perceiver_.get();
    parts.chat = &chat;
    parts.checkpoints = store ? store : checkpoints_.get();
    parts.slips = std::move(slips);
    AgentConfig config;
    config.mode = mode;
    config.queries = {"red cube", "blue cube", "green cube", "purple cube"};
    return std::make_unique<KecraAgent>(std::move(parts), config, PromptLibrary::LoadDefault());
  }

  scenario::LoadedScenario loaded_;
  std::unique_ptr<sim::SceneState> world_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<perception::Perceiver> perceiver_;
  std::filesystem::path db_path_;
  std::unique_ptr<graph::Checkpointer> checkpoints_;
};

}  // namespace kecra::agent::testing
