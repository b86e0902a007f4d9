// The knowledge graph's store: idempotent adds, properties, similarity search, embedder checks,
// read-only and newer files, migration from version 1, bad input, rollback, two connections.
#include "kecra/kg/graph_store.hpp"

#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "kecra/core/error.hpp"
#include "kecra/core/sqlite.hpp"

namespace kecra::kg {
namespace {

using nlohmann::json;

constexpr const char* kModel = "test-embedder/16";
constexpr int kDimension = 16;

// The schema of version 1, copied from graph_store.cpp as it was when version 1 was written.
constexpr const char* kVersion1Ddl =
    "CREATE TABLE kg_nodes("
    "  node_id INTEGER PRIMARY KEY,"
    "  kind TEXT NOT NULL,"
    "  key TEXT NOT NULL UNIQUE,"
    "  properties TEXT NOT NULL,"
    "  text TEXT NOT NULL DEFAULT '',"
    "  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now')));"
    "CREATE INDEX kg_nodes_kind ON kg_nodes(kind, node_id);"
    "CREATE TABLE kg_embeddings("
    "  node_id INTEGER PRIMARY KEY REFERENCES kg_nodes(node_id),"
    "  dimension INTEGER NOT NULL,"
    "  vector BLOB NOT NULL);"
    "CREATE TABLE kg_edges("
    "  edge_id INTEGER PRIMARY KEY,"
    "  source INTEGER NOT NULL REFERENCES kg_nodes(node_id),"
    "  target INTEGER NOT NULL REFERENCES kg_nodes(node_id),"
    "  kind TEXT NOT NULL,"
    "  properties TEXT NOT NULL,"
    "  UNIQUE(source, target, kind));";

// The whole file, byte for byte ("" when it does not exist).
std::string ReadBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The message of the `Exception` that `work` throws; fails the test when it throws none.
template <typename Exception, typename Work>
std::string MessageOf(Work&& work) {
  try {
    work();
  } catch (const Exception& error) {
    return error.what();
  }
  ADD_FAILURE() << "expected an exception of the expected type";
  return "";
}

// A random vector of unit length.
std::vector<float> RandomUnit(std::mt19937_64& rng, int dimension = kDimension) {
  std::normal_distribution<double> normal;
  std::vector<double> v(static_cast<std::size_t>(dimension));
  double norm = 0.0;
  for (double& x : v) {
    x = normal(rng);
    norm += x * x;
  }
  std::vector<float> out;
  for (double x : v) out.push_back(static_cast<float>(x / std::sqrt(norm)));
  return out;
}

// The cosine of two unit vectors, in double.
double Dot(const std::vector<float>& a, const std::vector<float>& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += static_cast<double>(a[i]) * b[i];
  return sum;
}

// A node of `kind` with key `key`, embedded with `vector` when it is not empty.
NewNode MakeNode(const std::string& kind, const std::string& key, std::vector<float> vector = {},
                 const std::string& model = kModel) {
  NewNode node;
  node.kind = kind;
  node.key = key;
  node.text = "text of " + key;
  if (!vector.empty()) node.embedding = Embedding{model, std::move(vector)};
  return node;
}

// A query for `kind` near `vector`.
SearchQuery MakeQuery(const std::string& kind, std::vector<float> vector, int k) {
  SearchQuery query;
  query.kind = kind;
  query.vector = std::move(vector);
  query.model = kModel;
  query.k = k;
  return query;
}

// Each test gets a fresh folder under the system's temporary folder, removed afterwards.
class GraphStoreTest : public ::testing::Test {
 protected:
  // Creates the test's folder.
  void SetUp() override {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("kecra_kg_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  // Removes it.
  void TearDown() override {
    std::error_code error;
    std::filesystem::remove_all(dir_, error);
  }
  // A file in the folder.
  std::filesystem::path File(const std::string& name = "graph.db") const { return dir_ / name; }

  std::filesystem::path dir_;
};

TEST_F(GraphStoreTest, AddNodeIsIdempotentByKey) {
  auto graph = GraphStore::Open(File());
  EXPECT_EQ(graph->opened_version(), 0);
  NewNode first = MakeNode("Episode", "episode/1");
  first.properties = {{"seed", 7}};
  const std::int64_t id = graph->AddNode(first);
  NewNode again = MakeNode("Instruction", "episode/1");  // same key, other kind and properties
  again.properties = {{"seed", 8}};
  EXPECT_EQ(graph->AddNode(again), id);
  EXPECT_EQ(graph->AddNode(first), id);
  const GraphStats stats = graph->Stats();
  EXPECT_EQ(stats.nodes, 1);
  EXPECT_EQ(stats.nodes_by_kind.at("Episode"), 1);
  EXPECT_EQ(stats.nodes_by_kind.count("Instruction"), 0u);
  EXPECT_EQ(graph->GetNode(id).properties, json({{"seed", 7}}));
  EXPECT_NE(graph->AddNode(MakeNode("Episode", "episode/2")), id);
  EXPECT_EQ(graph->Stats().nodes, 2);
}

TEST_F(GraphStoreTest, AddEdgeIsIdempotent) {
  auto graph = GraphStore::Open(File());
  const std::int64_t a = graph->AddNode(MakeNode("Episode", "a"));
  const std::int64_t b = graph->AddNode(MakeNode("Instruction", "b"));
  const std::int64_t edge = graph->AddEdge(a, b, "HAS_INSTRUCTION", {{"order", 0}});
  EXPECT_EQ(graph->AddEdge(a, b, "HAS_INSTRUCTION", {{"order", 1}}), edge);
  EXPECT_EQ(graph->Stats().edges, 1);
  EXPECT_EQ(graph->Edges().at(0).properties, json({{"order", 0}}));
  // Another kind or the other direction is another edge.
  EXPECT_NE(graph->AddEdge(a, b, "CORRECTED_BY"), edge);
  EXPECT_NE(graph->AddEdge(b, a, "HAS_INSTRUCTION"), edge);
  const GraphStats stats = graph->Stats();
  EXPECT_EQ(stats.edges, 3);
  EXPECT_EQ(stats.edges_by_kind.at("HAS_INSTRUCTION"), 2);
  EXPECT_EQ(graph->EdgesFrom(a).size(), 2u);
  EXPECT_EQ(graph->EdgesTo(b, "CORRECTED_BY").size(), 1u);
  EXPECT_THROW(graph->AddEdge(a, 999, "HAS_INSTRUCTION"), InputError);
  EXPECT_THROW(graph->AddEdge(a, b, ""), InputError);
  EXPECT_EQ(graph->Stats().edges, 3);
}

TEST_F(GraphStoreTest, PropertiesAndTextRoundTrip) {
  const json properties = {{"quote", "she said \"stop\" \\ then\nleft"},
                           {"unicode", "Grüße, 机器人 🤖"},
                           {"markup", "<b>&amp;</b>"},
                           {"nested", {{"list", {1, 2.5, true, nullptr, "x"}}, {"empty", json::object()}}},
                           {"big", 9007199254740993LL}};
  const json edge_properties = {{"reason", "too \"far\"\t<left>"}};
  std::int64_t id = 0;
  std::int64_t other = 0;
  {
    auto graph = GraphStore::Open(File());
    NewNode node = MakeNode("Instruction", "episode/1/instruction/0");
    node.properties = properties;
    node.text = "it's \"red\" \\ next\nline é";
    id = graph->AddNode(node);
    other = graph->AddNode(MakeNode("TaskFeedback", "episode/1/feedback/0"));
    graph->AddEdge(id, other, "CORRECTED_BY", edge_properties);
    EXPECT_EQ(graph->GetNode(id).properties, properties);
  }
  auto graph = GraphStore::Open(File());  // from the file, not a cache
  const Node node = graph->GetNode(id);
  EXPECT_EQ(node.kind, "Instruction");
  EXPECT_EQ(node.key, "episode/1/instruction/0");
  EXPECT_EQ(node.properties, properties);
  EXPECT_EQ(node.text, "it's \"red\" \\ next\nline é");
  EXPECT_FALSE(node.created_at.empty());
  const auto found = graph->FindNode("episode/1/instruction/0");
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->id, id);
  EXPECT_EQ(found->properties, properties);
  EXPECT_FALSE(graph->FindNode("episode/1/instruction/9").has_value());
  ASSERT_EQ(graph->Nodes("Instruction").size(), 1u);
  EXPECT_EQ(graph->Nodes().size(), 2u);
  EXPECT_EQ(graph->Nodes("", 1).size(), 1u);
  const std::vector<Edge> edges = graph->Edges();
  ASSERT_EQ(edges.size(), 1u);
  EXPECT_EQ(edges[0].source, id);
  EXPECT_EQ(edges[0].target, other);
  EXPECT_EQ(edges[0].kind, "CORRECTED_BY");
  EXPECT_EQ(edges[0].properties, edge_properties);
  EXPECT_THROW(graph->GetNode(12345), InputError);
}

TEST_F(GraphStoreTest, SearchReturnsTheNearestBestFirstAndRespectsKFloorAndAccept) {
  auto graph = GraphStore::Open(File());
  std::mt19937_64 rng(20240611);
  std::vector<std::pair<std::int64_t, std::vector<float>>> stored;
  graph->Write([&] {
    for (int i = 0; i < 1000; ++i) {
      std::vector<float> v = RandomUnit(rng);
      const std::int64_t id = graph->AddNode(MakeNode("Instruction", "instruction/" + std::to_string(i), v));
      stored.emplace_back(id, std::move(v));
    }
    for (int i = 0; i < 50; ++i) graph->AddNode(MakeNode("TaskList", "tasks/" + std::to_string(i), RandomUnit(rng)));
  });
  EXPECT_EQ(graph->Stats().embeddings, 1050);
  const std::vector<float> query_vector = RandomUnit(rng);
  // Every Instruction by similarity to the query, best first.
  std::vector<Hit> expected;
  for (const auto& [id, v] : stored) expected.push_back({id, Dot(query_vector, v)});
  std::sort(expected.begin(), expected.end(), [](const Hit& a, const Hit& b) { return a.similarity > b.similarity; });

  const std::vector<Hit> hits = graph->Search(MakeQuery("Instruction", query_vector, 10));
  ASSERT_EQ(hits.size(), 10u);
  for (std::size_t i = 0; i < hits.size(); ++i) {
    EXPECT_EQ(hits[i].node_id, expected[i].node_id) << "hit " << i;
    EXPECT_NEAR(hits[i].similarity, expected[i].similarity, 1e-5);
    if (i > 0) {
      EXPECT_GE(hits[i - 1].similarity, hits[i].similarity);
    }
  }
  // A stored vector finds itself first.
  const std::vector<Hit> self = graph->Search(MakeQuery("Instruction", stored[417].second, 1));
  ASSERT_EQ(self.size(), 1u);
  EXPECT_EQ(self[0].node_id, stored[417].first);
  EXPECT_NEAR(self[0].similarity, 1.0, 1e-5);

  // k.
  EXPECT_EQ(graph->Search(MakeQuery("Instruction", query_vector, 1)).size(), 1u);
  EXPECT_TRUE(graph->Search(MakeQuery("Instruction", query_vector, 0)).empty());
  EXPECT_EQ(graph->Search(MakeQuery("Instruction", query_vector, 5000)).size(), 1000u);
  EXPECT_EQ(graph->Search(MakeQuery("TaskList", query_vector, 5000)).size(), 50u);
  EXPECT_TRUE(graph->Search(MakeQuery("Episode", query_vector, 5)).empty());

  // Floor.
  SearchQuery floored = MakeQuery("Instruction", query_vector, 5000);
  floored.floor = 0.3;
  const std::vector<Hit> above = graph->Search(floored);
  const auto expected_above = std::count_if(expected.begin(), expected.end(), [](const Hit& h) { return h.similarity >= 0.3; });
  ASSERT_GT(expected_above, 0);
  EXPECT_EQ(static_cast<std::ptrdiff_t>(above.size()), expected_above);
  for (const Hit& hit : above) EXPECT_GE(hit.similarity, 0.3);
  floored.floor = 1.5;
  EXPECT_TRUE(graph->Search(floored).empty());

  // Accept: called best first, until k accept; only accepted nodes are hits.
  SearchQuery odd = MakeQuery("Instruction", query_vector, 4);
  std::vector<std::int64_t> asked;
  odd.accept = [&asked](std::int64_t id) {
    asked.push_back(id);
    return id % 2 == 1;
  };
  const std::vector<Hit> odd_hits = graph->Search(odd);
  std::vector<std::int64_t> expected_odd;
  std::vector<std::int64_t> expected_asked;
  for (const Hit& hit : expected) {
    if (expected_odd.size() == 4) break;
    expected_asked.push_back(hit.node_id);
    if (hit.node_id % 2 == 1) expected_odd.push_back(hit.node_id);
  }
  std::vector<std::int64_t> odd_ids;
  for (const Hit& hit : odd_hits) odd_ids.push_back(hit.node_id);
  EXPECT_EQ(odd_ids, expected_odd);
  EXPECT_EQ(asked, expected_asked);
}

TEST_F(GraphStoreTest, AnotherEmbedderModelOrDimensionIsRefusedAndNothingIsWritten) {
  auto graph = GraphStore::Open(File());
  std::mt19937_64 rng(1);
  graph->AddNode(MakeNode("Instruction", "first", RandomUnit(rng)));
  ASSERT_EQ(graph->Embedder(), std::make_pair(std::string(kModel), kDimension));
  const std::int64_t before = graph->Stats().nodes;

  const std::string model = MessageOf<InputError>(
      [&] { graph->AddNode(MakeNode("Instruction", "other-model", RandomUnit(rng), "other-embedder/16")); });
  EXPECT_NE(model.find(kModel), std::string::npos) << model;
  EXPECT_NE(model.find("other-embedder/16"), std::string::npos) << model;
  const std::string dimension =
      MessageOf<InputError>([&] { graph->AddNode(MakeNode("Instruction", "other-dimension", RandomUnit(rng, 8))); });
  EXPECT_NE(dimension.find(kModel), std::string::npos) << dimension;
  EXPECT_NE(dimension.find("(8 values)"), std::string::npos) << dimension;
  EXPECT_EQ(graph->Stats().nodes, before);
  EXPECT_EQ(graph->Stats().embeddings, 1);
  EXPECT_FALSE(graph->FindNode("other-model").has_value());
  EXPECT_FALSE(graph->FindNode("other-dimension").has_value());

  // Inside a larger write, the whole write is undone.
  EXPECT_THROW(graph->Write([&] {
    graph->AddNode(MakeNode("Instruction", "fine", RandomUnit(rng)));
    graph->AddNode(MakeNode("Instruction", "wrong", RandomUnit(rng), "other-embedder/16"));
  }),
               InputError);
  EXPECT_EQ(graph->Stats().nodes, before);
  EXPECT_FALSE(graph->FindNode("fine").has_value());

  // A query from another embedder is refused too, naming both.
  SearchQuery query = MakeQuery("Instruction", RandomUnit(rng), 3);
  query.model = "other-embedder/16";
  const std::string search = MessageOf<InputError>([&] { graph->Search(query); });
  EXPECT_NE(search.find(kModel), std::string::npos) << search;
  EXPECT_NE(search.find("other-embedder/16"), std::string::npos) << search;
  EXPECT_THROW(graph->Search(MakeQuery("Instruction", RandomUnit(rng, 8), 3)), InputError);
  // The embedder survives a reopen.
  graph.reset();
  graph = GraphStore::Open(File());
  EXPECT_EQ(graph->Embedder(), std::make_pair(std::string(kModel), kDimension));
  EXPECT_THROW(graph->AddNode(MakeNode("Instruction", "later", RandomUnit(rng), "other-embedder/16")), InputError);
}

TEST_F(GraphStoreTest, AReadOnlyStoreRefusesWritesAndLeavesTheFileAsItWas) {
  std::mt19937_64 rng(2);
  std::int64_t a = 0;
  std::int64_t b = 0;
  {
    auto graph = GraphStore::Open(File());
    a = graph->AddNode(MakeNode("Instruction", "a", RandomUnit(rng)));
    b = graph->AddNode(MakeNode("TaskList", "b"));
  }
  const std::string bytes = ReadBytes(File());
  ASSERT_FALSE(bytes.empty());
  {
    auto graph = GraphStore::Open(File(), sqlite::Access::kReadOnly);
    EXPECT_TRUE(graph->read_only());
    EXPECT_EQ(graph->Stats().nodes, 2);
    EXPECT_EQ(graph->Search(MakeQuery("Instruction", RandomUnit(rng), 3)).size(), 1u);
    const std::string message = MessageOf<StorageError>([&] { graph->AddNode(MakeNode("Instruction", "c", RandomUnit(rng))); });
    EXPECT_NE(message.find("read-only"), std::string::npos) << message;
    EXPECT_THROW(graph->AddNode(MakeNode("Episode", "d")), StorageError);
    EXPECT_THROW(graph->AddEdge(a, b, "HAS_TASKS"), StorageError);
    bool ran = false;
    EXPECT_THROW(graph->Write([&ran] { ran = true; }), StorageError);
    EXPECT_FALSE(ran);
    EXPECT_EQ(graph->Stats().nodes, 2);
    EXPECT_EQ(graph->Stats().edges, 0);
  }
  EXPECT_EQ(ReadBytes(File()), bytes);
  EXPECT_THROW(GraphStore::Open(File("missing.db"), sqlite::Access::kReadOnly), StorageError);
  EXPECT_FALSE(std::filesystem::exists(File("missing.db")));
}

TEST_F(GraphStoreTest, AFileOfANewerSchemaIsRefusedAndLeftAsItWas) {
  {
    auto graph = GraphStore::Open(File());
    graph->AddNode(MakeNode("Episode", "episode/1"));
  }
  {
    sqlite::Database db(File(), "test fixture");
    db.SetMeta("kg_meta", "schema_version", "99");
  }
  const std::string bytes = ReadBytes(File());
  for (const sqlite::Access access : {sqlite::Access::kReadWrite, sqlite::Access::kReadOnly}) {
    const std::string message = MessageOf<StorageError>([&] { GraphStore::Open(File(), access); });
    EXPECT_NE(message.find("newer"), std::string::npos) << message;
    EXPECT_NE(message.find(File().string()), std::string::npos) << message;
    EXPECT_EQ(ReadBytes(File()), bytes);
  }
}

TEST_F(GraphStoreTest, AFileThatIsNotSqliteIsRefusedAsSuch) {
  {
    std::ofstream out(File("notes.db"));
    for (int i = 0; i < 100; ++i) out << "this is a text file, line " << i << ", not a knowledge graph\n";
  }
  const std::string bytes = ReadBytes(File("notes.db"));
  const std::string message = MessageOf<StorageError>([&] { GraphStore::Open(File("notes.db")); });
  EXPECT_NE(message.find("not a SQLite database"), std::string::npos) << message;
  EXPECT_NE(message.find("notes.db"), std::string::npos) << message;
  EXPECT_EQ(ReadBytes(File("notes.db")), bytes);
}

TEST_F(GraphStoreTest, AVersion1FileIsMigratedAndKeepsItsRows) {
  std::mt19937_64 rng(3);
  const std::vector<float> vector = RandomUnit(rng);
  {
    sqlite::Database db(File(), "version 1 fixture");
    db.Exec("CREATE TABLE kg_meta(name TEXT PRIMARY KEY, value TEXT NOT NULL)");
    db.Exec(kVersion1Ddl);
    db.SetMeta("kg_meta", "schema_version", "1");
    db.SetMeta("kg_meta", "embedder_model", kModel);
    db.SetMeta("kg_meta", "embedder_dimension", std::to_string(kDimension));
    db.Exec("INSERT INTO kg_nodes(node_id, kind, key, properties, text) VALUES"
            "(1, 'Episode', 'episode/1', '{\"seed\":1}', ''),"
            "(2, 'Instruction', 'episode/1/instruction/0', '{}', 'put the red cube on the tray')");
    sqlite::Statement insert(db, "INSERT INTO kg_embeddings(node_id, dimension, vector) VALUES(2, ?, ?)");
    insert.Bind(1, std::int64_t{kDimension}).BindBlob(2, vector.data(), vector.size() * sizeof(float));
    insert.Step();
    db.Exec("INSERT INTO kg_edges(source, target, kind, properties) VALUES(1, 2, 'HAS_INSTRUCTION', '{}')");
  }
  {
    auto graph = GraphStore::Open(File());
    EXPECT_EQ(graph->opened_version(), 1);
    const GraphStats stats = graph->Stats();
    EXPECT_EQ(stats.schema_version, kSchemaVersion);
    EXPECT_EQ(stats.schema_version, 2);
    EXPECT_EQ(stats.nodes, 2);
    EXPECT_EQ(stats.edges, 1);
    EXPECT_EQ(stats.embeddings, 1);
    EXPECT_EQ(graph->GetNode(1).properties, json({{"seed", 1}}));
    EXPECT_EQ(graph->GetNode(2).text, "put the red cube on the tray");
    ASSERT_EQ(graph->EdgesTo(2, "HAS_INSTRUCTION").size(), 1u);
    const std::vector<Hit> hits = graph->Search(MakeQuery("Instruction", vector, 3));
    ASSERT_EQ(hits.size(), 1u);
    EXPECT_EQ(hits[0].node_id, 2);
    graph->AddNode(MakeNode("Instruction", "new", RandomUnit(rng)));  // and it takes new rows
  }
  sqlite::Database db(File(), "check");
  sqlite::Statement index(db, "SELECT count(*) FROM sqlite_master WHERE type = 'index' AND name = 'kg_edges_target'");
  ASSERT_TRUE(index.Step());
  EXPECT_EQ(index.Int(0), 1);
  auto graph = GraphStore::Open(File());
  EXPECT_EQ(graph->opened_version(), 2);
  EXPECT_EQ(graph->Stats().nodes, 3);
}

TEST_F(GraphStoreTest, BadInputIsAnInputErrorAndStoresNothing) {
  auto graph = GraphStore::Open(File());
  NewNode array = MakeNode("Episode", "array");
  array.properties = json::array({1, 2});
  EXPECT_THROW(graph->AddNode(array), InputError);
  NewNode text = MakeNode("Episode", "text");
  text.properties = "a string";
  EXPECT_THROW(graph->AddNode(text), InputError);
  NewNode null = MakeNode("Episode", "null");
  null.properties = nullptr;
  EXPECT_THROW(graph->AddNode(null), InputError);

  std::mt19937_64 rng(4);
  std::vector<float> nan = RandomUnit(rng);
  nan[3] = std::numeric_limits<float>::quiet_NaN();
  const std::string message = MessageOf<InputError>([&] { graph->AddNode(MakeNode("Instruction", "nan", nan)); });
  EXPECT_NE(message.find("not finite"), std::string::npos) << message;
  std::vector<float> infinite = RandomUnit(rng);
  infinite[0] = std::numeric_limits<float>::infinity();
  EXPECT_THROW(graph->AddNode(MakeNode("Instruction", "inf", infinite)), InputError);
  NewNode empty_vector = MakeNode("Instruction", "empty-vector");
  empty_vector.embedding = Embedding{kModel, {}};
  EXPECT_THROW(graph->AddNode(empty_vector), InputError);
  NewNode no_model = MakeNode("Instruction", "no-model", RandomUnit(rng));
  no_model.embedding->model.clear();
  EXPECT_THROW(graph->AddNode(no_model), InputError);

  EXPECT_THROW(graph->AddNode(MakeNode("Episode", "")), InputError);
  EXPECT_THROW(graph->AddNode(MakeNode("", "no-kind")), InputError);
  EXPECT_THROW(graph->AddNode(MakeNode("Episode", std::string(kMaxKeyBytes + 1, 'k'))), InputError);
  EXPECT_EQ(graph->Stats().nodes, 0);
  EXPECT_EQ(graph->Stats().embeddings, 0);
  EXPECT_FALSE(graph->Embedder().has_value());  // the bad vectors did not fix the embedder

  const std::int64_t a = graph->AddNode(MakeNode("Episode", "a"));
  EXPECT_THROW(graph->AddEdge(a, a, "SELF", json::array()), InputError);
  EXPECT_EQ(graph->Stats().edges, 0);
}

TEST_F(GraphStoreTest, AWriteThatThrowsStoresNothingAndSearchForgetsItsNodes) {
  auto graph = GraphStore::Open(File());
  std::mt19937_64 rng(5);
  const std::vector<float> query_vector = RandomUnit(rng);
  const std::int64_t kept = graph->AddNode(MakeNode("Instruction", "kept", RandomUnit(rng)));
  ASSERT_EQ(graph->Search(MakeQuery("Instruction", query_vector, 5)).size(), 1u);  // the vectors are loaded

  EXPECT_THROW(graph->Write([&] {
    const std::int64_t a = graph->AddNode(MakeNode("Instruction", "rolled-back/a", query_vector));
    const std::int64_t b = graph->AddNode(MakeNode("Instruction", "rolled-back/b", query_vector));
    graph->AddEdge(a, b, "REVISED_TO");
    throw std::runtime_error("the planner failed");
  }),
               std::runtime_error);
  const GraphStats stats = graph->Stats();
  EXPECT_EQ(stats.nodes, 1);
  EXPECT_EQ(stats.edges, 0);
  EXPECT_EQ(stats.embeddings, 1);
  EXPECT_FALSE(graph->FindNode("rolled-back/a").has_value());
  const std::vector<Hit> hits = graph->Search(MakeQuery("Instruction", query_vector, 5));
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_EQ(hits[0].node_id, kept);

  // A graph whose first vector was rolled back has no embedder yet: another one may start it.
  auto fresh = GraphStore::Open(File("fresh.db"));
  EXPECT_THROW(fresh->Write([&] {
    fresh->AddNode(MakeNode("Instruction", "x", RandomUnit(rng), "first-embedder/16"));
    throw std::runtime_error("undo");
  }),
               std::runtime_error);
  EXPECT_FALSE(fresh->Embedder().has_value());
  fresh->AddNode(MakeNode("Instruction", "y", RandomUnit(rng)));
  EXPECT_EQ(fresh->Embedder(), std::make_pair(std::string(kModel), kDimension));
  // Nested writes are one transaction: the inner one is undone with the outer.
  EXPECT_THROW(fresh->Write([&] {
    fresh->Write([&] { fresh->AddNode(MakeNode("Episode", "inner")); });
    throw std::runtime_error("outer fails");
  }),
               std::runtime_error);
  EXPECT_FALSE(fresh->FindNode("inner").has_value());
}

TEST_F(GraphStoreTest, TwoStoresOnOneFileSeeEachOthersNodes) {
  std::mt19937_64 rng(6);
  const std::vector<float> query_vector = RandomUnit(rng);
  auto writer = GraphStore::Open(File());
  writer->AddNode(MakeNode("Instruction", "first", RandomUnit(rng)));
  auto reader = GraphStore::Open(File());
  ASSERT_EQ(reader->Search(MakeQuery("Instruction", query_vector, 5)).size(), 1u);  // loads its vectors

  const std::int64_t near = writer->AddNode(MakeNode("Instruction", "near", query_vector));
  const std::vector<Hit> hits = reader->Search(MakeQuery("Instruction", query_vector, 5));
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_EQ(hits[0].node_id, near);
  EXPECT_NEAR(hits[0].similarity, 1.0, 1e-5);
  EXPECT_TRUE(reader->FindNode("near").has_value());

  // And the other way round, with a read-only reader.
  auto frozen = GraphStore::Open(File(), sqlite::Access::kReadOnly);
  ASSERT_EQ(frozen->Search(MakeQuery("Instruction", query_vector, 5)).size(), 2u);
  reader->AddNode(MakeNode("Instruction", "third", RandomUnit(rng)));
  EXPECT_EQ(frozen->Search(MakeQuery("Instruction", query_vector, 5)).size(), 3u);
  EXPECT_EQ(writer->Search(MakeQuery("Instruction", query_vector, 5)).size(), 3u);
}

// Known bug (see the report on graph_store.cpp): a store opened before the file held any vector
// never learns the embedder another connection recorded, so its Search finds nothing.
TEST_F(GraphStoreTest, AStoreOpenedOnAnEmptyFileLearnsTheEmbedderAnotherOneRecorded) {
  std::mt19937_64 rng(7);
  const std::vector<float> query_vector = RandomUnit(rng);
  auto writer = GraphStore::Open(File());
  auto reader = GraphStore::Open(File());
  const std::int64_t id = writer->AddNode(MakeNode("Instruction", "first", query_vector));
  const std::vector<Hit> hits = reader->Search(MakeQuery("Instruction", query_vector, 5));
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_EQ(hits[0].node_id, id);
  EXPECT_EQ(reader->Embedder(), std::make_pair(std::string(kModel), kDimension));
  EXPECT_THROW(reader->AddNode(MakeNode("Instruction", "other", RandomUnit(rng), "other-embedder/16")), InputError);
}

}  // namespace
}  // namespace kecra::kg
