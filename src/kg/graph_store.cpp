#include "kecra/kg/graph_store.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "kecra/core/error.hpp"

namespace kecra::kg {
namespace {

using nlohmann::json;

constexpr const char* kMeta = "kg_meta";

// Version 1: nodes, embeddings, edges. Version 2: an index for walking edges backwards.
const std::vector<sqlite::Migration>& Migrations() {
  static const std::vector<sqlite::Migration> steps = {
      {1,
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
       "  UNIQUE(source, target, kind));"},
      {2, "CREATE INDEX kg_edges_target ON kg_edges(target, kind);"},
  };
  return steps;
}

json ParseProperties(const std::string& text, const std::string& where) {
  json value = json::parse(text, nullptr, false);
  if (value.is_discarded() || !value.is_object()) throw StorageError(where + " has properties that are not a JSON object");
  return value;
}

std::string DumpProperties(const json& properties, const std::string& what) {
  if (!properties.is_object()) throw InputError(what + ": properties must be a JSON object, not " + std::string(properties.type_name()));
  std::string text;
  try {
    text = properties.dump();
  } catch (const json::exception& e) {
    throw InputError(what + ": properties cannot be written as JSON: " + e.what());
  }
  if (text.size() > kMaxPropertiesBytes) {
    throw InputError(what + ": properties take " + std::to_string(text.size()) + " bytes, over the limit of " +
                     std::to_string(kMaxPropertiesBytes));
  }
  return text;
}

// The file and its WAL, bytes.
std::int64_t FileBytes(const std::filesystem::path& path) {
  if (path.string() == ":memory:") return 0;
  std::int64_t total = 0;
  std::error_code error;
  for (const std::string& suffix : {std::string(), std::string("-wal")}) {
    const auto size = std::filesystem::file_size(path.string() + suffix, error);
    if (!error) total += static_cast<std::int64_t>(size);
  }
  return total;
}

}  // namespace

std::unique_ptr<GraphStore> GraphStore::Open(const std::filesystem::path& path, sqlite::Access access) {
  auto db = std::make_unique<sqlite::Database>(path, "knowledge graph", access);
  // 16 KiB pages for a new file (an existing one keeps its own): a row of a 512-value vector
  // (2 KB) then shares its page with six others instead of leaving half of a 4 KiB page unused.
  if (access == sqlite::Access::kReadWrite) db->Exec("PRAGMA page_size=16384; PRAGMA synchronous=NORMAL; PRAGMA foreign_keys=ON");
  const int before = db->Migrate(kMeta, Migrations());
  std::unique_ptr<GraphStore> store(new GraphStore(std::move(db)));
  store->opened_version_ = before;
  store->Refresh();
  return store;
}

void GraphStore::Refresh() {
  sqlite::Statement version(*db_, "PRAGMA data_version");
  const std::int64_t now = version.Step() ? version.Int(0) : 0;
  if (now == data_version_) return;
  data_version_ = now;
  indexes_.clear();
  const auto model = db_->Meta(kMeta, "embedder_model");
  const auto dimension = db_->Meta(kMeta, "embedder_dimension");
  embedder_.reset();
  if (!model || !dimension) return;
  int value = 0;
  try {
    value = std::stoi(*dimension);
  } catch (const std::exception&) {
    value = 0;
  }
  if (value <= 0 || value > kMaxDimension) {
    throw StorageError(db_->Where() + " records embedder dimension '" + *dimension + "', which is not a vector length");
  }
  embedder_ = std::make_pair(*model, value);
}

GraphStore::GraphStore(std::unique_ptr<sqlite::Database> db) : db_(std::move(db)) {}

GraphStore::~GraphStore() = default;

void GraphStore::Write(const std::function<void()>& write) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  if (db_->read_only()) throw StorageError(db_->Where() + " is read-only (frozen): nothing was written");
  if (in_write_) {  // nested: part of the outer transaction
    write();
    return;
  }
  in_write_ = true;
  try {
    sqlite::Transaction transaction(*db_);
    Refresh();  // another connection may have written since: see its embedder and rows
    write();
    transaction.Commit();
  } catch (...) {
    in_write_ = false;
    data_version_ = -1;  // the vectors and embedder may hold what was rolled back: reload on next use
    indexes_.clear();
    throw;
  }
  in_write_ = false;
}

