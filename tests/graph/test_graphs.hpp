// Small graphs for the engine's tests, shared by the test binary and the crash probe.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "kecra/graph/runner.hpp"
#include "kecra/graph/state_graph.hpp"

namespace kecra::graph::testing {

// A fake world: one string; records every Restore.
class FakeWorld : public WorldSnapshotter {
 public:
  std::string Save() override { return "world:" + value; }
  void Restore(const std::string& bytes) override {
    restored.push_back(bytes);
    value = bytes.substr(6);
  }
  std::string value = "initial";
  std::vector<std::string> restored;
};

// count -> count (while counter < limit) -> finish -> end. `before_count` runs at the start of
// every count step (the crash probe kills the process there); the world holds the counter.
inline StateGraph CounterGraph(FakeWorld* world, int limit,
                               std::function<void(const nlohmann::json&)> before_count = nullptr) {
  StateGraph graph;
  graph.AddNode(
      "count",
      [world, limit, before_count](nlohmann::json& state, const nlohmann::json*) {
        if (before_count) before_count(state);
        state["counter"] = state.value("counter", 0) + 1;
        state["trace"].push_back("count");
        if (world != nullptr) world->value = std::to_string(state["counter"].get<int>());
        return state["counter"].get<int>() < limit ? NodeResult::Goto("count") : NodeResult::Goto("finish");
      },
      {"count", "finish"});
  graph.AddNode(
      "finish",
      [](nlohmann::json& state, const nlohmann::json*) {
        state["finished"] = true;
        state["trace"].push_back("finish");
        return NodeResult::End();
      },
      {kEnd});
  graph.SetEntry("count");
  return graph;
}

// plan -> confirm (interrupts with the tasks; "approve" -> execute, other text -> plan with the
// feedback) -> execute -> end. The world records the executed plan.
inline StateGraph ConfirmGraph(FakeWorld* world) {
  StateGraph graph;
  graph.AddNode(
      "plan",
      [](nlohmann::json& state, const nlohmann::json*) {
        state["plans"] = state.value("plans", 0) + 1;
        state["tasks"] = "plan " + std::to_string(state["plans"].get<int>()) + " " + state.value("feedback", "");
        state["trace"].push_back("plan");
        return NodeResult::Goto("confirm");
      },
      {"confirm"});
  graph.AddNode(
      "confirm",
      [](nlohmann::json& state, const nlohmann::json* answer) {
        if (answer == nullptr) {
          state["trace"].push_back("confirm?");
          return NodeResult::Interrupt({{"tasks", state["tasks"]}});
        }
        state["trace"].push_back("confirm:" + answer->get<std::string>());
        if (*answer == "approve") return NodeResult::Goto("execute");
        state["feedback"] = *answer;
        return NodeResult::Goto("plan");
      },
      {"plan", "execute"});
  graph.AddNode(
      "execute",
      [world](nlohmann::json& state, const nlohmann::json*) {
        if (world != nullptr) world->value = "executed " + state["tasks"].get<std::string>();
        state["trace"].push_back("execute");
        return NodeResult::End();
      },
      {kEnd});
  graph.SetEntry("plan");
  return graph;
}

}  // namespace kecra::graph::testing
