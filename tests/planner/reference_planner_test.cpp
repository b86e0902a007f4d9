#include "kecra/planner/reference_planner.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "kecra/core/paths.hpp"
#include "planner_fixture.hpp"

namespace kecra::planner {
namespace {

using nlohmann::json;
using testing::DefaultLayout;
using testing::Environment;

class ReferencePlannerTest : public ::testing::Test {
 protected:
  static ReferencePlanner& Planner() {
    static ReferencePlanner planner(ReferencePlannerOptions{});
    return planner;
  }
  static json Answer(llm::ChatRequest r, std::optional<std::int64_t> seed = std::nullopt) {
    r.seed = seed;
    const std::string text = Planner().Complete(r).text;
    const json j = json::parse(text, nullptr, false);
    EXPECT_FALSE(j.is_discarded()) << text;
    return j;
  }
  // The relation of the first place task.
  static std::string Relation(const json& answer) {
    for (const auto& t : answer["tasks"]) {
      if (t["action"] == "place") return t["relation"];
    }
    return "";
  }
};

// Checks an answer in the agent's sub-task format (the same rules as vocab::ParseTaskList).
void ExpectTaskList(const json& j, const std::string& context) {
  static const std::set<std::string> kActions = {"pick", "place", "handover", "move", "release", "ready"};
  static const std::set<std::string> kRelations = {"on_top", "left_of", "right_of", "in_front_of", "behind", "at"};
  static const std::set<std::string> kKeys = {"action", "object", "arm", "relation", "reference", "description"};
  ASSERT_TRUE(j.is_object() && j.contains("tasks") && j["tasks"].is_array() && !j["tasks"].empty()) << context;
  for (const auto& t : j["tasks"]) {
    ASSERT_TRUE(t.is_object()) << context;
    for (const auto& [k, v] : t.items()) {
      EXPECT_TRUE(kKeys.count(k)) << context << ": key " << k;
      EXPECT_TRUE(v.is_string()) << context << ": key " << k;
    }
    EXPECT_TRUE(kActions.count(t.value("action", ""))) << context << ": " << t.dump();
    EXPECT_TRUE(t.value("arm", "") == "left" || t.value("arm", "") == "right") << context << ": " << t.dump();
    const std::string action = t.value("action", "");
    if (action != "ready" && action != "release") {
      EXPECT_FALSE(t.value("object", "").empty()) << context;
    }
    if (action == "place" || action == "move") {
      EXPECT_TRUE(kRelations.count(t.value("relation", ""))) << context << ": " << t.dump();
      EXPECT_FALSE(t.value("reference", "").empty()) << context << ": " << t.dump();
    }
  }
}

void ExpectPoseList(const json& j, const std::string& context) {
  ASSERT_TRUE(j.is_object() && j.contains("poses") && j["poses"].is_array() && !j["poses"].empty()) << context;
  for (const auto& p : j["poses"]) {
    ASSERT_TRUE(p.is_array() && p.size() == 8) << context << ": " << p.dump();
    for (const auto& v : p) EXPECT_TRUE(v.is_number()) << context;
    EXPECT_TRUE(p[6] == 0 || p[6] == 1) << context;
    EXPECT_TRUE(p[7] == 0 || p[7] == 1) << context;
  }
}

TEST_F(ReferencePlannerTest, FixedPromptGivesByteIdenticalOutput) {
  const auto request = testing::PlanTasks("Put the red cube beside the green cube, then stack the blue cube on it.",
                                          Environment(DefaultLayout()));
  ReferencePlanner a{ReferencePlannerOptions{}}, b{ReferencePlannerOptions{}};
  const auto first = a.Complete(request);
  EXPECT_EQ(first.text, a.Complete(request).text);
  EXPECT_EQ(first.text, b.Complete(request).text);
  EXPECT_EQ(first.finish_reason, "stop");
  EXPECT_EQ(first.model, "reference-planner-v1");
  EXPECT_GT(first.usage.prompt_tokens, 100);
  EXPECT_GT(first.usage.completion_tokens, 10);
  EXPECT_EQ(first.usage.total_tokens, first.usage.prompt_tokens + first.usage.completion_tokens);
  const auto poses = testing::GeneratePoses("Put the red cube on the purple cube.", Environment(DefaultLayout()),
                                            first.text);
  EXPECT_EQ(a.Complete(poses).text, b.Complete(poses).text);
  EXPECT_EQ(MakeReferencePlanner(0)->Complete(request).text, first.text);
}

// Every instruction variant in the repository (scenarios/table1/**.yaml, key `instructions`) and
// the planner's own list gives a valid task list, and a valid pose list for that task list.
TEST_F(ReferencePlannerTest, EveryInstructionVariantGivesValidJson) {
  std::vector<std::pair<std::string, std::string>> instructions;  // (where, text)
  const auto root = DataDir() / "scenarios" / "table1";
  if (std::filesystem::is_directory(root)) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
      if (entry.path().extension() != ".yaml") continue;
      const YAML::Node file = YAML::LoadFile(entry.path().string());
      if (!file["instructions"] || !file["instructions"].IsSequence()) continue;
      for (const auto& v : file["instructions"]) instructions.emplace_back(entry.path().filename().string(), v.as<std::string>());
    }
  }
  std::ifstream list(DataDir() / "tests" / "planner" / "data" / "instructions.txt");
  for (std::string line; std::getline(list, line);) {
    if (!line.empty() && line[0] != '#') instructions.emplace_back("instructions.txt", line);
  }
  ASSERT_GE(instructions.size(), 30u);
  auto layout = DefaultLayout();
  layout.push_back({"beer can", 0.62, -0.15, 0.10});
  layout.push_back({"gear", 0.35, -0.25, 0.006});
  const std::string env = Environment(layout);
  int guesses = 0;
  for (const auto& [where, text] : instructions) {
    const auto tasks = Planner().Complete(testing::PlanTasks(text, env)).text;
    const json j = json::parse(tasks, nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << where << ": " << text << " -> " << tasks;
    ExpectTaskList(j, where + ": " + text);
    if (std::getenv("KECRA_PLANNER_DUMP")) {  // a one-line summary per variant, for people
      std::string summary;
      for (const auto& t : j["tasks"]) {
        summary += t.value("action", "") + "(" + t.value("object", "") + "," + t.value("arm", "") +
                   (t.contains("relation") ? "," + t.value("relation", "") + " " + t.value("reference", "") : "") + ") ";
      }
      std::printf("%s | %s | %s\n", where.c_str(), text.c_str(), summary.c_str());
    }
    if (tasks.find("guess:") != std::string::npos) {
      ++guesses;
      ADD_FAILURE() << "flagged as a guess: " << where << ": " << text << " -> " << tasks;
    }
    const json poses = json::parse(Planner().Complete(testing::GeneratePoses(text, env, tasks)).text, nullptr, false);
    ExpectPoseList(poses, where + ": " + text);
    ExpectPoseList(json::parse(Planner().Complete(testing::PromptOnly(text, env)).text), where + ": " + text);
  }
  RecordProperty("instructions", static_cast<int>(instructions.size()));
  RecordProperty("guesses", guesses);
}

TEST_F(ReferencePlannerTest, FollowsAPreferenceStatedInTheFeedback) {
  for (std::int64_t seed = 0; seed < 20; ++seed) {
    const auto answer = Answer(testing::PlanTasks("Put the red cube beside the blue cube.", Environment(DefaultLayout()),
                                                   "- by beside I mean on its left"),
                               seed);
    EXPECT_EQ(Relation(answer), "left_of") << answer.dump();
    const auto right = Answer(testing::PlanTasks("Set the red block next to the blue block.", Environment(DefaultLayout()),
                                                 "When I say next to, I mean to its right, within 8 cm."),
                              seed);
    EXPECT_EQ(Relation(right), "right_of") << right.dump();
  }
}

TEST_F(ReferencePlannerTest, ReadsFeedbackAsTheAgentQuotesIt) {
  const std::string env = Environment(DefaultLayout());
  const auto beside = Answer(testing::PlanTasks(
      "Put the red cube beside the blue cube.", env,
      "- The operator rejected an earlier plan and said: \"hm, by beside I mean behind it, towards the arms.\""));
  EXPECT_EQ(Relation(beside), "behind") << beside.dump();
  // At Confirm Poses: the executed result was on the wrong side; the new poses follow the feedback
  // even though the approved task list says right_of.
  const std::string tasks =
      R"({"tasks": [{"action": "pick", "object": "red cube", "arm": "right", "description": "p"}, {"action": "place", "object": "red cube", "arm": "right", "relation": "right_of", "reference": "blue cube", "description": "q"}]})";
  const auto poses = Answer(testing::GeneratePoses(
      "Put the red cube beside the blue cube.", env, tasks,
      "- After the previous execution the operator said: \"it ended up on the right of the blue cube; I "
      "want it on its left, about 8 cm away.\""))["poses"];
  ASSERT_EQ(poses.size(), 8u);
  EXPECT_NEAR(poses[4][1].get<double>(), 0.1 + 0.08, 1e-9) << poses.dump();  // blue at y 0.1 (right frame)
}

TEST_F(ReferencePlannerTest, ACorrectionNamingAReferenceChangesOnlyThatMove) {
  // The red cube is moved twice; the operator corrects the second move only.
  const auto answer = Answer(testing::PlanTasks(
      "Put the red cube on top of the purple cube, then move it next to the blue cube.", Environment(DefaultLayout()),
      "- The operator rejected an earlier plan and said: \"Not quite: when I say next to I mean on its right. The red "
      "cube goes to the right of the blue cube.\""));
  std::vector<std::pair<std::string, std::string>> placements;
  for (const auto& task : answer["tasks"]) {
    if (task["action"] == "place") placements.emplace_back(task["relation"], task["reference"]);
  }
  ASSERT_EQ(placements.size(), 2u) << answer.dump();
  EXPECT_EQ(placements[0], std::make_pair(std::string("on_top"), std::string("purple cube"))) << answer.dump();
  EXPECT_EQ(placements[1], std::make_pair(std::string("right_of"), std::string("blue cube"))) << answer.dump();
}

TEST_F(ReferencePlannerTest, WithoutAPreferenceDifferentSeedsGiveDifferentReadings) {
  std::set<std::string> readings;
  for (std::int64_t seed = 0; seed < 20; ++seed) {
    const auto answer = Answer(testing::PlanTasks("Put the red cube beside the blue cube.", Environment(DefaultLayout())), seed);
    readings.insert(Relation(answer));
    EXPECT_NE(answer.dump().find("ambiguous"), std::string::npos) << answer.dump();
  }
  EXPECT_EQ(readings, (std::set<std::string>{"left_of", "right_of"}));
}

TEST_F(ReferencePlannerTest, AdaptsTheReadingOfAnExamplePlan) {
  const std::string examples =
      "Example 1\n"
      "Instruction: Put the green cube beside the purple cube.\n"
      "Feedback: None\n"
      R"(Tasks: {"tasks": [{"action": "pick", "object": "green cube", "arm": "left", "description": "pick"},)"
      "\n"
      R"(  {"action": "place", "object": "green cube", "arm": "left", "relation": "behind", "reference": "purple cube", "description": "place"}]})"
      "\n";
  for (std::int64_t seed = 0; seed < 20; ++seed) {
    const auto answer =
        Answer(testing::PlanTasks("Set the red block beside the blue block.", Environment(DefaultLayout()), "None", examples), seed);
    EXPECT_EQ(Relation(answer), "behind") << answer.dump();
    EXPECT_EQ(answer["tasks"][0]["object"], "red cube");
    EXPECT_EQ(answer["tasks"][0]["arm"], "right");
  }
}

TEST_F(ReferencePlannerTest, AdaptsAnExamplePlanForASimilarInstructionToTheCurrentObjects) {
  // "Tuck ... under the wing of" is outside the lexicon: the example's plan is mapped onto the
  // objects of this instruction and the arms are re-planned for this layout (a handover here).
  const std::string examples =
      "Instruction: Tuck the green block under the wing of the blue block.\n"
      R"(Tasks: {"tasks": [{"action": "pick", "object": "green cube", "arm": "left", "description": "pick"}, {"action": "handover", "object": "green cube", "arm": "left", "description": "give"}, {"action": "place", "object": "green cube", "arm": "right", "relation": "on_top", "reference": "blue cube", "description": "stack"}]})"
      "\n";
  const auto answer = Answer(testing::PlanTasks("Tuck the red block under the wing of the purple block.",
                                                Environment(DefaultLayout()), "None", examples));
  ASSERT_EQ(answer["tasks"].size(), 3u) << answer.dump();
  EXPECT_EQ(answer["tasks"][0]["action"], "pick");
  EXPECT_EQ(answer["tasks"][0]["object"], "red cube");
  EXPECT_EQ(answer["tasks"][0]["arm"], "right");
  EXPECT_EQ(answer["tasks"][1]["action"], "handover");
  EXPECT_EQ(answer["tasks"][2]["arm"], "left");
  EXPECT_EQ(answer["tasks"][2]["relation"], "on_top");
  EXPECT_EQ(answer["tasks"][2]["reference"], "purple cube");
  EXPECT_EQ(answer.dump().find("guess"), std::string::npos) << answer.dump();
  EXPECT_NE(answer.dump().find("adapted from the example"), std::string::npos) << answer.dump();
}

TEST_F(ReferencePlannerTest, PlansAHandoverWhenTheTargetIsAcrossAndPosesFollowTheRecipe) {
  const std::string env = Environment(DefaultLayout());
  const auto tasks = Answer(testing::PlanTasks("put the red cube on the purple cube", env));
  ASSERT_EQ(tasks["tasks"].size(), 3u) << tasks.dump();
  const auto expect_task = [&](int i, const char* action, const char* arm) {
    EXPECT_EQ(tasks["tasks"][i]["action"], action) << tasks.dump();
    EXPECT_EQ(tasks["tasks"][i]["object"], "red cube");
    EXPECT_EQ(tasks["tasks"][i]["arm"], arm) << tasks.dump();
  };
  expect_task(0, "pick", "right");
  expect_task(1, "handover", "right");
  expect_task(2, "place", "left");
  EXPECT_EQ(tasks["tasks"][2]["relation"], "on_top");
  EXPECT_EQ(tasks["tasks"][2]["reference"], "purple cube");

  const auto poses = Answer(testing::GeneratePoses("put the red cube on the purple cube", env, tasks.dump()))["poses"];
  ASSERT_EQ(poses.size(), 15u) << poses.dump();
  const auto expect_pose = [&](int i, std::vector<double> want) {
    ASSERT_EQ(poses[i].size(), 8u);
    for (int k = 0; k < 8; ++k) EXPECT_NEAR(poses[i][k].get<double>(), want[k], 1e-9) << "pose " << i << " " << poses[i].dump();
  };
  // Red at (0.5, 0.025, 0.010) in the right arm's frame: picked with yaw pi/2 before the handover.
  expect_pose(0, {0.5, 0.025, 0.11, 0, 3.1416, 1.5708, 0, 0});
  expect_pose(1, {0.5, 0.025, 0.01, 0, 3.1416, 1.5708, 0, 1});
  expect_pose(2, {0.5, 0.025, 0.13, 0, 3.1416, 1.5708, 0, 1});
  // Handover point (0.35, 0, 1.15) world: (0.35, 0.5, 0.12) right frame, (0.35, -0.5, 0.12) left frame.
  expect_pose(3, {0.35, 0.5, 0.12, -1.5708, 0, 1.5708, 0, 1});
  expect_pose(4, {0.35, -0.5, 0.22, 0, 3.1416, 0, 1, 0});
  expect_pose(5, {0.35, -0.5, 0.12, 0, 3.1416, 0, 1, 1});
  expect_pose(6, {0.35, 0.5, 0.12, -1.5708, 0, 1.5708, 0, 0});
  expect_pose(7, {0.45, 0.5, 0.12, -1.5708, 0, 1.5708, 0, 0});
  expect_pose(8, {0, 0, 0, 0, 0, 0, 0, 0});
  expect_pose(9, {0.35, -0.5, 0.22, 0, 3.1416, 0, 1, 1});
  // Purple at (0.5, -0.1, 0.010) in the left arm's frame: the red cube's centre goes to z + 0.052.
  expect_pose(10, {0.5, -0.1, 0.162, 0, 3.1416, 0, 1, 1});
  expect_pose(11, {0.5, -0.1, 0.062, 0, 3.1416, 0, 1, 1});
  expect_pose(12, {0.5, -0.1, 0.062, 0, 3.1416, 0, 1, 0});
  expect_pose(13, {0.5, -0.1, 0.162, 0, 3.1416, 0, 1, 0});
  expect_pose(14, {0, 0, 0, 0, 0, 0, 1, 0});
}

TEST_F(ReferencePlannerTest, SingleArmPlacementUsesOneArmAndTheSideOffset) {
  const std::string env = Environment(DefaultLayout());
  const auto tasks = Answer(testing::PlanTasks("Place the red block to the left of the blue block.", env));
  ASSERT_EQ(tasks["tasks"].size(), 2u) << tasks.dump();
  EXPECT_EQ(tasks["tasks"][0]["arm"], "right");
  EXPECT_EQ(tasks["tasks"][1]["arm"], "right");
  const auto poses = Answer(testing::GeneratePoses("Place the red block to the left of the blue block.", env, tasks.dump()))["poses"];
  ASSERT_EQ(poses.size(), 8u);
  EXPECT_NEAR(poses[0][5].get<double>(), 0.0, 1e-12);  // yaw 0 without a handover
  // Blue at (0.6, 0.1) right frame: left_of = +0.09 m in y, on the table (z 0.012).
  EXPECT_NEAR(poses[4][0].get<double>(), 0.6, 1e-9);
  EXPECT_NEAR(poses[4][1].get<double>(), 0.19, 1e-9);
  EXPECT_NEAR(poses[4][2].get<double>(), 0.012, 1e-9);
}

TEST_F(ReferencePlannerTest, PoseFixReplansAnUnreachablePickWithAHandover) {
  const std::string env = Environment(DefaultLayout());
  const std::string bad_tasks =
      R"({"tasks": [{"action": "pick", "object": "red cube", "arm": "left", "description": "x"}, {"action": "place", "object": "red cube", "arm": "left", "relation": "on_top", "reference": "purple cube", "description": "y"}]})";
  auto request = testing::GeneratePoses("put the red cube on the purple cube", env, bad_tasks);
  const std::string first = Planner().Complete(request).text;
  testing::AppendFix(request, first,
                     "- pose 0 (left arm): (0.501000, -0.975000, 0.110000) is outside the arm's workspace: 110.4 cm "
                     "from the shoulder, workspace 15.0 cm to 94.5 cm");
  const auto fixed = json::parse(Planner().Complete(request).text)["poses"];
  ASSERT_EQ(fixed.size(), 15u) << fixed.dump();
  EXPECT_EQ(fixed[0][6], 0);  // the right arm picks
  EXPECT_NEAR(fixed[0][1].get<double>(), 0.025, 1e-9);
  EXPECT_EQ(fixed[14][6], 1);
}

TEST_F(ReferencePlannerTest, PoseFixRaisesAPoseBelowTheTable) {
  auto layout = DefaultLayout();
  layout[0].z = -0.004;  // a mis-perceived cube, too low
  const std::string env = Environment(layout);
  const std::string tasks = Planner().Complete(testing::PlanTasks("put the red cube on the blue cube", env)).text;
  auto request = testing::GeneratePoses("put the red cube on the blue cube", env, tasks);
  const std::string first = Planner().Complete(request).text;
  testing::AppendFix(request, first,
                     "- pose 1 (right arm): z = -0.004000 m puts the TCP 0.9 cm below the lowest allowed height "
                     "(table top + 2.0 cm)");
  const auto fixed = json::parse(Planner().Complete(request).text)["poses"];
  for (const auto& p : fixed) {
    if (p[0] != 0 || p[1] != 0 || p[2] != 0) {
      EXPECT_GE(p[2].get<double>(), 0.005) << p.dump();
    }
  }
}

// How many of `poses` close the gripper at the green cube's starting centre (0.7, 1.0, 0.01) in
// the right arm's frame: picks written from the starting environment.
int PicksAtGreensStart(const json& poses) {
  int picks = 0;
  for (const auto& p : poses) {
    const bool left = p[6] == 1;
    const double y_right = p[1].get<double>() + (left ? 1.0 : 0.0);
    if (p[7] == 1 && std::abs(p[0].get<double>() - 0.7) < 1e-9 && std::abs(y_right - 1.0) < 1e-9 &&
        std::abs(p[2].get<double>() - 0.01) < 1e-9) {
      ++picks;
    }
  }
  return picks;
}

TEST_F(ReferencePlannerTest, EveryPromptWritesEveryPoseFromTheEnvironmentItIsGiven) {
  // The second step picks the green cube where the environment says it is, not where the first
  // step leaves it (on the blue cube): in the one-shot prompt and in Generate Poses alike.
  const std::string env = Environment(DefaultLayout());
  const std::string instruction =
      "Put the green cube on top of the blue cube, then put the green cube to the left of the purple cube.";
  // The task list reasons about the first step's effect: the green cube, now on the blue cube,
  // is picked by the right arm and handed over.
  const auto tasks = Answer(testing::PlanTasks(instruction, env));
  ASSERT_EQ(tasks["tasks"].size(), 6u) << tasks.dump();
  EXPECT_EQ(tasks["tasks"][3]["action"], "pick");
  EXPECT_EQ(tasks["tasks"][3]["arm"], "right");
  EXPECT_EQ(tasks["tasks"][5]["arm"], "left");
  EXPECT_EQ(PicksAtGreensStart(Answer(testing::PromptOnly(instruction, env))["poses"]), 2);
  EXPECT_EQ(PicksAtGreensStart(Answer(testing::GeneratePoses(instruction, env, tasks.dump()))["poses"]), 2);
  // After the first step, with the environment as it is then, only the second step is written.
  std::vector<testing::Placed> after = DefaultLayout();
  after[2] = {"green cube", 0.60, -0.40, 0.062};
  const auto later = Answer(testing::GeneratePoses(instruction, Environment(after), tasks.dump(),
                                                   "The green cube still has to go to the left of the purple cube."));
  EXPECT_EQ(PicksAtGreensStart(later["poses"]), 0) << later.dump();
  EXPECT_LT(later["poses"].size(), Answer(testing::GeneratePoses(instruction, env, tasks.dump()))["poses"].size());
}

TEST_F(ReferencePlannerTest, TheSameEnvironmentAndTasksGiveTheSamePosesInEveryPrompt) {
  const std::string env = Environment(DefaultLayout());
  for (const std::string instruction :
       {"Put the green cube on top of the blue cube, then put the green cube to the left of the purple cube.",
        "Put the red cube on the blue cube.", "Place the red cube beside the blue cube.",
        "Put the red cube on the purple cube.", "Set the green cube next to the red cube.",
        "Stack the red cube on the blue cube, then put the green cube on the red cube."}) {
    const json tasks = Answer(testing::PlanTasks(instruction, env));
    const json one_shot = Answer(testing::PromptOnly(instruction, env));
    const json staged = Answer(testing::GeneratePoses(instruction, env, tasks.dump()));
    ASSERT_TRUE(one_shot.contains("poses")) << one_shot.dump();
    EXPECT_EQ(one_shot, staged) << instruction << "\n" << tasks.dump();
  }
}

TEST_F(ReferencePlannerTest, AnUnreadableInstructionGivesAFlaggedGuessNeverACrash) {
  const std::string env = Environment(DefaultLayout());
  for (const std::string text : {"Flibber the wug quickly.", "", "???", "\xE2\x98\x83 \xF0\x9F\x98\x80",
                                 "put", "the red cube", "put the yellow cube on the red cube"}) {
    const auto answer = Answer(testing::PlanTasks(text, env));
    ExpectTaskList(answer, text);
    EXPECT_NE(answer.dump().find("guess:"), std::string::npos) << text << " -> " << answer.dump();
    ExpectPoseList(Answer(testing::PromptOnly(text, env)), text);
  }
  // No objects at all.
  const auto empty = Answer(testing::PlanTasks("Flibber the wug.", "Environment (oracle: ground truth):\n"));
  ExpectTaskList(empty, "no objects");
}

// Random word salads over the lexicon's words, with random feedback: always valid JSON.
TEST_F(ReferencePlannerTest, WordSaladNeverBreaksTheAnswerFormat) {
  const std::vector<std::string> words = {
      "put", "the", "red", "blue", "green", "purple", "yellow", "cube", "block", "it", "on", "top", "of", "beside",
      "next", "to", "left", "right", "arm", "then", "and", "before", "after", "hand", "over", "pick", "up", ",", ".",
      ":", "stack", "near", "in", "front", "behind", "other", "that", "which", "is", "'s", "3", "cm", "mean", "by",
      "can't", "reach", "dropped", "not", "within", "gear", "can", "beer", "first", "finally", "\xE2\x80\x99s"};
  std::mt19937_64 rng(20261213);
  const std::string env = Environment(DefaultLayout());
  for (int trial = 0; trial < 150; ++trial) {
    std::string instruction, feedback;
    const int n = 1 + static_cast<int>(rng() % 16), m = static_cast<int>(rng() % 10);
    for (int i = 0; i < n; ++i) instruction += words[rng() % words.size()] + " ";
    for (int i = 0; i < m; ++i) feedback += words[rng() % words.size()] + " ";
    const auto tasks = Answer(testing::PlanTasks(instruction, env, m ? feedback : "None"), trial);
    ExpectTaskList(tasks, instruction);
    ExpectPoseList(Answer(testing::GeneratePoses(instruction, env, tasks.dump(), m ? feedback : "None"), trial), instruction);
    ExpectPoseList(Answer(testing::PromptOnly(instruction, env), trial), instruction);
  }
}

TEST_F(ReferencePlannerTest, FeedbackAboutReachForcesAHandover) {
  auto layout = DefaultLayout();
  layout[3] = {"purple cube", 0.50, 0.05};  // within reach of both arms
  const std::string env = Environment(layout);
  const auto plain = Answer(testing::PlanTasks("Move the purple cube onto the red cube.", env));
  EXPECT_EQ(plain["tasks"].size(), 2u) << plain.dump();
  const auto told = Answer(testing::PlanTasks("Move the purple cube onto the red cube.", env,
                                              "the right arm can't reach the purple cube, hand it over first"));
  ASSERT_EQ(told["tasks"].size(), 3u) << told.dump();
  EXPECT_EQ(told["tasks"][0]["arm"], "left");
  EXPECT_EQ(told["tasks"][1]["action"], "handover");
}

}  // namespace
}  // namespace kecra::planner
