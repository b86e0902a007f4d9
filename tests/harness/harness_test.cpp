// The trial harness: a Table 1 trial end to end (the reference planner, rendered perception,
// physics, the scripted operator), judged from outside the agent; a trial that throws is a crash
// record and the next trial still runs; an earlier thread of the same trial is refused, resumed
// or restarted as asked.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>

#include "kecra/core/error.hpp"
#include "kecra/core/stable_hash.hpp"
#include "kecra/harness/trial.hpp"
#include "kecra/memory/episode_memory.hpp"
#include "kecra/planner/reference_planner.hpp"

namespace kecra::harness {
namespace {

namespace fs = std::filesystem;

// Counts the calls of the chat model it wraps; throws std::runtime_error instead when `explode`.
class CountingChat final : public llm::ChatModel {
 public:
  explicit CountingChat(std::unique_ptr<llm::ChatModel> inner) : inner_(std::move(inner)) {}
  llm::ChatResponse Complete(const llm::ChatRequest& request) override {
    ++calls;
    if (explode) throw std::runtime_error("the model's process died");
    return inner_->Complete(request);
  }
  std::string Describe() const override { return "counting(" + inner_->Describe() + ")"; }
  int calls = 0;
  bool explode = false;

 private:
  std::unique_ptr<llm::ChatModel> inner_;
};

class HarnessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    db_ = fs::temp_directory_path() / ("kecra_harness_test_" + std::to_string(::getpid()) + "_" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".db");
    fs::remove(db_);
    auto scene = sim::SceneModel::LoadDefault();
    families_ = scenario::LoadCategory(scenario::CategoryDir(scenario::Category::kSingleArm), *scene);
    auto chat = std::make_unique<CountingChat>(planner::MakeReferencePlanner(1));
    chat_ = chat.get();
    bench_ = std::make_unique<Workbench>(std::move(scene), ChatBackend::Wrap(std::move(chat), planner::kReferencePlannerModel, 1), db_);
  }
  void TearDown() override {
    bench_.reset();
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(db_.string() + suffix);
  }
  TrialRequest Request(int index) {
    TrialRequest request;
    request.spec = scenario::SelectTrial(families_, index, 2025);
    request.operator_seed = SeedFor(2025, request.spec.label);
    return request;
  }

  fs::path db_;
  std::vector<scenario::Scenario> families_;
  CountingChat* chat_ = nullptr;
  std::unique_ptr<Workbench> bench_;
};

TEST_F(HarnessTest, ATableOneTrialIsJudgedOnThePhysicsStateAfterTheEpisode) {
  const TrialRequest request = Request(0);  // sa_01: red cube on the blue cube
  const TrialResult r = RunTrial(*bench_, request, CellOptions{});
  ASSERT_EQ(r.status, TrialStatus::kSuccess) << r.detail;
  EXPECT_EQ(r.episode_status, "approved");
  EXPECT_EQ(r.label, request.spec.label);
  EXPECT_EQ(r.thread_id, request.spec.label);
  EXPECT_EQ(r.category, "single_arm");
  EXPECT_GE(r.steps, 4);
  EXPECT_EQ(r.llm_calls, chat_->calls);
  EXPECT_GT(r.prompt_tokens, 0);
  ASSERT_FALSE(r.verdicts.empty());
  for (const auto& verdict : r.verdicts) EXPECT_TRUE(verdict.holds) << verdict.predicate << ": " << verdict.reason;
  ASSERT_FALSE(r.dialogue.empty());
  EXPECT_EQ(r.dialogue.front().speaker, "operator");
  EXPECT_EQ(r.dialogue.front().text, request.spec.instruction);
  EXPECT_EQ(r.dialogue.back().text, "approve");
  EXPECT_GE(r.perception.objects.size(), 4u);  // the four cubes, and a distractor if one was drawn
  for (const ObjectCheck& object : r.perception.objects) {
    if (object.query.find("cube") != std::string::npos) {
      EXPECT_TRUE(object.correct) << object.query;
    }
  }
  EXPECT_LT(r.perception.max_position_error_m, 0.02);
  EXPECT_GT(r.timings.total_s, 0.0);
  EXPECT_GT(r.timings.sim_s, 0.0);
  // The record survives its codec whole (the suite runner stores it).
  const nlohmann::json j = r;
  EXPECT_EQ(nlohmann::json(nlohmann::json::parse(j.dump()).get<TrialResult>()), j);
}

TEST_F(HarnessTest, AnApprovedEpisodeWhoseGoalDoesNotHoldIsGoalNotMet) {
  const TrialRequest request = Request(0);
  Cell cell(*bench_, *request.spec.scenario, request.spec.layout_seed, CellOptions{});
  agent::EpisodeResult approved;
  approved.status = agent::EpisodeStatus::kApproved;
  const Judgement untouched = JudgeEpisode(cell, approved);  // nothing moved: the red cube is not on the blue one
  EXPECT_EQ(untouched.status, TrialStatus::kGoalNotMet);
  ASSERT_FALSE(untouched.verdicts.empty());
  EXPECT_FALSE(untouched.verdicts.front().holds);
  EXPECT_NE(untouched.detail.find("red cube"), std::string::npos) << untouched.detail;
  agent::EpisodeResult capped;
  capped.status = agent::EpisodeStatus::kStepCap;
  capped.detail = "step cap reached at Confirm Tasks";
  const Judgement cap = JudgeEpisode(cell, capped);
  EXPECT_EQ(cap.status, TrialStatus::kStepCap);
  EXPECT_EQ(cap.detail, "step cap reached at Confirm Tasks");
}

