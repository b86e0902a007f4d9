// Long-term memory: an episode unfolds into exactly its causal subgraph (once, however often it is
// added); retrieval at each of the three points finds the episode it should among 1,000 others,
// drops what is below the floor and skips immature episodes; a frozen graph is never written; a
// graph of another embedder is refused before anything is written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <tuple>

#include "kecra/core/error.hpp"
#include "kecra/core/sha256.hpp"
#include "kecra/llm/offline_embedder.hpp"
#include "kecra/memory/episode_memory.hpp"

namespace kecra::memory {
namespace {

namespace fs = std::filesystem;
using agent::AgentState;

vocab::SubTask Task(vocab::Action action, const std::string& object, vocab::Arm arm,
                    std::optional<vocab::Relation> relation = std::nullopt, std::optional<std::string> reference = std::nullopt) {
  vocab::SubTask t;
  t.action = action;
  t.object = object;
  t.arm = arm;
  t.relation = relation;
  t.reference = reference;
  return t;
}

vocab::Pose PoseAt(double x, double y, double z, bool closed) {
  vocab::Pose p;
  p.position = {x, y, z};
  p.rpy = {3.14159, 0.0, 0.0};
  p.gripper_closed = closed;
  return p;
}

// A finished episode as the agent would leave it: the instruction, `task_corrections` task
// corrections and `pose_corrections` pose corrections, each leading to a revised list; the last
// execution of a pose correction listed in `failed_rounds` dropped a cube.
AgentState Episode(const std::string& instruction, const std::vector<std::string>& task_corrections,
                   const std::vector<std::string>& pose_corrections, agent::EpisodeStatus status = agent::EpisodeStatus::kApproved,
                   const std::set<std::size_t>& failed_rounds = {}) {
  AgentState s;
  s.mode = agent::AgentMode::kKecra;
  s.instruction = instruction;
  s.environments.push_back("Objects: red cube at (0.40, 0.10, 0.02) in the right arm's frame; blue cube at (0.45, -0.10, 0.02).");
  for (std::size_t i = 0; i <= task_corrections.size(); ++i) {
    s.task_lists.push_back({Task(vocab::Action::kPick, "red cube", vocab::Arm::kRight),
                            Task(vocab::Action::kPlace, "red cube", vocab::Arm::kRight,
                                 i == 0 ? vocab::Relation::kLeftOf : vocab::Relation::kRightOf, std::string("blue cube"))});
  }
  s.task_feedback = task_corrections;
  s.tasks = s.task_lists.back();
  for (std::size_t j = 0; j <= pose_corrections.size(); ++j) {
    agent::ExecutionRecord run;
    run.poses = {PoseAt(0.40, 0.10 + 0.01 * static_cast<double>(j), 0.05, false), PoseAt(0.45, -0.05 - 0.02 * static_cast<double>(j), 0.05, true)};
    if (failed_rounds.count(j)) {
      run.report.dropped_objects = {0};
      run.report.events.push_back({1.5, 1, "the red cube slipped from the right gripper"});
    }
    s.executions.push_back(run);
    if (j > 0) s.environments.push_back("Objects after round " + std::to_string(j) + ": red cube near the blue cube.");
  }
  s.pose_feedback = pose_corrections;
  s.poses = s.executions.back().poses;
  s.steps = 4 + 2 * static_cast<int>(task_corrections.size() + pose_corrections.size());
  s.status = status;
  s.detail = "the operator approved";
  return s;
}

using EdgeTriple = std::tuple<std::string, std::string, std::string>;  // source key, kind, target key

std::set<EdgeTriple> StoredEdges(kg::GraphStore& graph) {
  std::set<EdgeTriple> out;
  for (const kg::Edge& e : graph.Edges()) out.insert({graph.GetNode(e.source).key, e.kind, graph.GetNode(e.target).key});
  return out;
}

std::string FileHash(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return Sha256Hex(bytes.str());
}

class EpisodeMemoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = fs::temp_directory_path() / ("kecra_memory_test_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".db");
    RemoveFile();
  }
  void TearDown() override { RemoveFile(); }
  void RemoveFile() {
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(file_.string() + suffix);
  }
  MemorySettings FileSettings(MemoryScope scope) const {
    MemorySettings s;
    s.scope = scope;
    s.file = file_;
    return s;
  }

