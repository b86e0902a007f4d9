#include "kecra/runner/suite.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "kecra/core/error.hpp"
#include "kecra/core/paths.hpp"
#include "kecra/core/sha256.hpp"
#include "kecra/core/text.hpp"
#include "kecra/core/yaml_reader.hpp"

namespace kecra::runner {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::vector<std::string> kSettingKeys = {"modes", "llm", "perception", "memory", "demonstrations", "demonstrations_per_prompt"};

// Relative wall time of a trial by category and mode (a single-arm kecra trial is 1), for
// scheduling and shards only; results never depend on these numbers. Measured: the mean
// `timings.total_s` per cell of results/table1.db (the Table 1 run of 900 trials, reference
// planner, rendered perception, 2 workers on the 2-core development VM): single-arm 1.54 /
// 1.49 / 1.08 s, cross-arm 4.02 / 4.11 / 3.15 s, long-horizon 8.00 / 7.55 / 4.27 s for kecra /
// no-kg / prompt-only. Physics dominates them; a remote model adds its latency per call.
double TrialCost(scenario::Category category, agent::AgentMode mode) {
  constexpr double kCost[3][3] = {{1.0, 0.97, 0.70}, {2.61, 2.67, 2.05}, {5.19, 4.90, 2.77}};  // [category][mode]
  const int row = category == scenario::Category::kSingleArm ? 0 : category == scenario::Category::kCrossArm ? 1 : 2;
  const int column = mode == agent::AgentMode::kKecra ? 0 : mode == agent::AgentMode::kNoKg ? 1 : 2;
  return kCost[row][column];
}

// The settings keys of `node` (the suite's top level or a variant) applied over `v`.
void ReadSettings(const YamlReader& r, const YAML::Node& node, const std::string& context, SuiteVariant& v) {
  if (const YAML::Node modes = node["modes"]) {
    v.modes.clear();
    const std::vector<std::string> names = r.StringList(modes, context + "modes");
    if (names.empty()) r.Fail(modes, context + "modes is empty", "at least one of kecra, no-kg, prompt-only");
    for (std::size_t i = 0; i < names.size(); ++i) {
      const auto mode = ValueOf(agent::kAgentModeNames, names[i]);
      if (!mode) r.Fail(modes[i], "unknown mode '" + names[i] + "'", NameList(agent::kAgentModeNames));
      if (std::find(v.modes.begin(), v.modes.end(), *mode) != v.modes.end()) r.Fail(modes[i], "mode '" + names[i] + "' twice", "each mode once");
      v.modes.push_back(*mode);
    }
  }
  if (const YAML::Node llm = node["llm"]) {
    const std::string where = context + "llm";
    r.CheckKeys(llm, where, {"backend", "model", "embedding_model", "base_url", "cache", "cache_mode", "seed", "timeout_s"});
    if (llm["backend"]) {
      v.llm.backend = r.String(llm["backend"], where + ".backend");
      if (v.llm.backend != "reference" && v.llm.backend != "openai") r.Fail(llm["backend"], where + ".backend is '" + v.llm.backend + "'", "reference or openai");
    }
    if (llm["model"]) v.llm.model = r.String(llm["model"], where + ".model");
    if (llm["embedding_model"]) v.llm.embedding_model = r.String(llm["embedding_model"], where + ".embedding_model");
    if (llm["base_url"]) v.llm.base_url = r.String(llm["base_url"], where + ".base_url");
    if (llm["cache"]) v.llm.cache_path = r.String(llm["cache"], where + ".cache");
    if (llm["cache_mode"]) {
      try {
        v.llm.cache_mode = llm::ParseCacheMode(r.String(llm["cache_mode"], where + ".cache_mode"));
      } catch (const InputError&) {
        r.Fail(llm["cache_mode"], where + ".cache_mode is " + ShownYaml(llm["cache_mode"]), "off, read-write or replay");
      }
    }
    if (llm["seed"]) v.llm.seed = static_cast<std::uint64_t>(r.Integer(llm["seed"], where + ".seed", 0, 2147483647));
    if (llm["timeout_s"]) {
      v.llm.timeout_s = r.Number(llm["timeout_s"], where + ".timeout_s");
      if (!(v.llm.timeout_s >= 0.1 && v.llm.timeout_s <= 3600.0)) {
        r.Fail(llm["timeout_s"], where + ".timeout_s is " + ShownYaml(llm["timeout_s"]), "seconds from 0.1 to 3600");
      }
    }
  }
  if (const YAML::Node perception = node["perception"]) {
    const std::string mode = r.String(perception, context + "perception");
    if (mode != "rendered" && mode != "oracle") r.Fail(perception, context + "perception is '" + mode + "'", "rendered or oracle");
    v.oracle_perception = mode == "oracle";
  }
  if (const YAML::Node memory = node["memory"]) {
    const std::string where = context + "memory";
    r.CheckKeys(memory, where, {"scope", "kg", "k", "floor", "maturity"});
    if (memory["scope"]) {
      const std::string scope = r.String(memory["scope"], where + ".scope");
      if (scope == "file") {
        r.Fail(memory["scope"], where + ".scope is 'file': a suite's streams run in parallel, so a shared graph would make results depend "
                                        "on timing",
               "fresh (a new graph per stream) or frozen (a graph file read only)");
      }
      if (scope != "fresh" && scope != "frozen") r.Fail(memory["scope"], where + ".scope is '" + scope + "'", "fresh or frozen");
      v.memory.scope = memory::ParseMemoryScope(scope);
    }
    if (memory["kg"]) v.memory.file = r.String(memory["kg"], where + ".kg");
    if (memory["k"]) v.memory.retrieval.k = static_cast<int>(r.Integer(memory["k"], where + ".k", 0, 50));
    if (memory["floor"]) {
      v.memory.retrieval.floor = r.Number(memory["floor"], where + ".floor");
      if (v.memory.retrieval.floor < -1 || v.memory.retrieval.floor > 1) r.Fail(memory["floor"], where + ".floor is out of range", "a cosine in [-1, 1]");
    }
    if (memory["maturity"]) v.memory.retrieval.max_corrections = static_cast<int>(r.Integer(memory["maturity"], where + ".maturity", 0, 1000));
    if (v.memory.scope == memory::MemoryScope::kFrozen && v.memory.file.empty()) {
      r.Fail(memory, where + ".scope is frozen without a graph file", "kg: FILE with scope frozen");
    }
  }
  if (const YAML::Node demos = node["demonstrations"]) {
    const std::string text = r.String(demos, context + "demonstrations");
    if (text == "none" || text.empty()) {
      v.demonstrations.clear();
    } else {
      fs::path path = text;
      if (path.is_relative()) path = AssetPath(path);
      if (!fs::is_regular_file(path)) {
        r.Fail(demos, context + "demonstrations file '" + text + "' does not exist (" + path.string() + ")",
               "a demonstrations file under assets/ (e.g. demonstrations/table1.json), an absolute path, or none");
      }
      v.demonstrations = path;
    }
  }
  if (const YAML::Node count = node["demonstrations_per_prompt"]) {
    v.demonstrations_per_prompt = static_cast<int>(r.Integer(count, context + "demonstrations_per_prompt", 0, 50));
  }
}

json VariantJson(const SuiteVariant& v) {
  json modes = json::array();
  for (agent::AgentMode m : v.modes) modes.push_back(agent::AgentModeName(m));
  return {{"name", v.name},
          {"modes", modes},
          {"llm",
           {{"backend", v.llm.backend},
            {"model", harness::ModelNameOf(v.llm)},
            {"embedding_model", v.llm.embedding_model},
            {"base_url", v.llm.base_url},
            {"cache", v.llm.cache_path.string()},
            {"cache_mode", llm::CacheModeName(v.llm.cache_mode)},
            {"seed", v.llm.seed},
            {"timeout_s", v.llm.timeout_s}}},
          {"perception", v.oracle_perception ? "oracle" : "rendered"},
          {"memory",
           {{"scope", NameOf(memory::kMemoryScopeNames, v.memory.scope)},
            {"kg", v.memory.file.string()},
            {"k", v.memory.retrieval.k},
            {"floor", v.memory.retrieval.floor},
            {"maturity", v.memory.retrieval.max_corrections}}},
          {"demonstrations", v.demonstrations.empty() ? std::string("none") : v.demonstrations.filename().string()},
          {"demonstrations_per_prompt", v.demonstrations_per_prompt}};
}

}  // namespace

