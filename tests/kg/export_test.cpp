// The knowledge graph's exports, read back by the tools they are for: GraphML by networkx, DOT
// by Graphviz, and the Cypher script by a reader of Cypher string literals written here.
#include "kecra/kg/export.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "kecra/core/error.hpp"

namespace kecra::kg {
namespace {

using nlohmann::json;

constexpr const char* kPython = "/usr/bin/python3";
constexpr const char* kSetupHint = "; run scripts/setup.sh to install python3-networkx and graphviz";
// The instruction whose escaping the Cypher test checks, and the literal it must become.
constexpr const char* kInstruction = "it's \"red\" \\ next\nline";
constexpr const char* kInstructionLiteral = R"('it\'s "red" \\ next\nline')";

// The whole file as text ("" when it does not exist).
std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// `text` in single quotes for the shell.
std::string ShellQuote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

struct ShellRun {
  int status = -1;  // the exit status, or -1 when the command did not exit normally
  std::string out;  // its standard output
};

// Runs `command` in the shell and collects its standard output.
ShellRun Shell(const std::string& command) {
  ShellRun run;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) run.out.append(buffer, n);
  const int status = ::pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

// Reads the Cypher string literal that starts at `pos` (a single quote); leaves `pos` after it.
std::string ReadCypherString(const std::string& script, std::size_t& pos) {
  EXPECT_EQ(script.at(pos), '\'');
  std::string out;
  for (++pos; pos < script.size() && script[pos] != '\''; ++pos) {
    if (script[pos] != '\\') {
      out += script[pos];
      continue;
    }
    const char c = script.at(++pos);
    if (c == 'n') out += '\n';
    else if (c == 'r') out += '\r';
    else if (c == 't') out += '\t';
    else if (c == 'u') {
      const unsigned cp = static_cast<unsigned>(std::stoul(script.substr(pos + 1, 4), nullptr, 16));
      EXPECT_LT(cp, 0x80u) << "only control characters are escaped";
      out += static_cast<char>(cp);
      pos += 4;
    } else {
      out += c;  // \\ and \'
    }
  }
  EXPECT_LT(pos, script.size()) << "unterminated string literal";
  ++pos;
  return out;
}

// The literal that follows `name: ` in `line`, read back.
std::string CypherField(const std::string& line, const std::string& name) {
  std::size_t pos = line.find(name + ": '");
  if (pos == std::string::npos) {
    ADD_FAILURE() << "no " << name << " in " << line;
    return "";
  }
  pos += name.size() + 2;
  return ReadCypherString(line, pos);
}

// A graph of 5 nodes of 3 kinds and 6 edges whose strings need escaping in every format.
class ExportTest : public ::testing::Test {
 protected:
  // Creates the folder and the graph.
  void SetUp() override {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("kecra_kg_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    graph_ = GraphStore::Open(dir_ / "graph.db");
    const auto add = [this](const std::string& kind, const std::string& key, const std::string& text, const json& properties) {
      NewNode node;
      node.kind = kind;
      node.key = key;
      node.text = text;
      node.properties = properties;
      return graph_->AddNode(node);
    };
    episode_ = add("Episode", "episode/1", "", {{"operator", "Ann \"the boss\""}, {"path", "C:\\tmp\\x"}});
    instruction_ = add("Instruction", "episode/1/instruction/0", kInstruction, {{"raw", "<b>&amp;</b>"}, {"note", "Grüße 🤖"}});
    long_text_ = "Pick the cube < 5 cm & place it " + std::string(26, 'x') + "éé then stop";
    correction_ = add("Instruction", "episode/1/instruction/1", long_text_, {{"lang", "en"}});
    tasks_ = add("TaskList", "episode/1/tasks/0", "1. pick\r\n2. place\ttab", {{"tasks", {"pick", "place"}}, {"ctl", "\x01"}});
    revised_ = add("TaskList", "episode/1/tasks/1", "Déplacer le cube \x01 ✓ 'quoted'", json::object());
    graph_->AddEdge(episode_, instruction_, "HAS_INSTRUCTION", {{"order", 0}});
    graph_->AddEdge(episode_, correction_, "HAS_INSTRUCTION", {{"order", 1}});
    graph_->AddEdge(instruction_, correction_, "CORRECTED_BY", {{"reason", "said \"no\"\n<stop> & go"}});
    graph_->AddEdge(instruction_, tasks_, "PLANNED_AS");
    graph_->AddEdge(tasks_, revised_, "REVISED_TO", {{"why", "it's\\wrong"}});
    graph_->AddEdge(episode_, instruction_, "SEE`ALSO");  // a parallel edge, and a backtick for Cypher
  }
  // Removes the folder.
  void TearDown() override {
    graph_.reset();
    std::error_code error;
    std::filesystem::remove_all(dir_, error);
  }
  // Exports the graph to a file in the folder and returns its path.
  std::filesystem::path ExportTo(ExportFormat format, const std::string& name) {
    const std::filesystem::path path = dir_ / name;
    std::ofstream out(path, std::ios::binary);
    Export(*graph_, format, out);
    EXPECT_TRUE(out.good());
    return path;
  }
  // The export as a string.
  std::string ExportText(ExportFormat format) {
    std::ostringstream out;
    Export(*graph_, format, out);
    return out.str();
  }

  std::filesystem::path dir_;
  std::unique_ptr<GraphStore> graph_;
  std::int64_t episode_ = 0, instruction_ = 0, correction_ = 0, tasks_ = 0, revised_ = 0;
  std::string long_text_;
};

TEST_F(ExportTest, FormatsParseByName) {
  EXPECT_EQ(ParseExportFormat("graphml"), ExportFormat::kGraphMl);
  EXPECT_EQ(ParseExportFormat("dot"), ExportFormat::kDot);
  EXPECT_EQ(ParseExportFormat("cypher"), ExportFormat::kCypher);
  EXPECT_THROW(ParseExportFormat("GraphML"), InputError);
}

TEST_F(ExportTest, GraphMlLoadsInNetworkxWithEveryAttribute) {
  ASSERT_EQ(Shell(std::string(kPython) + " -c 'import networkx' 2>&1").status, 0)
      << kPython << " cannot import networkx" << kSetupHint;
  const std::filesystem::path file = ExportTo(ExportFormat::kGraphMl, "graph.graphml");
  const std::string script =
      "import json, sys, networkx\n"
      "g = networkx.read_graphml(sys.argv[1])\n"
      "print(g.number_of_nodes(), g.number_of_edges(), int(g.is_directed()))\n"
      "print(json.dumps(g.nodes['n" + std::to_string(instruction_) + "']['text']))\n"
      "print(json.dumps({'nodes': dict(g.nodes(data=True)), 'edges': [[u, v, d] for u, v, d in g.edges(data=True)]}))\n";
  const ShellRun run = Shell(std::string(kPython) + " -c " + ShellQuote(script) + " " + ShellQuote(file.string()) + " 2>&1");
  ASSERT_EQ(run.status, 0) << run.out;
  std::istringstream lines(run.out);
  std::string counts, text, all;
  std::getline(lines, counts);
  std::getline(lines, text);
  std::getline(lines, all);
  EXPECT_EQ(counts, "5 6 1");
  EXPECT_EQ(json::parse(text).get<std::string>(), kInstruction);

  // Every attribute comes back exactly, but for the control character XML cannot hold (networkx
  // drops attributes whose value is empty, so a missing one stands for "").
  const json read = json::parse(all);
  for (const Node& node : graph_->Nodes()) {
    const json& attributes = read.at("nodes").at("n" + std::to_string(node.id));
    std::string expected_text = node.text;
    if (node.id == revised_) expected_text.replace(expected_text.find('\x01'), 1, "\xEF\xBF\xBD");
    EXPECT_EQ(attributes.value("kind", ""), node.kind);
    EXPECT_EQ(attributes.value("key", ""), node.key);
    EXPECT_EQ(attributes.value("text", ""), expected_text) << node.key;
    EXPECT_EQ(attributes.value("created_at", ""), node.created_at);
    EXPECT_EQ(json::parse(attributes.value("properties", "")), node.properties);
  }
  std::vector<std::string> edges_read;
  for (const json& edge : read.at("edges")) {
    edges_read.push_back(edge[0].get<std::string>() + ">" + edge[1].get<std::string>() + " " + edge[2].at("kind").get<std::string>() +
                         " " + json::parse(edge[2].at("properties").get<std::string>()).dump());
  }
  std::vector<std::string> edges_stored;
  for (const Edge& edge : graph_->Edges()) {
    edges_stored.push_back("n" + std::to_string(edge.source) + ">n" + std::to_string(edge.target) + " " + edge.kind + " " +
                           edge.properties.dump());
  }
  std::sort(edges_read.begin(), edges_read.end());
  std::sort(edges_stored.begin(), edges_stored.end());
  EXPECT_EQ(edges_read, edges_stored);
}

TEST_F(ExportTest, DotRendersWithGraphvizWithoutWarnings) {
  ASSERT_EQ(Shell("command -v dot >/dev/null 2>&1").status, 0) << "Graphviz's dot is not installed" << kSetupHint;
  const std::filesystem::path file = ExportTo(ExportFormat::kDot, "graph.dot");
  const std::filesystem::path errors = dir_ / "dot.stderr";
  const ShellRun run = Shell("dot -Tsvg -o /dev/null " + ShellQuote(file.string()) + " 2>" + ShellQuote(errors.string()));
  EXPECT_EQ(run.status, 0);
  EXPECT_EQ(ReadText(errors), "");

  const std::string dot = ReadText(file);
  EXPECT_EQ(dot.rfind("digraph kg {\n", 0), 0u) << dot;
  EXPECT_NE(dot.find("n" + std::to_string(instruction_) + R"( [label="Instruction\nit's \"red\" \\ next\nline"];)"), std::string::npos)
      << dot;
  EXPECT_NE(dot.find("n" + std::to_string(episode_) + R"( [label="Episode\nepisode/1"];)"), std::string::npos) << dot;
  // 59 characters and an ellipsis, cut after a whole 'é'.
  const std::string cut = "Pick the cube < 5 cm &amp; place it " + std::string(26, 'x') + "é\xE2\x80\xA6\"";
  EXPECT_NE(dot.find(cut), std::string::npos) << dot;
  EXPECT_NE(dot.find("n" + std::to_string(tasks_) + " -> n" + std::to_string(revised_) + " [label=\"REVISED_TO\"];"),
            std::string::npos)
      << dot;
  std::size_t arrows = 0;
  for (std::size_t at = dot.find(" -> "); at != std::string::npos; at = dot.find(" -> ", at + 1)) ++arrows;
  EXPECT_EQ(arrows, 6u);
}

TEST_F(ExportTest, CypherEscapesEveryStringAndHasOneStatementPerNodeAndEdge) {
  const std::string script = ExportText(ExportFormat::kCypher);
  EXPECT_NE(script.find(std::string("text: ") + kInstructionLiteral + ","), std::string::npos) << script;
  EXPECT_NE(script.find(R"(properties: '{"operator":"Ann \\"the boss\\"","path":"C:\\\\tmp\\\\x"}')"), std::string::npos)
      << script;
  EXPECT_NE(script.find(R"(text: '1. pick\r\n2. place\ttab')"), std::string::npos) << script;
  EXPECT_NE(script.find(R"(text: 'Déplacer le cube \u0001 ✓ \'quoted\'')"), std::string::npos) << script;
  EXPECT_NE(script.find("CREATE (:`Instruction`:KgNode {kg_id: " + std::to_string(instruction_) + ", key: "), std::string::npos);
  EXPECT_NE(script.find("CREATE (a)-[:`SEE``ALSO` {"), std::string::npos) << script;
  EXPECT_NE(script.find("CREATE INDEX"), std::string::npos);
  EXPECT_LT(script.find("CREATE INDEX"), script.find("CREATE (:"));
  EXPECT_NE(script.find("cypher-shell"), std::string::npos);

  // Line by line: comments, the index, one CREATE per node and one MATCH ... CREATE per edge,
  // and no raw control character (so no line break) inside any literal.
  std::size_t nodes = 0, edges = 0;
  std::istringstream lines(script);
  const std::vector<Node> stored = graph_->Nodes();
  for (std::string line; std::getline(lines, line);) {
    for (const char c : line) EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20 || c == 0x7F) << line;
    const auto starts = [&line](const char* prefix) { return line.rfind(prefix, 0) == 0; };
    if (starts("CREATE (:")) {
      ASSERT_LT(nodes, stored.size());
      const Node& node = stored[nodes++];
      EXPECT_NE(line.find("{kg_id: " + std::to_string(node.id) + ", "), std::string::npos) << line;
      EXPECT_EQ(CypherField(line, "key"), node.key);
      EXPECT_EQ(CypherField(line, "text"), node.text);  // round-trips exactly
      EXPECT_EQ(CypherField(line, "created_at"), node.created_at);
      EXPECT_EQ(json::parse(CypherField(line, "properties")), node.properties);
      EXPECT_EQ(line.back(), ';');
    } else if (starts("MATCH ")) {
      EXPECT_NE(line.find(")-[:"), std::string::npos) << line;
      EXPECT_NE(line.find("]->(b);"), std::string::npos) << line;
      EXPECT_TRUE(json::accept(CypherField(line, "properties"))) << line;
      ++edges;
    } else {
      EXPECT_TRUE(line.empty() || starts("//") || starts("CREATE INDEX ") || starts("CALL ")) << line;
    }
  }
  EXPECT_EQ(nodes, 5u);
  EXPECT_EQ(edges, 6u);
}

TEST_F(ExportTest, AnEmptyGraphExportsInEveryFormat) {
  graph_ = GraphStore::Open(dir_ / "empty.db");
  EXPECT_NE(ExportText(ExportFormat::kGraphMl).find("<graph id=\"kg\" edgedefault=\"directed\">"), std::string::npos);
  EXPECT_EQ(ExportText(ExportFormat::kDot), "digraph kg {\n  node [shape=box];\n}\n");
  EXPECT_EQ(ExportText(ExportFormat::kCypher).find("CREATE (:"), std::string::npos);
}

}  // namespace
}  // namespace kecra::kg
