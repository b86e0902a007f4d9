// Running graphs: routes, interrupts, the step cap, checkpoints after every step, rewind to a new
// branch with the world restored, errors, and recovery after the process was killed.
#include "kecra/graph/runner.hpp"

#include <sys/wait.h>

#include <cstdlib>

#include <gtest/gtest.h>

#include "kecra/core/error.hpp"
#include "test_graphs.hpp"
#include "test_support.hpp"

namespace kecra::graph {
namespace {

using testing::ConfirmGraph;
using testing::CounterGraph;
using testing::FakeWorld;
using testing::FreshTempDir;

std::vector<std::string> Nodes(const std::vector<CheckpointInfo>& history) {
  std::vector<std::string> nodes;
  for (const CheckpointInfo& info : history) nodes.push_back(info.node);
  return nodes;
}

TEST(Runner, RunsToTheEndWithOneCheckpointPerStepInAChain) {
  FakeWorld world;
  const StateGraph graph = CounterGraph(&world, 3);
  Checkpointer store(":memory:");
  Runner runner(graph, store, &world, 50);
  const RunOutcome outcome = runner.Start("t1", nlohmann::json::object());
  EXPECT_EQ(outcome.status, RunStatus::kEnded);
  EXPECT_EQ(outcome.node, kEnd);
  EXPECT_EQ(outcome.state["counter"], 3);
  EXPECT_EQ(outcome.state["finished"], true);
  EXPECT_EQ(outcome.state["trace"], (nlohmann::json{"count", "count", "count", "finish"}));
  EXPECT_EQ(outcome.steps_taken, 4);
  EXPECT_EQ(outcome.step_count, 4);

  // The initial checkpoint plus one per step, each the child of the one before.
  const std::vector<CheckpointInfo> history = store.History("t1");
  ASSERT_EQ(history.size(), 5u);
  EXPECT_EQ(Nodes(history), (std::vector<std::string>{"count", "count", "count", "finish", kEnd}));
  EXPECT_FALSE(history[0].parent_id.has_value());
  for (std::size_t i = 1; i < history.size(); ++i) {
    EXPECT_EQ(history[i].parent_id, history[i - 1].checkpoint_id);
    EXPECT_EQ(history[i].step_count, static_cast<int>(i));
    // One node ran per step: the trace grows by exactly one entry per checkpoint.
    EXPECT_EQ(store.Get(history[i].checkpoint_id).state["trace"].size(), i);
  }
  EXPECT_EQ(history.back().status, CheckpointStatus::kEnded);
  EXPECT_EQ(history.back().checkpoint_id, outcome.checkpoint_id);
  EXPECT_EQ(store.Get(history[2].checkpoint_id).world_snapshot, std::string("world:2"));
}

TEST(Runner, InterruptsReturnControlAndResumeWithTheAnswer) {
  const StateGraph graph = ConfirmGraph(nullptr);
  Checkpointer store(":memory:");
  Runner runner(graph, store, nullptr, 50);
  RunOutcome outcome = runner.Start("t1", nlohmann::json::object());
  ASSERT_EQ(outcome.status, RunStatus::kInterrupted);
  EXPECT_EQ(outcome.node, "confirm");
  EXPECT_EQ(outcome.interrupt, (nlohmann::json{{"tasks", "plan 1 "}}));
  const Checkpoint paused = store.Get(outcome.checkpoint_id);
  EXPECT_EQ(paused.info.status, CheckpointStatus::kInterrupted);
  EXPECT_EQ(paused.interrupt, outcome.interrupt);
  EXPECT_FALSE(paused.world_snapshot.has_value());

  outcome = runner.Resume("t1", "stack red on blue");
  ASSERT_EQ(outcome.status, RunStatus::kInterrupted);
  EXPECT_EQ(outcome.interrupt["tasks"], "plan 2 stack red on blue");

  outcome = runner.Resume("t1", "approve");
  EXPECT_EQ(outcome.status, RunStatus::kEnded);
  EXPECT_EQ(outcome.state["trace"], (nlohmann::json{"plan", "confirm?", "confirm:stack red on blue", "plan",
                                                    "confirm?", "confirm:approve", "execute"}));
  EXPECT_EQ(outcome.step_count, 7);
  KECRA_EXPECT_THROW_WITH(runner.Resume("t1", "approve"), InputError, "thread 't1'", "not waiting",
                          "ended");
}

TEST(Runner, AnUnknownRouteAtRunTimeNamesNodeAndRouteAndKeepsTheLastCheckpoint) {
  StateGraph graph;
  graph.AddNode(
      "plan", [](nlohmann::json& state, const nlohmann::json*) { state["x"] = 1; return NodeResult::Goto("nowhere"); },
      {kEnd});
  graph.SetEntry("plan");
  Checkpointer store(":memory:");
  Runner runner(graph, store, nullptr, 10);
  KECRA_EXPECT_THROW_WITH(runner.Start("t1", nlohmann::json::object()), GraphError, "'plan'", "'nowhere'");
  const std::vector<CheckpointInfo> history = store.History("t1");
  ASSERT_EQ(history.size(), 1u);
  EXPECT_EQ(history[0].node, "plan");
  EXPECT_EQ(store.Latest("t1").state, nlohmann::json::object());
}

TEST(Runner, TheStepCapStopsALoopingGraph) {
  StateGraph graph;
  graph.AddNode(
      "spin",
      [](nlohmann::json& state, const nlohmann::json*) {
        state["spins"] = state.value("spins", 0) + 1;
        return NodeResult::Goto("spin");
      },
      {"spin", kEnd});
  graph.SetEntry("spin");
  Checkpointer store(":memory:");
  Runner runner(graph, store, nullptr, 4);
  const RunOutcome outcome = runner.Start("t1", nlohmann::json::object());
  EXPECT_EQ(outcome.status, RunStatus::kStepCap);
  EXPECT_EQ(outcome.steps_taken, 4);
  EXPECT_EQ(outcome.step_count, 4);
  EXPECT_EQ(outcome.state["spins"], 4);
  EXPECT_EQ(outcome.node, "spin");
  EXPECT_EQ(store.Latest("t1").info.status, CheckpointStatus::kStepCap);
  EXPECT_EQ(store.History("t1").size(), 5u);
  // Continuing a capped thread runs nothing.
  const RunOutcome again = runner.Continue("t1");
  EXPECT_EQ(again.status, RunStatus::kStepCap);
  EXPECT_EQ(again.steps_taken, 0);
  EXPECT_EQ(store.History("t1").size(), 5u);
  KECRA_EXPECT_THROW_WITH(Runner(graph, store, nullptr, 0), InputError, "step cap", "0");
}

TEST(Runner, TheStepCapCountsTheWholeBranchAcrossResumes) {
  const StateGraph graph = ConfirmGraph(nullptr);
  Checkpointer store(":memory:");
  Runner runner(graph, store, nullptr, 5);
  EXPECT_EQ(runner.Start("t1", nlohmann::json::object()).status, RunStatus::kInterrupted);  // 2 steps
  EXPECT_EQ(runner.Resume("t1", "again").status, RunStatus::kInterrupted);                // 5 steps
  const RunOutcome capped = runner.Resume("t1", "approve");
  EXPECT_EQ(capped.status, RunStatus::kStepCap);
  EXPECT_EQ(capped.steps_taken, 0);
  EXPECT_EQ(capped.step_count, 5);
  EXPECT_EQ(capped.node, "confirm");
}

TEST(Runner, RewindCreatesANewBranchAndRestoresTheWorldSavedThere) {
  FakeWorld world;
  const StateGraph graph = ConfirmGraph(&world);
  Checkpointer store(":memory:");
  Runner runner(graph, store, &world, 50);
  world.value = "cubes apart";
  const RunOutcome first_pause = runner.Start("t1", nlohmann::json::object());
  ASSERT_EQ(first_pause.status, RunStatus::kInterrupted);
  const RunOutcome done = runner.Resume("t1", "approve");
  ASSERT_EQ(done.status, RunStatus::kEnded);
  EXPECT_EQ(world.value, "executed plan 1 ");

  std::vector<std::string> old_rows;
  for (const CheckpointInfo& info : store.History("t1")) old_rows.push_back(store.Get(info.checkpoint_id).state.dump());
  world.restored.clear();

  const nlohmann::json correction = "put red on green";
  const RunOutcome branch_pause = runner.ResumeFrom(first_pause.checkpoint_id, &correction);
  ASSERT_EQ(world.restored.size(), 1u);
  EXPECT_EQ(world.restored[0], "world:cubes apart");  // the bytes saved at the rewound checkpoint
  ASSERT_EQ(branch_pause.status, RunStatus::kInterrupted);
  EXPECT_EQ(branch_pause.interrupt["tasks"], "plan 2 put red on green");
  const RunOutcome branch_done = runner.Resume("t1", "approve");
  ASSERT_EQ(branch_done.status, RunStatus::kEnded);
  EXPECT_EQ(world.value, "executed plan 2 put red on green");

  // Both branches are in the history; the new one descends from the rewound checkpoint.
  const std::vector<CheckpointInfo> history = store.History("t1");
  ASSERT_EQ(history.size(), old_rows.size() + 5);
  for (std::size_t i = 0; i < old_rows.size(); ++i) {
    EXPECT_EQ(store.Get(history[i].checkpoint_id).state.dump(), old_rows[i]) << "row " << i << " changed";
  }
  EXPECT_EQ(history[old_rows.size()].parent_id, first_pause.checkpoint_id);
  const std::vector<std::int64_t> lineage = store.Lineage(branch_done.checkpoint_id);
  EXPECT_NE(std::find(lineage.begin(), lineage.end(), first_pause.checkpoint_id), lineage.end());
  EXPECT_EQ(std::find(lineage.begin(), lineage.end(), done.checkpoint_id), lineage.end());
  EXPECT_EQ(store.Latest("t1").info.checkpoint_id, branch_done.checkpoint_id);
  EXPECT_EQ(branch_done.step_count, 7);  // 2 before the rewind point, then confirm, plan, confirm x2, execute

  // Rewinding to an ended checkpoint returns it as is and restores its world.
  const RunOutcome old_end = runner.ResumeFrom(done.checkpoint_id, nullptr);
  EXPECT_EQ(old_end.status, RunStatus::kEnded);
  EXPECT_EQ(old_end.steps_taken, 0);
  EXPECT_EQ(world.value, "executed plan 1 ");
}

TEST(Runner, ANodeExceptionPropagatesAfterThePreviousCheckpointIsStored) {
  bool fail = true;
  StateGraph graph;
  graph.AddNode("a", [](nlohmann::json& state, const nlohmann::json*) { state["a"] = 1; return NodeResult::Goto("b"); },
                {"b"});
  graph.AddNode(
      "b",
      [&fail](nlohmann::json& state, const nlohmann::json*) {
        state["b"] = 1;
        if (fail) throw std::runtime_error("the model server is down");
        return NodeResult::End();
      },
      {kEnd});
  graph.SetEntry("a");
  Checkpointer store(":memory:");
  Runner runner(graph, store, nullptr, 10);
  KECRA_EXPECT_THROW_WITH(runner.Start("t1", nlohmann::json::object()), std::runtime_error, "server is down");
  const Checkpoint last = store.Latest("t1");
  EXPECT_EQ(last.info.node, "b");
  EXPECT_EQ(last.info.status, CheckpointStatus::kPending);
  EXPECT_EQ(last.state, (nlohmann::json{{"a", 1}}));  // b's half-done change is not in it
  fail = false;
  const RunOutcome outcome = runner.Continue("t1");
  EXPECT_EQ(outcome.status, RunStatus::kEnded);
  EXPECT_EQ(outcome.state, (nlohmann::json{{"a", 1}, {"b", 1}}));
  EXPECT_EQ(outcome.step_count, 2);
}

TEST(Runner, BadInputIsAClearErrorAndLeavesTheDatabaseUnchanged) {
  const StateGraph graph = ConfirmGraph(nullptr);
  Checkpointer store(":memory:");
  Runner runner(graph, store, nullptr, 50);
  const RunOutcome paused = runner.Start("t1", nlohmann::json::object());
  const std::size_t rows = store.History("t1").size();
  const std::int64_t root = store.History("t1").front().checkpoint_id;
  const nlohmann::json answer = "approve";

  KECRA_EXPECT_THROW_WITH(runner.ResumeFrom(999, &answer), InputError, "checkpoint 999 does not exist");
  KECRA_EXPECT_THROW_WITH(runner.Resume("nope", answer), InputError, "thread 'nope'");
  KECRA_EXPECT_THROW_WITH(runner.Continue("nope"), InputError, "thread 'nope'");
  KECRA_EXPECT_THROW_WITH(runner.Start("t1", nlohmann::json::object()), InputError, "thread 't1'", "already");
  KECRA_EXPECT_THROW_WITH(runner.Start("", nlohmann::json::object()), InputError, "thread id");
  KECRA_EXPECT_THROW_WITH(runner.Start("t2", nlohmann::json::array()), InputError, "JSON object", "array");
  KECRA_EXPECT_THROW_WITH(runner.ResumeFrom(paused.checkpoint_id, nullptr), InputError,
                          ("checkpoint " + std::to_string(paused.checkpoint_id)), "answer");
  KECRA_EXPECT_THROW_WITH(runner.ResumeFrom(root, &answer), InputError, "not interrupted");

  EXPECT_EQ(store.History("t1").size(), rows);
  EXPECT_EQ(store.Threads(), std::vector<std::string>{"t1"});
  EXPECT_EQ(runner.Resume("t1", answer).status, RunStatus::kEnded);  // the thread is still usable
}

TEST(Runner, AThreadKilledMidEpisodeResumesFromItsLastCheckpoint) {
  const auto path = FreshTempDir() / "checkpoints.sqlite";
  const std::string command = "exec " + std::string(KECRA_GRAPH_CRASH_PROBE) + " '" + path.string() + "' episode-7 2";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "probe status " << status;

  // A new process (this one) opens the same file: everything written before the kill is there.
  Checkpointer store(path);
  ASSERT_EQ(store.Threads(), std::vector<std::string>{"episode-7"});
  const std::vector<CheckpointInfo> history = store.History("episode-7");
  ASSERT_EQ(history.size(), 3u);  // initial + two count steps; the third count was killed
  const Checkpoint last = store.Latest("episode-7");
  EXPECT_EQ(last.info.status, CheckpointStatus::kPending);
  EXPECT_EQ(last.info.node, "count");
  EXPECT_EQ(last.state["counter"], 2);
  EXPECT_EQ(last.world_snapshot, std::string("world:2"));

  FakeWorld world;  // a fresh world, as in a restarted worker
  const StateGraph graph = CounterGraph(&world, 5);
  Runner runner(graph, store, &world, 100);
  const RunOutcome outcome = runner.Continue("episode-7");
  ASSERT_EQ(world.restored.size(), 1u);
  EXPECT_EQ(world.restored[0], "world:2");
  EXPECT_EQ(outcome.status, RunStatus::kEnded);
  EXPECT_EQ(outcome.state["counter"], 5);
  EXPECT_EQ(outcome.state["trace"].size(), 6u);
  EXPECT_EQ(outcome.steps_taken, 4);
  EXPECT_EQ(outcome.step_count, 6);
  EXPECT_EQ(store.History("episode-7").size(), 7u);
}

TEST(Runner, RunStatusNames) {
  EXPECT_STREQ(RunStatusName(RunStatus::kInterrupted), "interrupted");
  EXPECT_STREQ(RunStatusName(RunStatus::kEnded), "ended");
  EXPECT_STREQ(RunStatusName(RunStatus::kStepCap), "step_cap");
}

}  // namespace
}  // namespace kecra::graph
