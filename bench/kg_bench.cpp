// Knowledge-graph benchmark: for graphs of N stored episodes (synthetic, seeded, shaped like the
// agent's state at End), the build time and file size per episode, then the latency of the three
// retrieval points of memory::EpisodeMemory (Plan Tasks, Confirm Tasks, Confirm Poses) with the
// default RetrievalOptions and the offline embedder, the first (cold) query apart, next to a raw
// GraphStore::Search. Also Unfold and Embed alone per episode. Goal: under 5 ms at 10k.
// Usage: kg_bench [--sizes=1000,10000,100000] [--quick] [--queries=200] [--batch=1000]
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bench_context.hpp"
#include "kecra/agent/state.hpp"
#include "kecra/core/sqlite.hpp"
#include "kecra/kg/graph_store.hpp"
#include "kecra/llm/offline_embedder.hpp"
#include "kecra/memory/episode_memory.hpp"

namespace kecra::bench {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Seed of the stored episodes; the queries use another one (same generator, unseen texts).
constexpr std::uint64_t kEpisodeSeed = 20240601;
constexpr std::uint64_t kQuerySeed = 77;

const std::vector<std::string> kColours = {"red",   "blue",  "green", "purple", "yellow", "orange",
                                           "pink",  "white", "black", "grey",   "brown",  "cyan"};
const std::vector<std::string> kNouns = {"cube", "block"};
// An instruction's relation word and the relation the planner resolves it to.
struct RelationWord {
  const char* words;
  vocab::Relation relation;
};
const std::vector<RelationWord> kRelations = {
    {"on", vocab::Relation::kOnTop},          {"on top of", vocab::Relation::kOnTop},
    {"beside", vocab::Relation::kLeftOf},     {"next to", vocab::Relation::kRightOf},
    {"left of", vocab::Relation::kLeftOf},    {"to the right of", vocab::Relation::kRightOf},
    {"behind", vocab::Relation::kBehind},     {"in front of", vocab::Relation::kInFrontOf},
    {"near", vocab::Relation::kAt}};
const std::vector<std::string> kVerbs = {"put", "place", "move", "stack", "set"};
const std::vector<std::string> kOpenings = {"",        "",         "please ",     "could you ", "now ",
                                            "go and ", "carefully ", "I want you to ", "try to ", "quickly "};
const std::vector<std::string> kFillers = {"",
                                           "",
                                           "",
                                           " gently",
                                           " carefully",
                                           " with the left arm",
                                           " with the right arm",
                                           " without knocking anything over",
                                           " so that it is centred",
                                           " and keep it straight",
                                           " about two centimetres away",
                                           " as neatly as you can",
                                           " if it is free",
                                           " slowly",
                                           " for the tower",
                                           " before the timer runs out",
                                           " and leave a small gap",
                                           " exactly"};
const std::vector<std::string> kJoins = {", then ", " and ", ". After that ", ", and finally ", "; next "};
const std::vector<std::string> kSides = {"left", "right", "front", "back"};

// A deterministic source of synthetic episodes and queries (std::mt19937_64, never std::hash).
class EpisodeGenerator {
 public:
  // Seeds the generator; the same seed gives the same sequence of episodes on every run.
  explicit EpisodeGenerator(std::uint64_t seed) : rng_(seed) {}