Suite LoadSuite(const fs::path& path) {
  const YamlReader r(path, "suite", "suite, seed, categories, modes, llm, perception, memory, ...");
  const YAML::Node root = r.Parse();
  std::vector<std::string> top = {"suite", "description", "seed", "categories", "video", "variants"};
  top.insert(top.end(), kSettingKeys.begin(), kSettingKeys.end());
  r.CheckKeys(root, "the suite", top);
  Suite suite;
  suite.path = path;
  suite.name = r.String(r.Required(root, "suite", "the suite", "suite: <name>"), "suite");
  if (suite.name.empty() || suite.name.find_first_of("|/\\ \t") != std::string::npos) {
    r.Fail(root["suite"], "the suite name '" + suite.name + "'", "a non-empty name without spaces, '|', '/' or '\\'");
  }
  if (root["description"]) suite.description = r.String(root["description"], "description");
  if (root["seed"]) suite.seed = static_cast<std::uint64_t>(r.Integer(root["seed"], "seed", 0, 2147483647));
  const YAML::Node categories = r.Required(root, "categories", "the suite", "categories: {single_arm: 100, ...}");
  if (!categories.IsMap() || categories.size() == 0) r.Fail(categories, "categories is " + ShownYaml(categories), "a map of category -> trials");
  std::set<std::string> seen;
  for (const auto& kv : categories) {
    const std::string name = r.String(kv.first, "a category");
    const auto category = scenario::ParseCategory(name);
    if (!category) r.Fail(kv.first, "unknown category '" + name + "'", NameList(scenario::kCategoryNames));
    if (!seen.insert(name).second) r.Fail(kv.first, "category '" + name + "' twice", "each category once");
    CategoryTrials c;
    c.category = *category;
    const std::string where = "categories." + name;
    if (kv.second.IsMap()) {
      r.CheckKeys(kv.second, where, {"trials", "first"});
      c.trials = static_cast<int>(r.Integer(r.Required(kv.second, "trials", where, "trials: N"), where + ".trials", 1, kMaxTrialsPerCategory));
      if (kv.second["first"]) c.first = static_cast<int>(r.Integer(kv.second["first"], where + ".first", 0, kMaxTrialsPerCategory));
    } else {
      c.trials = static_cast<int>(r.Integer(kv.second, where, 1, kMaxTrialsPerCategory));
    }
    suite.categories.push_back(c);
  }
  if (root["video"]) {
    const std::string video = r.String(root["video"], "video");
    const auto policy = ValueOf(kVideoPolicyNames, video);
    if (!policy) r.Fail(root["video"], "video is '" + video + "'", NameList(kVideoPolicyNames));
    suite.video = *policy;
  }
  SuiteVariant base;
  base.modes = {agent::AgentMode::kKecra, agent::AgentMode::kNoKg, agent::AgentMode::kPromptOnly};
  ReadSettings(r, root, "", base);
  if (const YAML::Node variants = root["variants"]) {
    if (!variants.IsSequence() || variants.size() == 0) r.Fail(variants, "variants is " + ShownYaml(variants), "a list of {name: ..., settings}");
    std::set<std::string> names;
    for (std::size_t i = 0; i < variants.size(); ++i) {
      const YAML::Node item = variants[i];
      const std::string where = "variants[" + std::to_string(i) + "]";
      std::vector<std::string> keys = {"name"};
      keys.insert(keys.end(), kSettingKeys.begin(), kSettingKeys.end());
      r.CheckKeys(item, where, keys);
      SuiteVariant v = base;
      v.name = r.String(r.Required(item, "name", where, "name: <variant name>"), where + ".name");
      if (v.name.empty() || v.name.find_first_of("|/\\ \t") != std::string::npos) {
        r.Fail(item["name"], where + ".name '" + v.name + "'", "a non-empty name without spaces, '|', '/' or '\\'");
      }
      if (!names.insert(v.name).second) r.Fail(item["name"], "variant '" + v.name + "' twice", "unique variant names");
      ReadSettings(r, item, where + ".", v);
      suite.variants.push_back(std::move(v));
    }
  } else {
    suite.variants.push_back(std::move(base));
  }
  return suite;
}

