// `kecra kg`: look into a knowledge-graph file: counts, one episode's subgraph, similarity search,
// and export to GraphML, DOT or Cypher. Every subcommand opens the file read-only.
#include <fstream>
#include <iostream>
#include <map>
#include <set>

#include "commands.hpp"
#include "kecra/core/error.hpp"
#include "kecra/core/units.hpp"
#include "kecra/harness/chat_backend.hpp"
#include "kecra/kg/export.hpp"
#include "kecra/memory/episode_memory.hpp"

namespace kecra::cli {
namespace {

using nlohmann::json;

// The episode named by its key, a unique prefix of it ("episode/3f2a" or "3f2a"), or its thread id.
kg::Node FindEpisode(kg::GraphStore& graph, const std::string& name) {
  const std::string key = name.rfind("episode/", 0) == 0 ? name : "episode/" + name;
  if (auto exact = graph.FindNode(key)) return *exact;
  std::vector<kg::Node> matches;
  for (const kg::Node& n : graph.Nodes("Episode")) {
    if (n.key.rfind(key, 0) == 0 || n.properties.value("thread_id", "") == name) matches.push_back(n);
  }
  if (matches.size() == 1) return matches.front();
  if (matches.empty()) throw InputError("no episode '" + name + "' in " + graph.path().string() + " (kecra kg stats lists how many there are)");
  std::string keys;
  for (const auto& m : matches) keys += (keys.empty() ? "" : ", ") + m.key;
  throw InputError("'" + name + "' names " + std::to_string(matches.size()) + " episodes: " + keys);
}

// Prints a node and, depth first, what its edges lead to (each node once).
void PrintFrom(kg::GraphStore& graph, const kg::Node& node, int depth, std::set<std::int64_t>& seen) {
  if (!seen.insert(node.id).second) return;
  const std::string indent(static_cast<std::size_t>(depth) * 2, ' ');
  std::cout << indent << node.kind << " " << node.key.substr(node.key.rfind('/') + 1) << ": ";
  const json& p = node.properties;
  if (node.kind == "Episode") {
    std::cout << p.value("outcome", "") << ", " << p.value("steps", 0) << " steps, " << p.value("corrections", 0) << " corrections, "
              << p.value("fixes", 0) << " pose fixes, mode " << p.value("mode", "") << ", thread " << p.value("thread_id", "");
  } else if (node.kind == "Environment") {
    const std::string description = p.value("description", "");
    std::cout << std::count(description.begin(), description.end(), '\n') + 1 << " lines";
  } else if (node.kind == "TaskList") {
    std::cout << p.at("tasks").dump();
  } else if (node.kind == "PoseList") {
    std::cout << p.at("poses").size() << " poses, " << p.value("pose_fixes", 0) << " fixes, execution "
              << p.at("execution").value("status", "");
  } else {
    std::cout << "\"" << node.text << "\"";
  }
  std::cout << "\n";
  for (const kg::Edge& e : graph.EdgesFrom(node.id)) {
    std::cout << indent << "  -" << e.kind << "->\n";
    PrintFrom(graph, graph.GetNode(e.target), depth + 2, seen);
  }
}

class KgCommand final : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* kg = app.add_subcommand("kg", "Inspect a knowledge-graph file (long-term memory): stats, show, search, export");
    kg->require_subcommand(1);
    stats_ = kg->add_subcommand("stats", "Counts of nodes, edges and episodes, the embedder, the file size");
    stats_->add_option("graph", file_, "Knowledge-graph file")->required();
    show_ = kg->add_subcommand("show", "One episode's causal subgraph, and what it retrieved");
    show_->add_option("graph", file_, "Knowledge-graph file")->required();
    show_->add_option("episode", name_, "Episode key (or a unique prefix of it), or its thread id")->required();
    search_ = kg->add_subcommand("search", "The stored nodes most similar to a text");
    search_->add_option("graph", file_, "Knowledge-graph file")->required();
    search_->add_option("text", text_, "The text to look for")->required();
    search_->add_option("--kind", kind_, "Instruction, TaskFeedback, PoseFeedback or ExecutionFailure (default: all)");
    search_->add_option("--k", k_, "Hits to show")->capture_default_str();
    search_->add_option("--llm", llm_.backend, "Embedder the graph was built with: reference (offline) or openai")->capture_default_str();
    search_->add_option("--embedding-model", llm_.embedding_model, "Embedding model for --llm openai");
    search_->add_option("--base-url", llm_.base_url, "OpenAI-compatible base URL");
    search_->add_option("--cache", llm_.cache_path, "Record/replay cache file for the query's embedding");
    export_ = kg->add_subcommand("export", "Write the graph as GraphML, DOT or Cypher");
    export_->add_option("graph", file_, "Knowledge-graph file")->required();
    export_->add_option("--format", format_, "graphml, dot or cypher")->capture_default_str();
    export_->add_option("-o,--output", output_, "Output file (default: standard output)");
    return kg;
  }