  // One ended episode as the agent fills AgentState at End in the full (kecra) mode.
  agent::AgentState Episode() {
    agent::AgentState state;
    state.mode = agent::AgentMode::kKecra;
    const int clauses = Uniform(1, 3);
    std::vector<Move> moves;
    for (int i = 0; i < clauses; ++i) moves.push_back(RandomMove());
    state.instruction = InstructionText(moves);
    const int environments = Uniform(1, 2);
    for (int j = 0; j < environments; ++j) state.environments.push_back(EnvironmentText(moves));
    state.environment = state.environments.back();

    const int task_lists = Uniform(1, 3);
    for (int i = 0; i < task_lists; ++i) {
      if (i > 0) moves[static_cast<std::size_t>(Uniform(0, clauses - 1))].relation = Pick(kRelations).relation;
      state.task_lists.push_back(Tasks(moves));
    }
    for (int i = 0; i + 1 < task_lists; ++i) state.task_feedback.push_back(TaskCorrection());
    state.tasks = state.task_lists.back();

    const int executions = Uniform(1, 2);
    for (int j = 0; j < executions; ++j) {
      agent::ExecutionRecord run;
      run.poses = Poses(moves);
      run.report = Report(moves, j + 1 < executions && Chance(0.2));
      state.executions.push_back(std::move(run));
    }
    for (int j = 0; j + 1 < executions; ++j) state.pose_feedback.push_back(PoseCorrection());
    state.poses = state.executions.back().poses;

    state.steps = 2 * task_lists + 2 * executions;
    state.task_round = static_cast<int>(state.task_feedback.size());
    state.pose_round = static_cast<int>(state.pose_feedback.size());
    const bool approved = Chance(0.85);
    state.status = approved ? agent::EpisodeStatus::kApproved : agent::EpisodeStatus::kStepCap;
    state.detail = approved ? "the operator approved the result" : "the step cap was reached";
    return state;
  }

  // An instruction as an operator might type it (a query for Plan Tasks).
  std::string Instruction() {
    std::vector<Move> moves;
    for (int i = Uniform(1, 3); i > 0; --i) moves.push_back(RandomMove());
    return InstructionText(moves);
  }

  // One environment description line (a query's environment).
  std::string Environment() { return EnvironmentText({RandomMove()}); }

  // A free-text correction of a task list, as given at Confirm Tasks.
  std::string TaskCorrection() {
    const std::string a = Object(), b = Object();
    const std::string rel = Pick(kRelations).words;
    switch (Uniform(0, 7)) {
      case 0: return "no, by " + rel + " I mean on its " + Pick(kSides);
      case 1: return "use the " + std::string(Chance(0.5) ? "left" : "right") + " arm for the " + a;
      case 2: return "the " + a + " should go " + rel + " the " + b + ", not " + Pick(kRelations).words + " it";
      case 3: return "pick the " + a + " first" + Pick(kFillers);
      case 4: return "wrong object, I meant the " + a + " and not the " + b;
      case 5: return "stack them the other way round: the " + b + " goes at the bottom";
      case 6: return "you forgot to place the " + a + Pick(kFillers);
      default: return "not " + rel + ", put the " + a + " " + Pick(kRelations).words + " the " + b + " instead";
    }
  }

  // A free-text correction after an execution, as given at Confirm Poses.
  std::string PoseCorrection() {
    const std::string a = Object();
    const std::string cm = std::to_string(Uniform(1, 6));
    switch (Uniform(0, 6)) {
      case 0: return "the " + a + " ended too far to the " + Pick(kSides) + ", move it " + cm + " cm back";
      case 1: return "the grasp of the " + a + " was too high, lower it by " + cm + " cm";
      case 2: return "rotate the gripper a quarter turn before grasping the " + a;
      case 3: return "it dropped the " + a + ", grasp it lower and slower";
      case 4: return "the " + a + " is not centred on the other one, shift it " + cm + " cm to the " + Pick(kSides);
      case 5: return "release the " + a + " a bit higher, it hit the table";
      default: return "the left arm should carry the " + a + Pick(kFillers);
    }
  }

 private:
  // One clause of an instruction: which object goes where.
  struct Move {
    std::string verb, object, reference;
    const char* relation_words = "on";
    vocab::Relation relation = vocab::Relation::kOnTop;
    vocab::Arm arm = vocab::Arm::kRight;
  };