  fs::path file_;
  llm::OfflineEmbedder embedder_;
};

TEST_F(EpisodeMemoryTest, AnEpisodeWithOneTaskAndOnePoseCorrectionUnfoldsIntoExactlyItsSubgraphOnce) {
  const AgentState state = Episode("put the red cube beside the blue cube", {"no, beside means to its right"},
                                   {"a little further from the blue cube, please"});
  const UnfoldedEpisode unfolded = Unfold("thread-1", state);
  const std::string ep = unfolded.key;
  ASSERT_EQ(ep.rfind("episode/", 0), 0u) << ep;
  EXPECT_EQ(ep.size(), std::string("episode/").size() + 16);
  EXPECT_EQ(Unfold("thread-1", state).key, ep) << "the key depends on the content only";
  EXPECT_NE(Unfold("thread-2", state).key, ep);

  auto memory = OpenMemory(MemorySettings{}, embedder_);
  EXPECT_EQ(memory->Store("thread-1", state), ep);
  kg::GraphStore& graph = memory->graph();

  std::multiset<std::string> kinds;
  std::set<std::string> keys;
  for (const kg::Node& n : graph.Nodes()) {
    kinds.insert(n.kind);
    keys.insert(n.key);
  }
  const std::multiset<std::string> expected_kinds = {"Episode",  "Instruction", "Environment", "Environment",  "TaskList",
                                                     "TaskList", "TaskFeedback", "PoseList",   "PoseList",     "PoseFeedback"};
  EXPECT_EQ(kinds, expected_kinds);
  const std::set<std::string> expected_keys = {ep,
                                               ep + "/instruction",
                                               ep + "/environment/0",
                                               ep + "/environment/1",
                                               ep + "/tasks/0",
                                               ep + "/tasks/1",
                                               ep + "/task_feedback/0",
                                               ep + "/poses/0",
                                               ep + "/poses/1",
                                               ep + "/pose_feedback/0"};
  EXPECT_EQ(keys, expected_keys);
  const std::set<EdgeTriple> expected_edges = {
      {ep, "HAS_INSTRUCTION", ep + "/instruction"},
      {ep + "/instruction", "IN_ENVIRONMENT", ep + "/environment/0"},
      {ep + "/instruction", "PLANNED_AS", ep + "/tasks/0"},
      {ep + "/tasks/0", "CORRECTED_BY", ep + "/task_feedback/0"},
      {ep + "/task_feedback/0", "REVISED_TO", ep + "/tasks/1"},
      {ep + "/tasks/1", "GENERATED", ep + "/poses/0"},
      {ep + "/poses/0", "PLANNED_IN", ep + "/environment/0"},
      {ep + "/poses/1", "PLANNED_IN", ep + "/environment/1"},
      {ep + "/poses/0", "CORRECTED_BY", ep + "/pose_feedback/0"},
      {ep + "/pose_feedback/0", "REVISED_TO", ep + "/poses/1"},
  };
  EXPECT_EQ(StoredEdges(graph), expected_edges);
  EXPECT_EQ(graph.Edges().size(), expected_edges.size());

  // The episode node carries the mode, the outcome, the steps and the maturity.
  const auto episode = graph.FindNode(ep);
  ASSERT_TRUE(episode);
  EXPECT_EQ(episode->properties.at("mode"), "kecra");
  EXPECT_EQ(episode->properties.at("outcome"), "approved");
  EXPECT_EQ(episode->properties.at("steps"), state.steps);
  EXPECT_EQ(episode->properties.at("corrections"), 2);
  // The texts the three points search carry vectors of this embedder; lists and environments none.
  for (const std::string& key : {ep + "/instruction", ep + "/task_feedback/0", ep + "/pose_feedback/0"}) {
    const auto n = graph.FindNode(key);
    ASSERT_TRUE(n) << key;
    const auto vector = graph.EmbeddingOf(n->id);
    ASSERT_TRUE(vector) << key;
    EXPECT_EQ(vector->model, embedder_.ModelId());
  }
  EXPECT_FALSE(graph.EmbeddingOf(graph.FindNode(ep + "/tasks/0")->id));

  // Adding it again, through either door, changes nothing.
  const kg::GraphStats before = graph.Stats();
  EXPECT_EQ(memory->Store("thread-1", state), ep);
  memory->Remember("thread-1", state);
  const kg::GraphStats after = graph.Stats();
  EXPECT_EQ(after.nodes, before.nodes);
  EXPECT_EQ(after.edges, before.edges);
  EXPECT_EQ(StoredEdges(graph), expected_edges);
}

TEST_F(EpisodeMemoryTest, AFailedExecutionUnfoldsIntoAnExecutionFailureWithItsEvents) {
  const AgentState state = Episode("hand the red cube over and stack it", {}, {"it fell, hold it tighter"},
                                   agent::EpisodeStatus::kApproved, {0});
  auto memory = OpenMemory(MemorySettings{}, embedder_);
  const std::string ep = memory->Store("t", state);
  const auto failure = memory->graph().FindNode(ep + "/pose_feedback/0");
  ASSERT_TRUE(failure);
  EXPECT_EQ(failure->kind, "ExecutionFailure");
  EXPECT_NE(failure->properties.at("events").dump().find("slipped"), std::string::npos) << failure->properties.dump();
  const auto edges = StoredEdges(memory->graph());
  EXPECT_TRUE(edges.count({ep + "/poses/0", "FAILED_WITH", ep + "/pose_feedback/0"}));
  EXPECT_TRUE(edges.count({ep + "/pose_feedback/0", "REVISED_TO", ep + "/poses/1"}));
  EXPECT_FALSE(edges.count({ep + "/poses/0", "CORRECTED_BY", ep + "/pose_feedback/0"}));
}

// 1,000 synthetic episodes of seeded random instructions and corrections, and one planted episode
// whose texts the queries paraphrase.
class RetrievalTest : public EpisodeMemoryTest {
 protected:
  void Fill(EpisodeMemory& memory) {
    const std::vector<std::string> words = {"red",   "blue",   "green", "purple", "cube",   "block",  "stack", "move",
                                            "place", "left",   "right", "front",  "behind", "tower",  "arm",   "gripper",
                                            "lift",  "higher", "lower", "slowly", "table",  "corner", "swap",  "rotate"};
    std::mt19937_64 rng(20261217);
    const auto sentence = [&](int n) {
      std::string s;
      for (int i = 0; i < n; ++i) s += (i ? " " : "") + words[rng() % words.size()];
      return s;
    };
    for (int i = 0; i < 1000; ++i) {
      memory.Store("synthetic-" + std::to_string(i), Episode(sentence(6), {sentence(5)}, {sentence(5)}));
    }
    planted_ = memory.Store("planted", Episode("arrange the orange cylinder diagonally beside the yellow sphere",
                                               {"no, diagonally means towards the window corner"},
                                               {"the cylinder overshot the sphere by a hand's width"}));
  }
  std::string planted_;
};

TEST_F(RetrievalTest, EachOfTheThreePointsFindsThePlantedEpisodeAmongOneThousand) {
  auto memory = OpenMemory(MemorySettings{}, embedder_);
  Fill(*memory);
  ASSERT_GE(memory->graph().Stats().nodes, 10000);

  const agent::Retrieved plan = memory->PlanExamples("Arrange the orange cylinder diagonally beside the yellow sphere.", "");
  ASSERT_FALSE(plan.hits.empty());
  EXPECT_EQ(plan.hits.front().key, planted_ + "/instruction");
  EXPECT_GT(plan.hits.front().similarity, 0.9);
  EXPECT_LE(plan.hits.size(), static_cast<std::size_t>(RetrievalOptions{}.k));
  EXPECT_NE(plan.examples.find("Example 1 (similarity"), std::string::npos) << plan.examples;
  EXPECT_NE(plan.examples.find("Tasks: "), std::string::npos) << plan.examples;
  EXPECT_NE(plan.examples.find("Poses: "), std::string::npos) << plan.examples;
  EXPECT_NE(plan.examples.find("towards the window corner"), std::string::npos) << "the feedback it learned from";

  const agent::Retrieved tasks = memory->TaskCorrectionExamples("", "No - diagonally means towards the window corner!");
  ASSERT_FALSE(tasks.hits.empty());
  EXPECT_EQ(tasks.hits.front().key, planted_ + "/task_feedback/0");
  const std::size_t before = tasks.examples.find("Before: ");
  const std::size_t feedback = tasks.examples.find("Feedback: no, diagonally");
  const std::size_t after = tasks.examples.find("Tasks: ", feedback);
  ASSERT_NE(before, std::string::npos) << tasks.examples;
  ASSERT_NE(feedback, std::string::npos) << tasks.examples;
  ASSERT_NE(after, std::string::npos) << tasks.examples;
  EXPECT_LT(before, feedback);
  EXPECT_NE(tasks.examples.substr(before, feedback - before).find("left_of"), std::string::npos) << "the list before";
  EXPECT_NE(tasks.examples.substr(after).find("right_of"), std::string::npos) << "the list after";

  const agent::Retrieved poses = memory->PoseCorrectionExamples("", "The cylinder overshot the sphere by a hand width");
  ASSERT_FALSE(poses.hits.empty());
  EXPECT_EQ(poses.hits.front().key, planted_ + "/pose_feedback/0");
  EXPECT_NE(poses.examples.find("Before: "), std::string::npos) << poses.examples;
  EXPECT_NE(poses.examples.find("Poses: "), std::string::npos) << poses.examples;
}

TEST_F(RetrievalTest, TheFloorDropsUnrelatedTextsAndKBoundsTheHits) {
  MemorySettings settings;
  settings.retrieval.k = 5;
  auto memory = OpenMemory(settings, embedder_);
  Fill(*memory);
  const std::string unrelated = "quarterly invoice reconciliation spreadsheet";
  EXPECT_TRUE(memory->PlanExamples(unrelated, "").hits.empty());
  EXPECT_TRUE(memory->TaskCorrectionExamples("", unrelated).hits.empty());
  const agent::Retrieved none = memory->PoseCorrectionExamples("", unrelated);
  EXPECT_TRUE(none.hits.empty());
  EXPECT_TRUE(none.examples.empty());
  // Without a floor the same query returns k hits, all below the default floor.
  const auto raw = memory->Search(unrelated, "Instruction", 5);
  ASSERT_EQ(raw.size(), 5u);
  for (const kg::Hit& h : raw) EXPECT_LT(h.similarity, RetrievalOptions{}.floor);
  // A related query finds some, at most k, best first, every hit at or above the floor.
  const agent::Retrieved related = memory->PlanExamples("stack the red cube on the blue block", "");
  ASSERT_FALSE(related.hits.empty());
  EXPECT_LE(related.hits.size(), 5u);
  for (std::size_t i = 0; i < related.hits.size(); ++i) {
    EXPECT_GE(related.hits[i].similarity, settings.retrieval.floor);
    if (i > 0) {
      EXPECT_LE(related.hits[i].similarity, related.hits[i - 1].similarity);
    }
  }
}

TEST_F(EpisodeMemoryTest, PlanTasksShowsOnlyMatureEpisodes) {
  MemorySettings settings;
  settings.retrieval.max_corrections = 1;
  auto memory = OpenMemory(settings, embedder_);
  const std::string text = "put the green cube near the purple cube";
  memory->Store("unapproved", Episode(text, {}, {}, agent::EpisodeStatus::kStepCap));
  memory->Store("immature", Episode(text, {"no, the other side", "closer"}, {}));
  EXPECT_TRUE(memory->PlanExamples(text, "").hits.empty()) << "a step-capped and a twice-corrected episode are not examples";
  const std::string mature = memory->Store("mature", Episode(text, {"no, the other side"}, {}));
  const agent::Retrieved found = memory->PlanExamples(text, "");
  ASSERT_EQ(found.hits.size(), 1u);
  EXPECT_EQ(found.hits.front().key, mature + "/instruction");
  EXPECT_NE(found.examples.find("approved after 1 correction)"), std::string::npos) << found.examples;
  // The immature episode's correction is still an example at Confirm Tasks.
  EXPECT_EQ(memory->TaskCorrectionExamples("", "closer").hits.front().text, "closer");
}

TEST_F(EpisodeMemoryTest, AFrozenGraphIsReadButNeverWritten) {
  const AgentState known = Episode("put the red cube beside the blue cube", {"no, to its right"}, {});
  {
    auto memory = OpenMemory(FileSettings(MemoryScope::kFile), embedder_);
    memory->Store("known", known);
  }
  const std::string hash = FileHash(file_);
  const auto size = fs::file_size(file_);
  {
    auto frozen = OpenMemory(FileSettings(MemoryScope::kFrozen), embedder_);
    EXPECT_TRUE(frozen->graph().read_only());
    EXPECT_FALSE(frozen->PlanExamples("put the red cube beside the blue cube", "").hits.empty());
    frozen->Remember("new", Episode("stack the green cube on the purple cube", {}, {}));  // ignored, no error
    EXPECT_THROW(frozen->Store("new", known), StorageError);
    EXPECT_EQ(frozen->graph().Stats().nodes, 7);
  }
  EXPECT_EQ(FileHash(file_), hash);
  EXPECT_EQ(fs::file_size(file_), size);
  // A file scope reads and extends the same file.
  auto extended = OpenMemory(FileSettings(MemoryScope::kFile), embedder_);
  extended->Store("new", Episode("stack the green cube on the purple cube", {}, {}));
  EXPECT_GT(extended->graph().Stats().nodes, 7);
}

TEST_F(EpisodeMemoryTest, AGraphOfAnotherEmbedderIsRefusedBeforeAnythingIsWritten) {
  {
    auto memory = OpenMemory(FileSettings(MemoryScope::kFile), embedder_);
    memory->Store("known", Episode("put the red cube beside the blue cube", {}, {}));
  }
  const std::string hash = FileHash(file_);
  llm::OfflineEmbedderOptions other;
  other.dimension = 256;
  llm::OfflineEmbedder smaller(other);
  try {
    OpenMemory(FileSettings(MemoryScope::kFile), smaller);
    FAIL() << "a graph of 512-value vectors opened with a 256-value embedder";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(embedder_.ModelId()), std::string::npos) << message;
    EXPECT_NE(message.find(smaller.ModelId()), std::string::npos) << message;
    EXPECT_NE(message.find("nothing was written"), std::string::npos) << message;
  }
  EXPECT_EQ(FileHash(file_), hash);
}