  int Run() override {
    const kg::ExportFormat format = kg::ParseExportFormat(format_);  // before the file: a bad option is named first
    const auto graph = [this] {
      try {
        return kg::GraphStore::Open(file_, sqlite::Access::kReadOnly);
      } catch (const StorageError& e) {
        throw InputError(e.what());  // the file named on the command line cannot be used
      }
    }();
    if (stats_->parsed()) return Stats(*graph);
    if (show_->parsed()) {
      std::set<std::int64_t> seen;
      const kg::Node episode = FindEpisode(*graph, name_);
      PrintFrom(*graph, episode, 0, seen);
      for (const auto& r : episode.properties.value("retrievals", json::array())) {
        std::cout << "retrieval at " << r.value("point", "") << " for \"" << r.value("query", "") << "\": " << r.at("hits").size() << " hits\n";
        for (const auto& h : r.at("hits")) std::cout << "  " << Fixed(h.value("similarity", 0.0), 2) << " " << h.value("key", "") << "\n";
      }
      return 0;
    }
    if (search_->parsed()) {
      auto backend = harness::ChatBackend::Open(llm_);
      memory::EpisodeMemory memory(*graph, backend->embedder(), memory::RetrievalOptions{});
      for (const kg::Hit& hit : memory.Search(text_, kind_, k_)) {
        const kg::Node n = graph->GetNode(hit.node_id);
        std::cout << Fixed(hit.similarity, 3) << "  " << n.kind << "  " << n.key << "  \"" << n.text << "\"\n";
      }
      return 0;
    }
    if (output_.empty()) {
      kg::Export(*graph, format, std::cout);
      return std::cout ? 0 : 1;
    }
    std::ofstream out(output_, std::ios::binary);
    if (!out) throw InputError("cannot write " + output_);
    kg::Export(*graph, format, out);
    out.close();
    if (!out) throw InputError("writing " + output_ + " failed (disk full?)");
    return 0;
  }

 private:
  int Stats(kg::GraphStore& graph) {
    const kg::GraphStats s = graph.Stats();
    std::cout << "knowledge graph " << graph.path().string() << " (schema version " << s.schema_version << ", " << s.file_bytes
              << " bytes)\nnodes: " << s.nodes << "\n";
    for (const auto& [kind, n] : s.nodes_by_kind) std::cout << "  " << kind << ": " << n << "\n";
    std::cout << "edges: " << s.edges << "\n";
    for (const auto& [kind, n] : s.edges_by_kind) std::cout << "  " << kind << ": " << n << "\n";
    std::cout << "embeddings: " << s.embeddings << (s.embedder_model.empty() ? "" : " of " + s.embedder_model + " (" + std::to_string(s.embedder_dimension) + " values)")
              << "\n";
    std::map<std::string, int> outcomes;
    for (const kg::Node& e : graph.Nodes("Episode")) ++outcomes[e.properties.value("outcome", "")];
    for (const auto& [outcome, n] : outcomes) std::cout << "episodes " << outcome << ": " << n << "\n";
    return 0;
  }

  CLI::App* stats_ = nullptr;
  CLI::App* show_ = nullptr;
  CLI::App* search_ = nullptr;
  CLI::App* export_ = nullptr;
  std::string file_, name_, text_, kind_, format_ = "graphml", output_;
  int k_ = 5;
  harness::LlmSettings llm_;
};

}  // namespace

std::unique_ptr<Command> MakeKgCommand() { return std::make_unique<KgCommand>(); }

}  // namespace kecra::cli