TEST_F(HarnessTest, ATrialThatThrowsIsACrashRecordAndTheNextTrialRuns) {
  chat_->explode = true;
  const TrialResult crashed = RunTrial(*bench_, Request(1), CellOptions{});
  EXPECT_EQ(crashed.status, TrialStatus::kCrash);
  EXPECT_NE(crashed.detail.find("the model's process died"), std::string::npos) << crashed.detail;
  EXPECT_STREQ(TrialStatusName(crashed.status), "crash");
  chat_->explode = false;
  EXPECT_EQ(RunTrial(*bench_, Request(0), CellOptions{}).status, TrialStatus::kSuccess);
}

TEST_F(HarnessTest, AnEarlierThreadOfTheSameTrialIsRefusedResumedOrRestarted) {
  TrialRequest request = Request(0);
  const TrialResult first = RunTrial(*bench_, request, CellOptions{});
  ASSERT_EQ(first.status, TrialStatus::kSuccess) << first.detail;
  try {
    RunTrial(*bench_, request, CellOptions{});
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("already has a thread"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(request.spec.label), std::string::npos) << e.what();
  }
  // Resuming an ended thread asks the model nothing and judges the restored world again.
  const int calls = chat_->calls;
  request.existing = ExistingThread::kResume;
  const TrialResult resumed = RunTrial(*bench_, request, CellOptions{});
  EXPECT_EQ(resumed.status, TrialStatus::kSuccess) << resumed.detail;
  EXPECT_EQ(chat_->calls, calls);
  EXPECT_EQ(resumed.steps, first.steps);
  request.existing = ExistingThread::kRestart;
  const TrialResult again = RunTrial(*bench_, request, CellOptions{});
  EXPECT_EQ(again.thread_id, request.spec.label + "#2");
  EXPECT_EQ(again.status, first.status);
  EXPECT_EQ(again.steps, first.steps);
  EXPECT_GT(chat_->calls, calls);
}

// The same trial, step for step: status, steps, fixes and every line of the dialogue.
void ExpectSameTrial(const TrialResult& a, const TrialResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.fixes, b.fixes);
  ASSERT_EQ(a.dialogue.size(), b.dialogue.size());
  for (std::size_t i = 0; i < a.dialogue.size(); ++i) {
    EXPECT_EQ(a.dialogue[i].speaker, b.dialogue[i].speaker) << i;
    EXPECT_EQ(a.dialogue[i].text, b.dialogue[i].text) << i;
  }
}

TEST_F(HarnessTest, AFreshMemoryStartsAsNoKgAndTheNextTrialRetrievesTheFirstEpisode) {
  auto memory = memory::OpenMemory(memory::MemorySettings{}, bench_->chat().embedder());
  CellOptions kecra;
  kecra.memory = memory.get();
  CellOptions no_kg = kecra;  // the same memory handed over: the mode alone keeps it out
  no_kg.mode = agent::AgentMode::kNoKg;

  const TrialResult plain = RunTrial(*bench_, Request(0), no_kg);
  EXPECT_TRUE(plain.retrievals.empty());
  EXPECT_EQ(memory->graph().Stats().nodes, 0) << "no-kg wrote to the graph";
  TrialRequest again = Request(0);
  again.existing = ExistingThread::kRestart;  // the same trial, on thread "<label>#2"
  const TrialResult first = RunTrial(*bench_, again, kecra);
  ASSERT_EQ(first.retrievals.size(), 1u);  // Plan Tasks asked; nothing was there
  EXPECT_EQ(first.retrievals.front().point, agent::RetrievalPoint::kPlanTasks);
  EXPECT_EQ(first.retrievals.front().query, Request(0).spec.instruction);
  EXPECT_TRUE(first.retrievals.front().hits.empty());
  ExpectSameTrial(first, plain);
  ASSERT_EQ(memory->graph().Nodes("Episode").size(), 1u);

  // The same family on its next instruction and layout: the first episode is an example.
  const int next = static_cast<int>(families_.size());
  const TrialResult second = RunTrial(*bench_, Request(next), kecra);
  ASSERT_FALSE(second.retrievals.empty());
  ASSERT_FALSE(second.retrievals.front().hits.empty()) << second.retrievals.front().query;
  const agent::RetrievalHit& hit = second.retrievals.front().hits.front();
  EXPECT_EQ(hit.key, memory->graph().Nodes("Episode").front().key + "/instruction");
  EXPECT_EQ(hit.text, Request(0).spec.instruction);
  EXPECT_GE(hit.similarity, memory->options().floor);
  EXPECT_NE(second.retrievals.front().examples.find("Tasks: "), std::string::npos);
  EXPECT_EQ(memory->graph().Nodes("Episode").size(), 2u);
  // The record carries the retrievals through its codec.
  const nlohmann::json j = second;
  EXPECT_EQ(j.at("retrievals").at(0).at("hits").at(0).at("key"), hit.key);
}

}  // namespace
}  // namespace kecra::harness
