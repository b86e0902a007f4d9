// The knowledge graph's store: typed nodes and edges with JSON properties in one SQLite file (the
// embedded default; no server), embeddings as blobs with their embedder's model id, and
// brute-force cosine search over the unit vectors of one kind of node. WAL journal: one writer
// and any number of readers, in this process or others. A store opened read-only (a frozen graph)
// refuses every write and never touches the file.
//
// Schema (version 2; every version's step is in graph_store.cpp and runs forward on open):
//   kg_meta(name TEXT PRIMARY KEY, value TEXT)  -- schema_version; embedder_model, embedder_dimension
//                                                  once the first vector is stored
//   kg_nodes(node_id INTEGER PRIMARY KEY, kind TEXT, key TEXT UNIQUE, properties TEXT (JSON object),
//            text TEXT (what was embedded, or ''), created_at TEXT (UTC ISO 8601))
//   kg_embeddings(node_id INTEGER PRIMARY KEY REFERENCES kg_nodes, dimension INTEGER,
//                 vector BLOB (dimension little-endian float32, unit length))
//   kg_edges(edge_id INTEGER PRIMARY KEY, source INTEGER REFERENCES kg_nodes, target INTEGER
//            REFERENCES kg_nodes, kind TEXT, properties TEXT (JSON object), UNIQUE(source, target, kind))
//   indexes kg_nodes_kind(kind, node_id), kg_edges_target(target, kind)  -- the latter since version 2
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kecra/core/sqlite.hpp"

namespace kecra::kg {

// The newest schema version this build writes.
inline constexpr int kSchemaVersion = 2;

// A vector and the embedder that made it.
struct Embedding {
  std::string model;          // the embedder's ModelId(), e.g. "offline-ngram-v1/512"
  std::vector<float> vector;  // unit length
};

// A node to add. Its key identifies it: adding a key that exists changes nothing.
struct NewNode {
  std::string kind;               // "Episode", "Instruction", "TaskList", ...
  std::string key;                // unique in the graph, e.g. "episode/3f2a.../tasks/0"
  nlohmann::json properties = nlohmann::json::object();
  std::string text;               // the text that was embedded (empty: none)
  std::optional<Embedding> embedding;
};

struct Node {
  std::int64_t id = 0;
  std::string kind;
  std::string key;
  nlohmann::json properties;
  std::string text;
  std::string created_at;
};

struct Edge {
  std::int64_t id = 0;
  std::int64_t source = 0;
  std::int64_t target = 0;
  std::string kind;  // "HAS_INSTRUCTION", "CORRECTED_BY", ...
  nlohmann::json properties;
};

// One search result.
struct Hit {
  std::int64_t node_id = 0;
  double similarity = 0.0;  // cosine, in [-1, 1]
};

// What a similarity search asks for.
struct SearchQuery {
  std::string kind;                 // the kind of node searched
  std::vector<float> vector;        // the query, unit length, from the graph's embedder
  std::string model;                // that embedder's ModelId (must match the graph's)
  int k = 3;                        // at most this many hits
  double floor = -1.0;              // hits below this similarity are dropped
  // Optional: a node is a hit only when this accepts it (called best first, until k accept).
  std::function<bool(std::int64_t node_id)> accept;
};

// Counts for `kecra kg stats` and the benchmark.
struct GraphStats {
  int schema_version = 0;
  std::map<std::string, std::int64_t> nodes_by_kind;
  std::map<std::string, std::int64_t> edges_by_kind;
  std::int64_t nodes = 0;
  std::int64_t edges = 0;
  std::int64_t embeddings = 0;
  std::string embedder_model;  // empty until a vector is stored
  int embedder_dimension = 0;
  std::int64_t file_bytes = 0;  // the file and its WAL (0 in memory)
};

// Limits on what one call may store (bad input gets a clear message instead of a huge file).
inline constexpr std::size_t kMaxKeyBytes = 1024;
inline constexpr std::size_t kMaxPropertiesBytes = 4 * 1024 * 1024;
inline constexpr int kMaxDimension = 16384;

class GraphStore {
 public:
  // Opens or creates the graph at `path` (":memory:" for a private in-memory one), migrating an
  // older schema forward. Read-only: the file must exist at the current version and is never
  // written. Throws StorageError naming the file: not a SQLite database, written by a newer
  // kecra, unreadable.
  static std::unique_ptr<GraphStore> Open(const std::filesystem::path& path,
                                          sqlite::Access access = sqlite::Access::kReadWrite);
  ~GraphStore();
  GraphStore(const GraphStore&) = delete;
  GraphStore& operator=(const GraphStore&) = delete;

