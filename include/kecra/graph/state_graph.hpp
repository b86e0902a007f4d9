// A small state graph: named nodes over a JSON state, each returning exactly one route (the next
// node, the end, or an interrupt that pauses at a human checkpoint). Independent of KECRA's nodes;
// the agent builds its graph on it and keeps a typed struct converted with to_json/from_json.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kecra/core/error.hpp"

namespace kecra::graph {

// The route name that ends a run.
inline constexpr const char* kEnd = "__end__";

// A graph that is wrong as built or as run: a route to an unknown node, a node result with no
// route or two, a duplicate node. The message names the node and the route.
class GraphError : public kecra::Error {
 public:
  using kecra::Error::Error;
};

// What a node returns: exactly one route. Build it with Goto, End or Interrupt.
struct NodeResult {
  std::string next;                         // the next node's name or kEnd; empty when interrupting
  std::optional<nlohmann::json> interrupt;  // set: pause at this node and show the payload

  // Continue with node `name` (or kEnd).
  static NodeResult Goto(std::string name) { return NodeResult{std::move(name), std::nullopt}; }
  // End the run.
  static NodeResult End() { return NodeResult{kEnd, std::nullopt}; }
  // Pause here; `payload` is returned to the caller (e.g. the tasks to confirm). Resuming
  // re-runs this node with the caller's answer as its resume value.
  static NodeResult Interrupt(nlohmann::json payload) {
    return NodeResult{std::string(), std::move(payload)};
  }
};

// A node: reads and updates the state and picks one route. `resume_value` is non-null only when
// the node is re-run after its interrupt (it is then the operator's answer; valid for the call).
// When the node interrupts, the state as the node left it is checkpointed with the interrupt.
using NodeFn = std::function<NodeResult(nlohmann::json& state, const nlohmann::json* resume_value)>;

// Wraps a node over a typed state `State` (with nlohmann to_json/from_json) as a NodeFn.
template <typename State>
NodeFn TypedNode(std::function<NodeResult(State& state, const nlohmann::json* resume_value)> fn) {
  return [fn = std::move(fn)](nlohmann::json& json_state, const nlohmann::json* resume_value) {
    State state = json_state.get<State>();
    NodeResult result = fn(state, resume_value);
    json_state = state;
    return result;
  };
}

// Nodes, their declared routes and the entry node.
class StateGraph {
 public:
  // Adds a node; `routes` lists every route it may return (node names and/or kEnd). Throws
  // GraphError for an empty, reserved ("__end__") or duplicate name, or an empty route list.
  void AddNode(std::string name, NodeFn fn, std::vector<std::string> routes);
  // Sets the node a run starts at.
  void SetEntry(std::string name);
  // Throws GraphError unless the entry is set and every declared route names a node or kEnd.
  void Validate() const;
  // Runs node `name` once; throws GraphError when the result has no route or two, or a route
  // that the node did not declare or that is not a node ("node 'plan' routed to 'x', ...").
  NodeResult RunNode(const std::string& name, nlohmann::json& state,
                     const nlohmann::json* resume_value) const;
  // True when `name` is a node of the graph.
  bool HasNode(const std::string& name) const { return nodes_.count(name) != 0; }
  // The entry node's name (empty until SetEntry).
  const std::string& entry() const { return entry_; }
  // The node names, sorted.
  std::vector<std::string> NodeNames() const;
  // The declared routes of node `name`; throws GraphError for an unknown node.
  const std::vector<std::string>& Routes(const std::string& name) const;

 private:
  struct Node {
    NodeFn fn;
    std::vector<std::string> routes;
  };
  std::map<std::string, Node> nodes_;
  std::string entry_;
};

}  // namespace kecra::graph