TEST_F(EpisodeMemoryTest, ScopesAndOptionsAreCheckedWithMessages) {
  EXPECT_EQ(ParseMemoryScope("frozen"), MemoryScope::kFrozen);
  EXPECT_THROW(ParseMemoryScope("forever"), InputError);
  MemorySettings no_file;
  no_file.scope = MemoryScope::kFile;
  EXPECT_THROW(OpenGraph(no_file), InputError);
  EXPECT_THROW(OpenGraph(FileSettings(MemoryScope::kFrozen)), StorageError) << "a frozen graph that does not exist";
  EXPECT_FALSE(fs::exists(file_));
  MemorySettings bad;
  bad.retrieval.floor = 2.0;
  EXPECT_THROW(OpenMemory(bad, embedder_), InputError);
  bad.retrieval = {};
  bad.retrieval.k = -1;
  EXPECT_THROW(OpenMemory(bad, embedder_), InputError);
  // A file that is not SQLite is refused and left as it was.
  { std::ofstream(file_) << "graph of episodes, as plain text\n"; }
  const std::string hash = FileHash(file_);
  EXPECT_THROW(OpenGraph(FileSettings(MemoryScope::kFile)), StorageError);
  EXPECT_EQ(FileHash(file_), hash);
}

}  // namespace
}  // namespace kecra::memory
