#include "kecra/graph/state_graph.hpp"

#include <algorithm>

namespace kecra::graph {
namespace {

std::string JoinQuoted(const std::vector<std::string>& names) {
  std::string joined;
  for (const std::string& name : names) {
    if (!joined.empty()) joined += ", ";
    joined += "'" + name + "'";
  }
  return joined.empty() ? "none" : joined;
}

}  // namespace

void StateGraph::AddNode(std::string name, NodeFn fn, std::vector<std::string> routes) {
  if (name.empty()) throw GraphError("a graph node needs a name");
  if (name == kEnd) throw GraphError("'" + name + "' is reserved for the end of a run; pick another node name");
  if (nodes_.count(name) != 0) throw GraphError("node '" + name + "' is added twice");
  if (!fn) throw GraphError("node '" + name + "' has no function");
  if (routes.empty()) throw GraphError("node '" + name + "' declares no routes (list its next nodes or __end__)");
  for (const std::string& route : routes) {
    if (route.empty()) throw GraphError("node '" + name + "' declares an empty route");
  }
  nodes_.emplace(std::move(name), Node{std::move(fn), std::move(routes)});
}

void StateGraph::SetEntry(std::string name) { entry_ = std::move(name); }

void StateGraph::Validate() const {
  if (entry_.empty()) throw GraphError("the graph has no entry node (call SetEntry)");
  if (nodes_.count(entry_) == 0) {
    throw GraphError("the entry node '" + entry_ + "' is not a node of the graph (nodes: " +
                     JoinQuoted(NodeNames()) + ")");
  }
  for (const auto& [name, node] : nodes_) {
    for (const std::string& route : node.routes) {
      if (route != kEnd && nodes_.count(route) == 0) {
        throw GraphError("node '" + name + "' declares route '" + route +
                         "', which is not a node of the graph (nodes: " + JoinQuoted(NodeNames()) + ")");
      }
    }
  }
}

NodeResult StateGraph::RunNode(const std::string& name, nlohmann::json& state,
                               const nlohmann::json* resume_value) const {
  const auto found = nodes_.find(name);
  if (found == nodes_.end()) {
    throw GraphError("node '" + name + "' is not a node of the graph (nodes: " + JoinQuoted(NodeNames()) + ")");
  }
  const Node& node = found->second;
  NodeResult result = node.fn(state, resume_value);
  if (result.interrupt.has_value()) {
    if (!result.next.empty()) {
      throw GraphError("node '" + name + "' returned two routes: an interrupt and '" + result.next +
                       "' (a node returns exactly one)");
    }
    return result;
  }
  if (result.next.empty()) throw GraphError("node '" + name + "' returned no route");
  if (std::find(node.routes.begin(), node.routes.end(), result.next) == node.routes.end()) {
    throw GraphError("node '" + name + "' routed to '" + result.next +
                     "', which it does not declare (declared routes: " + JoinQuoted(node.routes) + ")");
  }
  if (result.next != kEnd && nodes_.count(result.next) == 0) {
    throw GraphError("node '" + name + "' routed to '" + result.next + "', which is not a node of the graph");
  }
  return result;
}

std::vector<std::string> StateGraph::NodeNames() const {
  std::vector<std::string> names;
  names.reserve(nodes_.size());
  for (const auto& entry : nodes_) names.push_back(entry.first);
  return names;
}

const std::vector<std::string>& StateGraph::Routes(const std::string& name) const {
  const auto found = nodes_.find(name);
  if (found == nodes_.end()) throw GraphError("node '" + name + "' is not a node of the graph");
  return found->second.routes;
}

}  // namespace kecra::graph