  // An integer in [lo, hi], both included.
  int Uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  // A real in [lo, hi).
  double Real(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  // True with probability p.
  bool Chance(double p) { return std::bernoulli_distribution(p)(rng_); }
  // One element of a list, uniformly.
  template <typename T>
  const T& Pick(const std::vector<T>& items) {
    return items[static_cast<std::size_t>(Uniform(0, static_cast<int>(items.size()) - 1))];
  }
  // A coloured cube or block, e.g. "green block".
  std::string Object() { return Pick(kColours) + " " + Pick(kNouns); }

  // A random clause with two different objects.
  Move RandomMove() {
    Move m;
    m.verb = Pick(kVerbs);
    m.object = Object();
    do m.reference = Object();
    while (m.reference == m.object);
    const RelationWord& r = Pick(kRelations);
    m.relation_words = r.words;
    m.relation = r.relation;
    m.arm = Chance(0.5) ? vocab::Arm::kLeft : vocab::Arm::kRight;
    return m;
  }

  // The instruction of the clauses, with varied openings, fillers and joins.
  std::string InstructionText(const std::vector<Move>& moves) {
    std::string text = Pick(kOpenings);
    for (std::size_t i = 0; i < moves.size(); ++i) {
      const Move& m = moves[i];
      if (i > 0) text += Pick(kJoins);
      text += m.verb + " the " + m.object + " " + m.relation_words + " the " + m.reference + Pick(kFillers);
    }
    return text;
  }

  // An environment description in the perception's wording, for the clauses' objects.
  std::string EnvironmentText(const std::vector<Move>& moves) {
    std::ostringstream text;
    text << std::fixed << std::setprecision(3) << "Environment (simulated perception):\n";
    for (const Move& m : moves) {
      for (const std::string& name : {m.object, m.reference}) {
        text << "- The " << name << " is 0.050 m long, 0.050 m wide and 0.050 m high; its centre is at ("
             << Real(0.3, 0.6) << ", " << Real(-0.3, 0.3) << ", 0.025) m in the left arm's base frame.\n";
      }
    }
    return text.str();
  }

  // A pick and a place per clause.
  std::vector<vocab::SubTask> Tasks(const std::vector<Move>& moves) {
    std::vector<vocab::SubTask> tasks;
    for (const Move& m : moves) {
      vocab::SubTask pick;
      pick.action = vocab::Action::kPick;
      pick.object = m.object;
      pick.arm = m.arm;
      pick.description = "pick up the " + m.object;
      vocab::SubTask place;
      place.action = vocab::Action::kPlace;
      place.object = m.object;
      place.arm = m.arm;
      place.relation = m.relation;
      place.reference = m.reference;
      place.description = "place the " + m.object + " " + vocab::RelationName(m.relation) + " the " + m.reference;
      tasks.push_back(std::move(pick));
      tasks.push_back(std::move(place));
    }
    return tasks;
  }

  // A few 8-value poses per clause (approach, grasp, lift, place, release).
  std::vector<vocab::Pose> Poses(const std::vector<Move>& moves) {
    std::vector<vocab::Pose> poses;
    for (const Move& m : moves) {
      const int count = Uniform(3, 5);
      for (int i = 0; i < count; ++i) {
        vocab::Pose p;
        p.position = Vec3(Real(0.3, 0.6), Real(-0.3, 0.3), Real(0.02, 0.25));
        p.rpy = Vec3(0.0, M_PI, Real(-1.5, 1.5));
        p.arm = m.arm;
        p.gripper_closed = i % 2 == 1;
        poses.push_back(p);
      }
    }
    return poses;
  }

  // What an execution reported: grasp and release events, or a slip (a failure the operator saw).
  motion::ExecutionReport Report(const std::vector<Move>& moves, bool failed) {
    motion::ExecutionReport report;
    int pose = 0;
    for (const Move& m : moves) {
      const std::string arm = m.arm == vocab::Arm::kLeft ? "left" : "right";
      report.events.push_back({0.5 * pose, pose, arm + " gripper grasped " + m.object});
      if (failed) {
        report.events.push_back({0.5 * pose + 0.3, pose + 1, m.object + " slipped from the " + arm + " gripper"});
        report.dropped_objects.push_back(pose);
        break;
      }
      report.events.push_back({0.5 * pose + 1.0, pose + 2, arm + " gripper released " + m.object});
      pose += 3;
    }
    report.sim_seconds = Real(2.0, 9.0);
    return report;
  }

  std::mt19937_64 rng_;
};

// Milliseconds since `start`.
double MsSince(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

// The value below which a fraction `p` of the samples lie (nearest rank).
double Percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(values.size())));
  return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
}