void GraphStore::CheckEmbedding(const NewNode& node) {
  const Embedding& e = *node.embedding;
  const std::string what = "node '" + node.key + "'";
  if (e.model.empty()) throw InputError(what + ": its embedding names no embedder model");
  if (e.vector.empty() || e.vector.size() > static_cast<std::size_t>(kMaxDimension)) {
    throw InputError(what + ": its embedding has " + std::to_string(e.vector.size()) + " values (expected 1 to " +
                     std::to_string(kMaxDimension) + ")");
  }
  for (std::size_t i = 0; i < e.vector.size(); ++i) {
    if (!std::isfinite(e.vector[i])) throw InputError(what + ": embedding value " + std::to_string(i) + " is not finite");
  }
  if (embedder_ && (embedder_->first != e.model || embedder_->second != static_cast<int>(e.vector.size()))) {
    throw InputError(db_->Where() + " holds embeddings of '" + embedder_->first + "' (" + std::to_string(embedder_->second) +
                     " values); " + what + " comes from '" + e.model + "' (" + std::to_string(e.vector.size()) +
                     " values): use one embedder per graph file (nothing was written)");
  }
}

std::int64_t GraphStore::AddNode(const NewNode& node) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  if (node.kind.empty() || node.key.empty()) throw InputError("a knowledge-graph node needs a kind and a key (key '" + node.key + "')");
  if (node.key.size() > kMaxKeyBytes) {
    throw InputError("node key of " + std::to_string(node.key.size()) + " bytes is over the limit of " + std::to_string(kMaxKeyBytes));
  }
  const std::string properties = DumpProperties(node.properties, "node '" + node.key + "'");
  std::int64_t id = 0;
  Write([&] {
    if (auto existing = FindNode(node.key)) {
      id = existing->id;
      return;
    }
    if (node.embedding) CheckEmbedding(node);
    sqlite::Statement insert(*db_, "INSERT INTO kg_nodes(kind, key, properties, text) VALUES(?, ?, ?, ?)");
    insert.Bind(1, node.kind).Bind(2, node.key).Bind(3, properties).Bind(4, node.text);
    insert.Step();
    id = db_->LastInsertId();
    if (!node.embedding) return;
    const std::vector<float>& v = node.embedding->vector;
    sqlite::Statement vector(*db_, "INSERT INTO kg_embeddings(node_id, dimension, vector) VALUES(?, ?, ?)");
    vector.Bind(1, id).Bind(2, static_cast<std::int64_t>(v.size())).BindBlob(3, v.data(), v.size() * sizeof(float));
    vector.Step();
    if (!embedder_) {
      embedder_ = std::make_pair(node.embedding->model, static_cast<int>(v.size()));
      db_->SetMeta(kMeta, "embedder_model", embedder_->first);
      db_->SetMeta(kMeta, "embedder_dimension", std::to_string(embedder_->second));
    }
    if (auto it = indexes_.find(node.kind); it != indexes_.end()) {
      it->second.ids.push_back(id);
      it->second.values.insert(it->second.values.end(), v.begin(), v.end());
    }
  });
  return id;
}

std::int64_t GraphStore::AddEdge(std::int64_t source, std::int64_t target, const std::string& kind, const json& properties) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  if (kind.empty()) throw InputError("a knowledge-graph edge needs a kind");
  const std::string text = DumpProperties(properties, "edge " + kind);
  std::int64_t id = 0;
  Write([&] {
    for (std::int64_t end : {source, target}) GetNode(end);  // InputError for an unknown node
    sqlite::Statement find(*db_, "SELECT edge_id FROM kg_edges WHERE source = ? AND target = ? AND kind = ?");
    find.Bind(1, source).Bind(2, target).Bind(3, kind);
    if (find.Step()) {
      id = find.Int(0);
      return;
    }
    sqlite::Statement insert(*db_, "INSERT INTO kg_edges(source, target, kind, properties) VALUES(?, ?, ?, ?)");
    insert.Bind(1, source).Bind(2, target).Bind(3, kind).Bind(4, text);
    insert.Step();
    id = db_->LastInsertId();
  });
  return id;
}

Node GraphStore::ReadNode(const sqlite::Statement& row) const {
  Node node;
  node.id = row.Int(0);
  node.kind = row.Text(1);
  node.key = row.Text(2);
  node.properties = ParseProperties(row.Text(3), db_->Where() + ": node " + std::to_string(node.id));
  node.text = row.Text(4);
  node.created_at = row.Text(5);
  return node;
}