fs::path FindSuite(const std::string& path_or_name) {
  if (fs::is_regular_file(path_or_name)) return path_or_name;
  const fs::path named = DataDir() / "bench" / "suites" / (path_or_name + ".yaml");
  if (fs::is_regular_file(named)) return named;
  throw InputError("suite '" + path_or_name + "' not found (neither a file nor " + named.string() + ")");
}

std::vector<StreamSpec> StreamsOf(const Suite& suite) {
  std::vector<StreamSpec> out;
  for (std::size_t v = 0; v < suite.variants.size(); ++v) {
    const SuiteVariant& variant = suite.variants[v];
    for (const CategoryTrials& c : suite.categories) {
      for (agent::AgentMode mode : variant.modes) {
        StreamSpec s;
        s.variant = static_cast<int>(v);
        s.category = c.category;
        s.mode = mode;
        s.model = harness::ModelNameOf(variant.llm);
        s.first = c.first;
        s.trials = c.trials;
        s.expected_cost = c.trials * TrialCost(c.category, mode);
        s.key = variant.name + "|" + scenario::CategoryName(c.category) + "|" + agent::AgentModeName(mode) + "|" + s.model;
        s.label = (variant.name.empty() ? "" : variant.name + " ") + scenario::CategoryName(c.category) + " " + agent::AgentModeName(mode);
        out.push_back(std::move(s));
      }
    }
  }
  return out;
}