// The largest sample (0 when none).
double Max(const std::vector<double>& values) { return values.empty() ? 0.0 : *std::max_element(values.begin(), values.end()); }

// A temporary folder, removed with everything in it when this goes out of scope.
class TempFolder {
 public:
  // Creates a new, private folder under the system's temp directory.
  TempFolder() {
    std::string pattern = (fs::temp_directory_path() / "kecra_kg_bench.XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed: " + std::string(std::strerror(errno)));
    path_ = pattern;
  }
  // Removes the folder and its files.
  ~TempFolder() {
    std::error_code error;
    fs::remove_all(path_, error);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  // The folder.
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// What the command line asks for.
struct Options {
  std::vector<std::int64_t> sizes = {1000, 10000, 100000};
  int queries = 200;
  int batch = 1000;
};

// The whole positive number that `text` spells, or 0 when it spells none.
std::int64_t PositiveNumber(const std::string& text) {
  std::size_t used = 0;
  long long value = 0;
  try {
    value = std::stoll(text, &used);
  } catch (const std::exception&) {
    return 0;
  }
  return used == text.size() && value > 0 ? value : 0;
}

// Parses "1000,10000" into sizes; throws std::invalid_argument for anything else.
std::vector<std::int64_t> ParseSizes(const std::string& text) {
  std::vector<std::int64_t> sizes;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    const std::int64_t value = PositiveNumber(item);
    if (value == 0) throw std::invalid_argument("size '" + item + "' is not a positive number");
    sizes.push_back(value);
  }
  if (sizes.empty()) throw std::invalid_argument("no sizes given");
  return sizes;
}

// Parses a positive count for option `what`; throws std::invalid_argument naming the text otherwise.
int ParseCount(const std::string& text, const char* what) {
  const std::int64_t value = PositiveNumber(text);
  if (value == 0 || value > 1000000000) throw std::invalid_argument(std::string(what) + " '" + text + "' is not a positive number");
  return static_cast<int>(value);
}

// Parses the command line; exits with a usage message on a bad option.
Options ParseOptions(int argc, char** argv) {
  Options options;
  const char* usage = "usage: kg_bench [--sizes=1000,10000,100000] [--quick] [--queries=200] [--batch=1000]\n";
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    std::string value;
    if (const auto eq = arg.find('='); eq != std::string::npos) {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
    } else if ((arg == "--sizes" || arg == "--queries" || arg == "--batch") && i + 1 < argc) {
      value = argv[++i];
    }
    try {
      if (arg == "--quick") {
        options.sizes = {1000, 10000};
      } else if (arg == "--sizes") {
        options.sizes = ParseSizes(value);
      } else if (arg == "--queries") {
        options.queries = std::max(2, ParseCount(value, "--queries"));
      } else if (arg == "--batch") {
        options.batch = ParseCount(value, "--batch");
      } else if (arg == "--help" || arg == "-h") {
        std::cout << usage;
        std::exit(0);
      } else {
        throw std::invalid_argument("unknown option '" + arg + "'");
      }
    } catch (const std::exception& e) {
      std::cerr << "kg_bench: " << e.what() << "\n" << usage;
      std::exit(2);
    }
  }
  return options;
}

// The texts of an unfolded episode that Store embeds.
std::vector<std::string> EmbeddedTexts(const memory::UnfoldedEpisode& episode) {
  std::vector<std::string> texts;
  for (const auto& n : episode.nodes) {
    if (!n.text.empty()) texts.push_back(n.text);
  }
  return texts;
}