Node GraphStore::GetNode(std::int64_t id) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  sqlite::Statement select(*db_, "SELECT node_id, kind, key, properties, text, created_at FROM kg_nodes WHERE node_id = ?");
  select.Bind(1, id);
  if (!select.Step()) throw InputError("node " + std::to_string(id) + " does not exist in " + db_->Where());
  return ReadNode(select);
}

std::optional<Node> GraphStore::FindNode(const std::string& key) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  sqlite::Statement select(*db_, "SELECT node_id, kind, key, properties, text, created_at FROM kg_nodes WHERE key = ?");
  select.Bind(1, key);
  if (!select.Step()) return std::nullopt;
  return ReadNode(select);
}

std::vector<Node> GraphStore::Nodes(const std::string& kind, std::int64_t limit) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  sqlite::Statement select(*db_, std::string("SELECT node_id, kind, key, properties, text, created_at FROM kg_nodes") +
                                     (kind.empty() ? " WHERE ?1 = ''" : " WHERE kind = ?1") + " ORDER BY node_id LIMIT ?2");
  select.Bind(1, kind).Bind(2, limit > 0 ? limit : std::int64_t{-1});
  std::vector<Node> out;
  while (select.Step()) out.push_back(ReadNode(select));
  return out;
}

std::vector<Edge> GraphStore::ReadEdges(sqlite::Statement& select) {
  std::vector<Edge> out;
  while (select.Step()) {
    Edge edge;
    edge.id = select.Int(0);
    edge.source = select.Int(1);
    edge.target = select.Int(2);
    edge.kind = select.Text(3);
    edge.properties = ParseProperties(select.Text(4), db_->Where() + ": edge " + std::to_string(edge.id));
    out.push_back(std::move(edge));
  }
  return out;
}

std::vector<Edge> GraphStore::Edges() {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  sqlite::Statement select(*db_, "SELECT edge_id, source, target, kind, properties FROM kg_edges ORDER BY edge_id");
  return ReadEdges(select);
}

std::vector<Edge> GraphStore::EdgesFrom(std::int64_t node, const std::string& kind) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  sqlite::Statement select(*db_, "SELECT edge_id, source, target, kind, properties FROM kg_edges "
                                 "WHERE source = ?1 AND (?2 = '' OR kind = ?2) ORDER BY edge_id");
  select.Bind(1, node).Bind(2, kind);
  return ReadEdges(select);
}

std::vector<Edge> GraphStore::EdgesTo(std::int64_t node, const std::string& kind) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  sqlite::Statement select(*db_, "SELECT edge_id, source, target, kind, properties FROM kg_edges "
                                 "WHERE target = ?1 AND (?2 = '' OR kind = ?2) ORDER BY edge_id");
  select.Bind(1, node).Bind(2, kind);
  return ReadEdges(select);
}

std::optional<Embedding> GraphStore::EmbeddingOf(std::int64_t node) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  if (!embedder_) return std::nullopt;
  sqlite::Statement select(*db_, "SELECT dimension, vector FROM kg_embeddings WHERE node_id = ?");
  select.Bind(1, node);
  if (!select.Step()) return std::nullopt;
  Embedding e;
  e.model = embedder_->first;
  e.vector.resize(static_cast<std::size_t>(select.Int(0)));
  if (select.Bytes(1) != e.vector.size() * sizeof(float)) {
    throw StorageError(db_->Where() + ": the vector of node " + std::to_string(node) + " has " + std::to_string(select.Bytes(1)) +
                       " bytes, not " + std::to_string(e.vector.size() * sizeof(float)));
  }
  std::memcpy(e.vector.data(), select.BlobData(1), select.Bytes(1));
  return e;
}

GraphStore::VectorIndex& GraphStore::IndexOf(const std::string& kind) {
  if (auto it = indexes_.find(kind); it != indexes_.end()) return it->second;
  VectorIndex& index = indexes_[kind];
  const std::size_t dimension = embedder_ ? static_cast<std::size_t>(embedder_->second) : 0;
  sqlite::Statement select(*db_, "SELECT e.node_id, e.dimension, e.vector FROM kg_embeddings e JOIN kg_nodes n "
                                 "ON n.node_id = e.node_id WHERE n.kind = ? ORDER BY e.node_id");
  select.Bind(1, kind);
  while (select.Step()) {
    if (static_cast<std::size_t>(select.Int(1)) != dimension || select.Bytes(2) != dimension * sizeof(float)) {
      indexes_.erase(kind);
      throw StorageError(db_->Where() + ": the vector of node " + std::to_string(select.Int(0)) + " has " +
                         std::to_string(select.Int(1)) + " values, the graph's embedder " + std::to_string(dimension));
    }
    index.ids.push_back(select.Int(0));
    const auto* values = static_cast<const float*>(select.BlobData(2));
    index.values.insert(index.values.end(), values, values + dimension);
  }
  return index;
}