  // Runs `write` in one transaction (all of it or nothing is stored). Throws StorageError for a
  // read-only graph before anything runs.
  void Write(const std::function<void()>& write);

  // Adds a node, or returns the id of the node with the same key unchanged (idempotent). Throws
  // InputError for an empty kind or key, a key over kMaxKeyBytes, properties that are not a
  // JSON object or over kMaxPropertiesBytes, or a vector that is empty, not finite, of another
  // dimension or from another embedder than the graph's (naming both); StorageError when read-only.
  std::int64_t AddNode(const NewNode& node);
  // Adds an edge, or returns the existing (source, target, kind) edge's id. Throws InputError for
  // an unknown node id or an empty kind.
  std::int64_t AddEdge(std::int64_t source, std::int64_t target, const std::string& kind,
                       const nlohmann::json& properties = nlohmann::json::object());

  // The node with that id; throws InputError "node 42 does not exist".
  Node GetNode(std::int64_t id);
  // The node with that key, or nullopt.
  std::optional<Node> FindNode(const std::string& key);
  // Every node of `kind` (all kinds when empty), by id; at most `limit` (0: no limit).
  std::vector<Node> Nodes(const std::string& kind = "", std::int64_t limit = 0);
  // Every edge, by id.
  std::vector<Edge> Edges();
  // The edges leaving / entering a node (of `kind` when not empty), by id.
  std::vector<Edge> EdgesFrom(std::int64_t node, const std::string& kind = "");
  std::vector<Edge> EdgesTo(std::int64_t node, const std::string& kind = "");
  // The stored vector of a node, or nullopt.
  std::optional<Embedding> EmbeddingOf(std::int64_t node);

  // The best hits of `query` among the embedded nodes of its kind, best first (ties by id).
  // Throws InputError when the query's model or dimension is not the graph's.
  std::vector<Hit> Search(const SearchQuery& query);
  // The graph's embedder (model id, dimension), or nullopt while it holds no vector.
  std::optional<std::pair<std::string, int>> Embedder();

  GraphStats Stats();
  // The version the file had when it was opened (0: it was new).
  int opened_version() const { return opened_version_; }
  bool read_only() const { return db_->read_only(); }
  const std::filesystem::path& path() const { return db_->path(); }

 private:
  explicit GraphStore(std::unique_ptr<sqlite::Database> db);
  // The vectors of `kind`, loaded on first use and kept in step with AddNode.
  struct VectorIndex {
    std::vector<std::int64_t> ids;
    std::vector<float> values;  // ids.size() × dimension, row-major
  };
  VectorIndex& IndexOf(const std::string& kind);
  // Reloads the embedder and drops the loaded vectors when another connection wrote since.
  void Refresh();
  void CheckEmbedding(const NewNode& node);
  Node ReadNode(const sqlite::Statement& row) const;
  std::vector<Edge> ReadEdges(sqlite::Statement& select);

  std::unique_ptr<sqlite::Database> db_;
  std::recursive_mutex mutex_;
  int opened_version_ = 0;
  std::optional<std::pair<std::string, int>> embedder_;
  std::map<std::string, VectorIndex> indexes_;
  bool in_write_ = false;
  std::int64_t data_version_ = -1;  // PRAGMA data_version when the vectors were loaded
};

}  // namespace kecra::kg