// Median µs of Unfold alone and of embedding an episode's texts alone, over `count` episodes.
void MeasureUnfoldAndEmbed(int count) {
  EpisodeGenerator generator(kEpisodeSeed);
  llm::OfflineEmbedder embedder;
  std::vector<double> unfold_us, embed_us;
  std::size_t nodes = 0, edges = 0, texts = 0;
  for (int i = 0; i < count; ++i) {
    const agent::AgentState state = generator.Episode();
    auto start = Clock::now();
    const memory::UnfoldedEpisode episode = memory::Unfold("bench-" + std::to_string(i), state);
    unfold_us.push_back(MsSince(start) * 1000.0);
    const std::vector<std::string> embedded = EmbeddedTexts(episode);
    start = Clock::now();
    const llm::Embeddings vectors = embedder.Embed(embedded);
    embed_us.push_back(MsSince(start) * 1000.0);
    nodes += episode.nodes.size();
    edges += episode.edges.size();
    texts += vectors.vectors.size();
  }
  const double n = count;
  std::cout << "unfold alone: median " << Median(unfold_us) << " us/episode (p95 " << Percentile(unfold_us, 0.95)
            << "); embed alone: median " << Median(embed_us) << " us/episode (p95 " << Percentile(embed_us, 0.95)
            << "), over " << count << " episodes of " << nodes / n << " nodes, " << edges / n << " edges, "
            << texts / n << " embedded texts on average\n";
}

// The queries of one retrieval run: instruction, environment and corrections of each point.
struct Query {
  std::string instruction, environment, task_correction, pose_correction;
};

// `count` queries from the episode generator under another seed.
std::vector<Query> MakeQueries(int count) {
  EpisodeGenerator generator(kQuerySeed);
  std::vector<Query> queries;
  for (int i = 0; i < count; ++i) {
    Query q;
    q.instruction = generator.Instruction();
    q.environment = generator.Environment();
    q.task_correction = generator.TaskCorrection();
    q.pose_correction = generator.PoseCorrection();
    queries.push_back(std::move(q));
  }
  return queries;
}

// Latency samples of one retrieval point and what it found.
struct PointSamples {
  double cold_ms = 0.0;
  std::vector<double> warm_ms;
  std::size_t hits = 0;
  int with_hits = 0;
};

// Runs `retrieve` for every query: the first call is cold (loads that kind's vectors).
template <typename Retrieve>
PointSamples MeasurePoint(const std::vector<Query>& queries, Retrieve&& retrieve) {
  PointSamples samples;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const auto start = Clock::now();
    const agent::Retrieved found = retrieve(queries[i]);
    const double ms = MsSince(start);
    if (i == 0) {
      samples.cold_ms = ms;
    } else {
      samples.warm_ms.push_back(ms);
    }
    samples.hits += found.hits.size();
    samples.with_hits += found.hits.empty() ? 0 : 1;
  }
  return samples;
}

// Prints one retrieval point's line.
void PrintPoint(const char* name, const PointSamples& s, std::size_t queries) {
  std::cout << "  " << std::left << std::setw(24) << name << std::right << " median " << std::setw(8) << Median(s.warm_ms)
            << "  p95 " << std::setw(8) << Percentile(s.warm_ms, 0.95) << "  max " << std::setw(8) << Max(s.warm_ms)
            << "  cold " << std::setw(8) << s.cold_ms << " ms;  " << static_cast<double>(s.hits) / queries
            << " hits/query, " << s.with_hits << "/" << queries << " with a hit\n";
}

// Median ms of a raw GraphStore::Search of `kind` (default k and floor, no filter) for pre-embedded queries.
double RawSearchMs(kg::GraphStore& graph, const std::string& model, const std::vector<std::vector<float>>& vectors,
                   const std::string& kind, std::size_t* hits) {
  const memory::RetrievalOptions defaults;
  std::vector<double> ms;
  *hits = 0;
  for (const auto& v : vectors) {
    const auto start = Clock::now();
    const auto found = graph.Search({kind, v, model, defaults.k, defaults.floor, nullptr});
    ms.push_back(MsSince(start));
    *hits += found.size();
  }
  return Median(ms);
}

// Median ms of a raw GraphStore::Search of `kind` whose filter accepts everything (the sorted path
// that EpisodeMemory's retrieval takes with its maturity/completeness filters).
double AcceptAllSearchMs(kg::GraphStore& graph, const std::string& model, const std::vector<std::vector<float>>& vectors,
                         const std::string& kind) {
  const memory::RetrievalOptions defaults;
  std::vector<double> ms;
  for (const auto& v : vectors) {
    const auto start = Clock::now();
    graph.Search({kind, v, model, defaults.k, defaults.floor, [](std::int64_t) { return true; }});
    ms.push_back(MsSince(start));
  }
  return Median(ms);
}