std::vector<Hit> GraphStore::Search(const SearchQuery& query) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  for (float value : query.vector) {
    if (!std::isfinite(value)) throw InputError("a knowledge-graph search vector holds a value that is not finite");
  }
  Refresh();  // another connection may have written since the vectors were loaded
  if (query.k <= 0 || !embedder_) return {};
  if (query.model != embedder_->first || static_cast<int>(query.vector.size()) != embedder_->second) {
    throw InputError(db_->Where() + " holds embeddings of '" + embedder_->first + "' (" + std::to_string(embedder_->second) +
                     " values); the query comes from '" + query.model + "' (" + std::to_string(query.vector.size()) +
                     " values): search with the embedder the graph was built with");
  }
  const VectorIndex& index = IndexOf(query.kind);
  const auto rows = static_cast<Eigen::Index>(index.ids.size());
  const auto dimension = static_cast<Eigen::Index>(query.vector.size());
  // Every cosine at once: the stored unit vectors (one per column) times the query, vectorised by Eigen.
  const Eigen::Map<const Eigen::MatrixXf> vectors(index.values.data(), dimension, rows);
  const Eigen::Map<const Eigen::VectorXf> q(query.vector.data(), dimension);
  const Eigen::VectorXf cosines = vectors.transpose() * q;
  std::vector<Hit> scored;
  for (Eigen::Index row = 0; row < rows; ++row) {
    if (cosines[row] >= query.floor) scored.push_back({index.ids[static_cast<std::size_t>(row)], static_cast<double>(cosines[row])});
  }
  const auto better = [](const Hit& a, const Hit& b) { return a.similarity != b.similarity ? a.similarity > b.similarity : a.node_id < b.node_id; };
  std::vector<Hit> out;
  if (!query.accept) {
    const std::size_t keep = std::min(scored.size(), static_cast<std::size_t>(query.k));
    std::partial_sort(scored.begin(), scored.begin() + static_cast<std::ptrdiff_t>(keep), scored.end(), better);
    scored.resize(keep);
    return scored;
  }
  // Best first, sorting only as far as the filter needs: the first 4k, then twice as many, ...
  std::size_t sorted = 0;
  for (std::size_t next = 0; next < scored.size() && static_cast<int>(out.size()) < query.k; ++next) {
    if (next == sorted) {
      const std::size_t until = std::min(scored.size(), std::max<std::size_t>(4 * static_cast<std::size_t>(query.k), 2 * sorted));
      std::partial_sort(scored.begin() + static_cast<std::ptrdiff_t>(sorted), scored.begin() + static_cast<std::ptrdiff_t>(until),
                        scored.end(), better);
      sorted = until;
    }
    if (query.accept(scored[next].node_id)) out.push_back(scored[next]);
  }
  return out;
}

std::optional<std::pair<std::string, int>> GraphStore::Embedder() {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  Refresh();
  return embedder_;
}

GraphStats GraphStore::Stats() {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  GraphStats stats;
  stats.schema_version = std::stoi(db_->Meta(kMeta, "schema_version").value_or("0"));
  {
    sqlite::Statement select(*db_, "SELECT kind, count(*) FROM kg_nodes GROUP BY kind ORDER BY kind");
    while (select.Step()) {
      stats.nodes_by_kind[select.Text(0)] = select.Int(1);
      stats.nodes += select.Int(1);
    }
  }
  {
    sqlite::Statement select(*db_, "SELECT kind, count(*) FROM kg_edges GROUP BY kind ORDER BY kind");
    while (select.Step()) {
      stats.edges_by_kind[select.Text(0)] = select.Int(1);
      stats.edges += select.Int(1);
    }
  }
  {
    sqlite::Statement select(*db_, "SELECT count(*) FROM kg_embeddings");
    if (select.Step()) stats.embeddings = select.Int(0);
  }
  if (embedder_) {
    stats.embedder_model = embedder_->first;
    stats.embedder_dimension = embedder_->second;
  }
  stats.file_bytes = FileBytes(db_->path());
  return stats;
}

}  // namespace kecra::kg