std::vector<StreamSpec> ShardOf(const std::vector<StreamSpec>& streams, int shard, int count) {
  if (count < 1 || shard < 1 || shard > count) {
    throw InputError("shard " + std::to_string(shard) + "/" + std::to_string(count) + " is out of range; expected K/N with 1 <= K <= N");
  }
  if (static_cast<std::size_t>(count) > streams.size()) {
    throw InputError(std::to_string(count) + " shards for " + std::to_string(streams.size()) +
                     " streams: a stream is never split (its memory accumulates in order); use at most " + std::to_string(streams.size()) +
                     " shards");
  }
  std::vector<std::size_t> order(streams.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return streams[a].expected_cost > streams[b].expected_cost; });
  std::vector<double> load(static_cast<std::size_t>(count), 0.0);
  std::vector<int> owner(streams.size(), 0);
  for (std::size_t i : order) {
    const std::size_t lightest = static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    load[lightest] += streams[i].expected_cost;
    owner[i] = static_cast<int>(lightest) + 1;
  }
  std::vector<StreamSpec> out;
  for (std::size_t i = 0; i < streams.size(); ++i) {
    if (owner[i] == shard) out.push_back(streams[i]);
  }
  return out;
}

json ResolvedSuite(const Suite& suite) {
  json categories = json::array();
  for (const CategoryTrials& c : suite.categories) {
    categories.push_back({{"category", scenario::CategoryName(c.category)}, {"trials", c.trials}, {"first", c.first}});
  }
  json variants = json::array();
  for (const SuiteVariant& v : suite.variants) variants.push_back(VariantJson(v));
  return {{"suite", suite.name},          {"description", suite.description},
          {"path", suite.path.string()},  {"seed", suite.seed},
          {"categories", categories},     {"variants", variants},
          {"video", NameOf(kVideoPolicyNames, suite.video)}};
}

void OverrideLlmTransport(Suite& suite, const LlmTransport& transport) {
  for (SuiteVariant& v : suite.variants) {
    if (!transport.base_url.empty()) v.llm.base_url = transport.base_url;
    if (!transport.cache_path.empty()) v.llm.cache_path = transport.cache_path;
  }
}

std::string SuiteHash(const Suite& suite) {
  json resolved = ResolvedSuite(suite);
  resolved.erase("path");
  resolved.erase("description");
  resolved.erase("video");  // videos do not change results
  for (json& variant : resolved["variants"]) {
    // Where the answers come from, not what they are: a cluster's shards each have their own
    // cache file, and a server may move between a run and its resumption.
    for (const char* transport : {"base_url", "cache", "cache_mode", "timeout_s"}) variant["llm"].erase(transport);
  }
  return Sha256Hex(resolved.dump());
}

}  // namespace kecra::runner