// A reference for the search's inner loop: the same scan (rows × dimension, cosine = dot of unit
// vectors) with eight independent float accumulators, which the compiler can vectorise.
struct ReferenceScan {
  std::vector<float> values;  // rows × dimension, row-major
  std::size_t dimension = 0;

  // The best k similarities at or above `floor`, best first.
  std::vector<float> Best(const std::vector<float>& query, int k, float floor) const {
    const std::size_t rows = dimension == 0 ? 0 : values.size() / dimension;
    std::vector<float> scored;
    scored.reserve(rows);
    const float* q = query.data();
    for (std::size_t row = 0; row < rows; ++row) {
      const float* v = values.data() + row * dimension;
      float acc[8] = {0, 0, 0, 0, 0, 0, 0, 0};
      std::size_t i = 0;
      for (; i + 8 <= dimension; i += 8) {
        for (std::size_t j = 0; j < 8; ++j) acc[j] += q[i + j] * v[i + j];
      }
      float dot = ((acc[0] + acc[1]) + (acc[2] + acc[3])) + ((acc[4] + acc[5]) + (acc[6] + acc[7]));
      for (; i < dimension; ++i) dot += q[i] * v[i];
      if (dot >= floor) scored.push_back(dot);
    }
    const std::size_t keep = std::min(scored.size(), static_cast<std::size_t>(k));
    std::partial_sort(scored.begin(), scored.begin() + static_cast<std::ptrdiff_t>(keep), scored.end(), std::greater<float>());
    scored.resize(keep);
    return scored;
  }
};

// Pages and unused bytes of one table or index of the file (SQLite's dbstat), or a note when
// this SQLite lacks dbstat.
std::string PageUse(const fs::path& file, const std::string& name) {
  try {
    sqlite::Database db(file, "kg_bench dbstat", sqlite::Access::kReadOnly);
    sqlite::Statement select(db, "SELECT count(*), sum(pgsize), sum(unused), sum(payload) FROM dbstat WHERE name = ?");
    select.Bind(1, name);
    if (!select.Step()) return "no dbstat row";
    std::ostringstream text;
    const double bytes = static_cast<double>(select.Int(1));
    text << name << " " << select.Int(0) << " pages, " << select.Int(1) << " bytes, " << std::fixed << std::setprecision(1)
         << 100.0 * static_cast<double>(select.Int(2)) / std::max(1.0, bytes) << "% unused";
    return text.str();
  } catch (const std::exception& e) {
    return "dbstat unavailable (" + std::string(e.what()) + ")";
  }
}

