// Building and validating graphs; one route per step.
#include "kecra/graph/state_graph.hpp"

#include <gtest/gtest.h>

#include "test_graphs.hpp"
#include "test_support.hpp"

namespace kecra::graph {
namespace {

NodeFn Returning(NodeResult result) {
  return [result](nlohmann::json&, const nlohmann::json*) { return result; };
}

TEST(StateGraph, ValidateNamesTheNodeAndTheUnknownRoute) {
  StateGraph graph;
  graph.AddNode("plan", Returning(NodeResult::Goto("ghost")), {"ghost"});
  graph.SetEntry("plan");
  KECRA_EXPECT_THROW_WITH(graph.Validate(), GraphError, "'plan'", "'ghost'");
}

TEST(StateGraph, ValidateNeedsAnExistingEntry) {
  StateGraph graph;
  graph.AddNode("plan", Returning(NodeResult::End()), {kEnd});
  KECRA_EXPECT_THROW_WITH(graph.Validate(), GraphError, "entry");
  graph.SetEntry("nowhere");
  KECRA_EXPECT_THROW_WITH(graph.Validate(), GraphError, "'nowhere'", "'plan'");
  graph.SetEntry("plan");
  EXPECT_NO_THROW(graph.Validate());
}

TEST(StateGraph, RejectsBadNodes) {
  StateGraph graph;
  graph.AddNode("plan", Returning(NodeResult::End()), {kEnd});
  KECRA_EXPECT_THROW_WITH(graph.AddNode("plan", Returning(NodeResult::End()), {kEnd}), GraphError, "'plan'",
                          "twice");
  KECRA_EXPECT_THROW_WITH(graph.AddNode(kEnd, Returning(NodeResult::End()), {kEnd}), GraphError, "reserved");
  KECRA_EXPECT_THROW_WITH(graph.AddNode("", Returning(NodeResult::End()), {kEnd}), GraphError, "name");
  KECRA_EXPECT_THROW_WITH(graph.AddNode("lonely", Returning(NodeResult::End()), {}), GraphError, "'lonely'",
                          "no routes");
}

TEST(StateGraph, ARouteTheNodeDidNotDeclareIsAnErrorNamingNodeAndRoute) {
  StateGraph graph;
  graph.AddNode("plan", Returning(NodeResult::Goto("nowhere")), {kEnd});
  graph.SetEntry("plan");
  nlohmann::json state = nlohmann::json::object();
  KECRA_EXPECT_THROW_WITH(graph.RunNode("plan", state, nullptr), GraphError, "'plan'", "'nowhere'");
}

TEST(StateGraph, ANodeReturnsExactlyOneRoute) {
  StateGraph graph;
  NodeResult both = NodeResult::Interrupt({{"ask", 1}});
  both.next = "plan";
  graph.AddNode("both", Returning(both), {"plan"});
  graph.AddNode("none", Returning(NodeResult{}), {"plan"});
  graph.AddNode("plan", Returning(NodeResult::End()), {kEnd});
  graph.SetEntry("plan");
  graph.Validate();
  nlohmann::json state = nlohmann::json::object();
  KECRA_EXPECT_THROW_WITH(graph.RunNode("both", state, nullptr), GraphError, "'both'", "two routes");
  KECRA_EXPECT_THROW_WITH(graph.RunNode("none", state, nullptr), GraphError, "'none'", "no route");
}

struct Tally {
  int count = 0;
  std::string note;
};
void to_json(nlohmann::json& json, const Tally& tally) { json = {{"count", tally.count}, {"note", tally.note}}; }
void from_json(const nlohmann::json& json, Tally& tally) {
  tally.count = json.value("count", 0);
  tally.note = json.value("note", "");
}

TEST(StateGraph, TypedNodesConvertTheirState) {
  StateGraph graph;
  graph.AddNode("bump", TypedNode<Tally>([](Tally& tally, const nlohmann::json* answer) {
                  ++tally.count;
                  if (answer != nullptr) tally.note = answer->get<std::string>();
                  return NodeResult::End();
                }),
                {kEnd});
  graph.SetEntry("bump");
  nlohmann::json state = {{"count", 2}};
  const nlohmann::json answer = "hi";
  EXPECT_EQ(graph.RunNode("bump", state, &answer).next, kEnd);
  EXPECT_EQ(state["count"], 3);
  EXPECT_EQ(state["note"], "hi");
}

}  // namespace
}  // namespace kecra::graph