// Builds a graph of `size` episodes in `folder`, then measures and prints its retrieval latencies.
void RunSize(std::int64_t size, const Options& options, const std::vector<Query>& queries, const fs::path& folder) {
  const fs::path file = folder / ("kg_" + std::to_string(size) + ".db");
  std::cout << "\n== " << size << " episodes ==\n";
  llm::OfflineEmbedder embedder;
  double build_s = 0.0, first_batch_ms = 0.0, last_batch_ms = 0.0;
  std::vector<std::string> instructions;  // for the reference scan
  kg::GraphStats stats;
  {
    auto graph = kg::GraphStore::Open(file);
    memory::EpisodeMemory memory(*graph, embedder, memory::RetrievalOptions{});
    EpisodeGenerator generator(kEpisodeSeed);
    std::vector<agent::AgentState> batch;
    instructions.reserve(static_cast<std::size_t>(size));
    for (std::int64_t done = 0; done < size;) {
      const std::int64_t n = std::min<std::int64_t>(options.batch, size - done);
      batch.clear();
      for (std::int64_t i = 0; i < n; ++i) {  // not timed
        batch.push_back(generator.Episode());
        instructions.push_back(batch.back().instruction);
      }
      const double seconds = Seconds([&] {
        graph->Write([&] {
          for (std::int64_t i = 0; i < n; ++i) memory.Store("bench-" + std::to_string(done + i), batch[static_cast<std::size_t>(i)]);
        });
      });
      const double per_episode_ms = seconds * 1000.0 / static_cast<double>(n);
      if (done == 0) first_batch_ms = per_episode_ms;
      last_batch_ms = per_episode_ms;
      build_s += seconds;
      done += n;
      if (size >= 50000 && done % 10000 == 0) {
        std::cerr << "  built " << done << "/" << size << " (" << std::fixed << std::setprecision(1) << build_s << " s)\n";
      }
    }
    sqlite::Database checkpoint(file, "kg_bench checkpoint");
    checkpoint.Exec("PRAGMA wal_checkpoint(TRUNCATE)");
    stats = graph->Stats();
  }
  const double n = static_cast<double>(size);
  std::cout << "build: " << build_s << " s, " << build_s * 1000.0 / n << " ms/episode (unfold + embed + store, batches of "
            << options.batch << " in one Write; first batch " << first_batch_ms << ", last batch " << last_batch_ms
            << " ms/episode)\n";
  std::cout << "file: " << stats.file_bytes << " bytes after wal_checkpoint, " << static_cast<double>(stats.file_bytes) / n
            << " bytes/episode; " << stats.nodes << " nodes, " << stats.edges << " edges, " << stats.embeddings
            << " embeddings (";
  bool first = true;
  for (const auto& [kind, count] : stats.nodes_by_kind) {
    std::cout << (first ? "" : ", ") << kind << " " << count;
    first = false;
  }
  std::cout << ")\n";
  std::cout << "pages: " << PageUse(file, "kg_embeddings") << "; " << PageUse(file, "kg_nodes") << "\n";

  // Retrieval on a freshly opened graph, as an agent run opens its file: the first query of each
  // point loads that point's vectors (the file itself is in the OS cache, just written).
  auto graph = kg::GraphStore::Open(file);
  memory::EpisodeMemory memory(*graph, embedder, memory::RetrievalOptions{});
  const PointSamples plan =
      MeasurePoint(queries, [&](const Query& q) { return memory.PlanExamples(q.instruction, q.environment); });
  const PointSamples tasks =
      MeasurePoint(queries, [&](const Query& q) { return memory.TaskCorrectionExamples(q.instruction, q.task_correction); });
  const PointSamples poses =
      MeasurePoint(queries, [&](const Query& q) { return memory.PoseCorrectionExamples(q.instruction, q.pose_correction); });
  std::cout << "retrieval over " << queries.size() << " queries (default RetrievalOptions k=" << memory::RetrievalOptions{}.k << " floor="
            << memory::RetrievalOptions{}.floor << "; median/p95/max of the "
            << queries.size() - 1 << " warm queries, the first one cold apart):\n";
  PrintPoint("PlanExamples", plan, queries.size());
  PrintPoint("TaskCorrectionExamples", tasks, queries.size());
  PrintPoint("PoseCorrectionExamples", poses, queries.size());

  std::vector<std::vector<float>> instruction_vectors, task_vectors, pose_vectors;
  std::vector<double> embed_ms;
  for (const Query& q : queries) {
    const auto start = Clock::now();
    instruction_vectors.push_back(embedder.EmbedOne(q.instruction));
    embed_ms.push_back(MsSince(start));
    task_vectors.push_back(embedder.EmbedOne(q.task_correction));
    pose_vectors.push_back(embedder.EmbedOne(q.pose_correction));
  }
  const std::string model = embedder.ModelId();
  std::size_t hits_i = 0, hits_t = 0, hits_p = 0, hits_f = 0;
  const double raw_i = RawSearchMs(*graph, model, instruction_vectors, "Instruction", &hits_i);
  const double raw_t = RawSearchMs(*graph, model, task_vectors, "TaskFeedback", &hits_t);
  const double raw_p = RawSearchMs(*graph, model, pose_vectors, "PoseFeedback", &hits_p);
  const double raw_f = RawSearchMs(*graph, model, pose_vectors, "ExecutionFailure", &hits_f);
  const double q = static_cast<double>(queries.size());
  std::cout << "raw GraphStore::Search (default k and floor, no filter, query pre-embedded), median ms: Instruction " << raw_i
            << " (" << hits_i / q << " hits), TaskFeedback " << raw_t << " (" << hits_t / q << "), PoseFeedback " << raw_p
            << " (" << hits_p / q << "), ExecutionFailure " << raw_f << " (" << hits_f / q << ")\n";
  std::cout << "raw GraphStore::Search with an accept-all filter (the sorted path retrieval takes), median ms: Instruction "
            << AcceptAllSearchMs(*graph, model, instruction_vectors, "Instruction") << ", TaskFeedback "
            << AcceptAllSearchMs(*graph, model, task_vectors, "TaskFeedback") << "\n";
  ReferenceScan reference;
  reference.dimension = static_cast<std::size_t>(embedder.Dimension());
  reference.values.reserve(instructions.size() * reference.dimension);
  for (const std::string& text : instructions) {
    const std::vector<float> v = embedder.EmbedOne(text);
    reference.values.insert(reference.values.end(), v.begin(), v.end());
  }
  instructions = {};
  std::vector<double> reference_ms;
  int agree = 0;
  const memory::RetrievalOptions defaults;
  for (const auto& v : instruction_vectors) {
    const auto start = Clock::now();
    const std::vector<float> best = reference.Best(v, defaults.k, static_cast<float>(defaults.floor));
    reference_ms.push_back(MsSince(start));
    const auto hits = graph->Search({"Instruction", v, model, defaults.k, defaults.floor, nullptr});
    bool same = hits.size() == best.size();
    for (std::size_t i = 0; same && i < best.size(); ++i) same = std::abs(hits[i].similarity - best[i]) < 1e-4;
    agree += same ? 1 : 0;
  }
  std::cout << "reference scan of the same Instruction vectors in memory (8 accumulators, vectorisable), median "
            << Median(reference_ms) << " ms (same top-" << defaults.k << " similarities for " << agree << "/"
            << instruction_vectors.size() << " queries)\n";
  std::cout << "query embedding (OfflineEmbedder::EmbedOne of an instruction): median " << Median(embed_ms) << " ms\n";
  if (size == 10000) {
    const double worst = std::max({Median(plan.warm_ms), Median(tasks.warm_ms), Median(poses.warm_ms)});
    const double worst95 = std::max({Percentile(plan.warm_ms, 0.95), Percentile(tasks.warm_ms, 0.95), Percentile(poses.warm_ms, 0.95)});
    std::cout << "goal: under 5 ms at 10k on this machine -> worst point median " << worst << " ms, p95 " << worst95
              << " ms: " << (worst95 < 5.0 ? "met (p95)" : worst < 5.0 ? "met by the median, not by p95" : "NOT met") << "\n";
  }
}

// Today's date and time in UTC, ISO 8601.
std::string UtcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

}  // namespace
}  // namespace kecra::bench

// Parses the options, prints the context, then measures each size in a temp folder it removes.
int main(int argc, char** argv) {
  using namespace kecra;
  using namespace kecra::bench;
  const Options options = ParseOptions(argc, argv);
  PrintContext("kg_bench");
  std::cout << "# date: " << UtcNow() << "\n# embedder: " << llm::OfflineEmbedder().ModelId()
            << "; episodes seeded " << kEpisodeSeed << ", queries seeded " << kQuerySeed << " (std::mt19937_64)\n"
            << "# goal: retrieval under 5 ms at 10k episodes on this machine\n";
  std::cout << std::fixed << std::setprecision(3);
  const auto start = Clock::now();
  try {
    MeasureUnfoldAndEmbed(1000);
    const std::vector<Query> queries = MakeQueries(options.queries);
    TempFolder folder;
    for (const std::int64_t size : options.sizes) RunSize(size, options, queries, folder.path());
  } catch (const std::exception& e) {
    std::cerr << "kg_bench: " << e.what() << "\n";
    return 1;
  }
  std::cout << "\n# total wall time: " << std::setprecision(1) << MsSince(start) / 1000.0 << " s\n";
  return 0;
}
