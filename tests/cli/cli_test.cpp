// The command line as a user meets it: exit statuses, one-line errors, files written.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_command.hpp"

namespace kecra {
namespace {

using testing::RunKecra;
namespace fs = std::filesystem;

fs::path TempDir() {
  const fs::path dir = fs::temp_directory_path() / ("kecra_cli_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

int CountLines(const std::string& text) {
  int lines = 0;
  for (char c : text) lines += c == '\n';
  return lines;
}

TEST(CliTest, VersionNamesKecraAndMujoco) {
  const auto result = RunKecra("--version");
  EXPECT_EQ(result.status, 0);
  EXPECT_NE(result.output.find("kecra 0."), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("MuJoCo 2.2"), std::string::npos) << result.output;
}

TEST(CliTest, HelpWorksForTheAppAndEverySubcommand) {
  EXPECT_EQ(RunKecra("--help").status, 0);
  const auto render = RunKecra("render --help");
  EXPECT_EQ(render.status, 0);
  EXPECT_NE(render.output.find("--segmentation"), std::string::npos);
  // Each subcommand documents one of its own options.
  const std::pair<const char*, const char*> commands[] = {
      {"exec", "--video"}, {"chat", "--resume"}, {"trial", "--index"}, {"perceive", "--query"}, {"llm", "chat"}};
  for (const auto& [command, option] : commands) {
    const auto help = RunKecra(std::string(command) + " --help");
    EXPECT_EQ(help.status, 0) << command << ": " << help.output;
    EXPECT_NE(help.output.find(option), std::string::npos) << command << ": " << help.output;
  }
}

TEST(CliTest, RenderWritesRgbDepthAndSegmentation) {
  const fs::path dir = TempDir();
  const auto result = RunKecra("render --out " + (dir / "rgb.png").string() + " --depth " +
                               (dir / "depth.png").string() + " --segmentation " +
                               (dir / "labels.png").string() + " --width 320 --height 180");
  ASSERT_EQ(result.status, 0) << result.output;
  for (const char* name : {"rgb.png", "depth.png", "labels.png"}) {
    EXPECT_GT(fs::file_size(dir / name), 100u) << name;
  }
  fs::remove_all(dir);
}

struct BadInputCase {
  const char* arguments;
  const char* expected_text;
};

class CliBadInputTest : public ::testing::TestWithParam<BadInputCase> {};

TEST_P(CliBadInputTest, FailsWithOneLineAndStatusTwo) {
  const auto result = RunKecra(GetParam().arguments);
  EXPECT_EQ(result.status, 2) << result.output;
  EXPECT_EQ(CountLines(result.output), 1) << result.output;
  EXPECT_NE(result.output.find(GetParam().expected_text), std::string::npos) << result.output;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliBadInputTest,
    ::testing::Values(BadInputCase{"render --out /tmp/kecra_x.png --width 0", "resolution 0x360"},
                      BadInputCase{"render --out /tmp/kecra_x.png --bogus", "--bogus"},
                      BadInputCase{"render --out /tmp/kecra_x.png --model /nonexistent.xml", "/nonexistent.xml"},
                      BadInputCase{"render --out /nonexistent_dir/x.png", "/nonexistent_dir"},
                      BadInputCase{"render --out /tmp/kecra_x.png --settle 1e9", "--settle 1000000000.000000 is out of range"},
                      BadInputCase{"render --out /tmp/kecra_x.png --settle -1", "--settle -1.000000 is out of range"},
                      BadInputCase{"render --out /tmp/kecra_x.png --settle nan", "--settle nan is out of range"},
                      BadInputCase{"frobnicate", "frobnicate"}));

TEST(CliTest, InvalidModelFileIsReportedWithMujocosMessage) {
  const fs::path dir = TempDir();
  const fs::path model = dir / "broken.xml";
  { FILE* f = fopen(model.c_str(), "w"); fputs("<mujoco><worldbody><body><geom type='sphere'/></worldbody>", f); fclose(f); }
  const auto result = RunKecra("render --out " + (dir / "x.png").string() + " --model " + model.string());
  EXPECT_EQ(result.status, 2) << result.output;
  EXPECT_NE(result.output.find("broken.xml"), std::string::npos) << result.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace kecra

namespace kecra {
namespace {

TEST(CliExecTest, RunsAPoseListAndJudgesTheGoal) {
  const std::string poses = std::string(KECRA_SOURCE_DIR) + "/scenarios/poses/red_on_blue.json";
  const auto result = RunKecra("exec default " + poses);
  EXPECT_EQ(result.status, 0) << result.output;
  EXPECT_NE(result.output.find("verdict: goal met"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("right gripper closed on red cube"), std::string::npos) << result.output;
}

TEST(CliExecTest, MalformedPoseFileNamesThePoseAndExitsTwo) {
  const fs::path dir = TempDir();
  const fs::path file = dir / "bad.json";
  { FILE* f = fopen(file.c_str(), "w"); fputs("[[0.5, 0, 0.1, 0, 3.14, 0, 0, 1], [0.5, 0, 0.1, 0, 3.14, 0, 2, 1]]", f); fclose(f); }
  const auto result = RunKecra("exec default " + file.string());
  EXPECT_EQ(result.status, 2) << result.output;
  EXPECT_NE(result.output.find("pose 1: arm must be 0 (right) or 1 (left), got 2"), std::string::npos) << result.output;
  fs::remove_all(dir);
}

TEST(CliExecTest, VideoIsH264AndBadVideoOptionsExitTwo) {
  const fs::path dir = TempDir();
  const std::string poses = std::string(KECRA_SOURCE_DIR) + "/scenarios/poses/red_on_blue.json";
  const auto result = RunKecra("exec default " + poses + " --video " + (dir / "run.mp4").string() + " --fps 10");
  EXPECT_EQ(result.status, 0) << result.output;
  EXPECT_NE(result.output.find("frames (h264) to"), std::string::npos) << result.output;
  for (const std::string& bad : {"--video " + dir.string(), "--video " + (dir / "run.mp4").string() + " --fps nan",
                                 "--video " + (dir / "run.mp4").string() + " --fps -1", "--video " + (dir / "run.mp4").string() + " --fps 1e9"}) {
    const auto refused = RunKecra("exec default " + poses + " " + bad);
    EXPECT_EQ(refused.status, 2) << bad << "\n" << refused.output;
    EXPECT_EQ(std::count(refused.output.begin(), refused.output.end(), '\n'), 1) << bad << "\n" << refused.output;
  }
  EXPECT_FALSE(fs::exists(dir.string() + "_frames"));
  fs::remove_all(dir);
}

TEST(CliExecTest, HugeValuesAreQuotedShort) {
  const fs::path dir = TempDir();
  const fs::path poses = dir / "huge.json";
  std::ofstream(poses) << "[[0.5, 0, 0.1, 0, 3.14, \"" << std::string(60000, 'x') << "\", 0, 1]]";
  const auto result = RunKecra("exec default " + poses.string());
  EXPECT_EQ(result.status, 2) << result.output.substr(0, 500);
  EXPECT_LT(result.output.size(), 1000u) << result.output.substr(0, 500);
  EXPECT_NE(result.output.find("(60002 characters)"), std::string::npos) << result.output.substr(0, 500);
  // A pose list longer than one answer may be (64 KiB) is refused as a whole.
  std::ofstream(poses) << "[[0.5, 0, 0.1, 0, 3.14, \"" << std::string(900000, 'x') << "\", 0, 1]]";
  const auto long_list = RunKecra("exec default " + poses.string());
  EXPECT_EQ(long_list.status, 2) << long_list.output.substr(0, 500);
  EXPECT_NE(long_list.output.find("longer than 65536 bytes"), std::string::npos) << long_list.output.substr(0, 500);
  EXPECT_LT(long_list.output.size(), 1000u);
  // Over the file-size limit, the file is not read at all.
  std::ofstream(poses) << "[[0.5, 0, 0.1, 0, 3.14, \"" << std::string(2000000, 'x') << "\", 0, 1]]";
  const auto big = RunKecra("exec default " + poses.string());
  EXPECT_EQ(big.status, 2) << big.output.substr(0, 500);
  EXPECT_NE(big.output.find("the limit is 1048576 bytes"), std::string::npos) << big.output.substr(0, 500);
  // A file that is not YAML at all (one long scalar) is not quoted.
  const fs::path text = dir / "notes.yaml";
  std::ofstream(text) << std::string(100000, 'y');
  const auto scenario = RunKecra("exec " + text.string() + " " + poses.string());
  EXPECT_EQ(scenario.status, 2) << scenario.output.substr(0, 500);
  EXPECT_LT(scenario.output.size(), 1000u) << scenario.output.substr(0, 500);
  EXPECT_NE(scenario.output.find("plain text of 100000 characters"), std::string::npos) << scenario.output.substr(0, 500);
  fs::remove_all(dir);
}

TEST(CliExecTest, UnknownScenarioExitsTwo) {
  const auto result = RunKecra("exec no_such_scenario /dev/null");
  EXPECT_EQ(result.status, 2) << result.output;
  EXPECT_NE(result.output.find("no_such_scenario"), std::string::npos) << result.output;
}

}  // namespace
}  // namespace kecra

namespace kecra {
namespace {

TEST(CliChatTest, APersonAtTheTerminalRunsAnEpisode) {
  const fs::path dir = TempDir();
  const fs::path input = dir / "answers.txt";
  { FILE* f = fopen(input.c_str(), "w"); fputs("put the red cube on the blue cube\napprove\napprove\n", f); fclose(f); }
  const auto result = RunKecra("chat default --checkpoints " + (dir / "c.db").string() + " --images " +
                                   (dir / "images").string() + " --thread t",
                               input.string());
  EXPECT_EQ(result.status, 0) << result.output;
  EXPECT_NE(result.output.find("== Confirm Tasks (checkpoint 3"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("episode t: success after 4 steps"), std::string::npos) << result.output;
  EXPECT_TRUE(fs::exists(dir / "images" / "t_confirm_poses_0.png"));
  // Quitting keeps the thread; resuming it finishes the episode.
  { FILE* f = fopen(input.c_str(), "w"); fputs("put the red cube on the blue cube\nquit\n", f); fclose(f); }
  const auto quit = RunKecra("chat default --checkpoints " + (dir / "c.db").string() + " --images " + (dir / "images").string() + " --thread q", input.string());
  EXPECT_EQ(quit.status, 0) << quit.output;
  EXPECT_NE(quit.output.find("can be resumed"), std::string::npos) << quit.output;
  { FILE* f = fopen(input.c_str(), "w"); fputs("approve\napprove\n", f); fclose(f); }
  const auto resumed = RunKecra("chat default --checkpoints " + (dir / "c.db").string() + " --images " + (dir / "images").string() + " --resume q", input.string());
  EXPECT_NE(resumed.output.find("episode q: success"), std::string::npos) << resumed.output;
  fs::remove_all(dir);
}

TEST(CliChatTest, UnknownLlmBackendIsBadInput) {
  const auto result = RunKecra("chat default --llm gpt5 --checkpoints /tmp/kecra_cli_unused.db --instruction x");
  EXPECT_EQ(result.status, 2) << result.output;
  EXPECT_NE(result.output.find("unknown --llm 'gpt5'"), std::string::npos) << result.output;
}

}  // namespace
}  // namespace kecra

namespace kecra {
namespace {

TEST(CliPerceiveTest, PerceivesAScenariosLayoutWithItsObjects) {
  const fs::path dir = TempDir();
  const auto result = RunKecra("perceive distractors --overlay " + (dir / "overlay.png").string());
  EXPECT_EQ(result.status, 0) << result.output;
  EXPECT_NE(result.output.find("Environment (perception: rendered RGB-D):"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("- The beer can is"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("precision 1.000, recall 1.000"), std::string::npos) << result.output;
  EXPECT_TRUE(fs::exists(dir / "overlay.png"));
  const auto unknown = RunKecra("perceive no_such_scenario");
  EXPECT_EQ(unknown.status, 2) << unknown.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace kecra

namespace kecra {
namespace {

std::string Field(const std::string& output, const std::string& name) {
  const auto at = output.find("\n" + name + ": ");
  if (at == std::string::npos) return "";
  const auto start = at + name.size() + 3;
  return output.substr(start, output.find('\n', start) - start);
}

TEST(CliTrialTest, ImagesGoToTheFolderAndAnEarlierThreadIsRefusedResumedOrRestarted) {
  const fs::path dir = TempDir() / "trial";
  fs::create_directories(dir);
  const std::string common = "trial single_arm --index 2 --checkpoints " + (dir / "c.db").string();
  const auto first = RunKecra(common + " --images " + (dir / "imgs").string());
  ASSERT_NE(first.status, 2) << first.output;
  const std::string status = Field(first.output, "status");
  ASSERT_FALSE(status.empty()) << first.output;
  int images = 0;
  for (const auto& entry : fs::directory_iterator(dir / "imgs")) {
    const std::string name = entry.path().filename().string();
    images += name.rfind("single_arm_", 0) == 0 && name.find("_confirm_tasks_0.png") != std::string::npos;
  }
  EXPECT_EQ(images, 1) << first.output;
  // The same trial again on the same database: refused, with the choice named.
  const auto again = RunKecra(common);
  EXPECT_EQ(again.status, 2) << again.output;
  EXPECT_EQ(CountLines(again.output), 1) << again.output;
  EXPECT_NE(again.output.find("already has a thread"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("--resume"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("--restart"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("last checkpoint"), std::string::npos) << again.output;
  const auto resumed = RunKecra(common + " --resume");
  EXPECT_EQ(resumed.status, first.status) << resumed.output;
  EXPECT_EQ(Field(resumed.output, "status"), status) << resumed.output;
  EXPECT_EQ(Field(resumed.output, "steps"), Field(first.output, "steps")) << resumed.output;
  const auto restarted = RunKecra(common + " --restart");
  EXPECT_EQ(Field(restarted.output, "status"), status) << restarted.output;
  EXPECT_NE(restarted.output.find("\nthread: single_arm/"), std::string::npos) << restarted.output;
  EXPECT_NE(restarted.output.find("#2\n"), std::string::npos) << restarted.output;
  EXPECT_EQ(RunKecra(common + " --resume --restart").status, 2);
  fs::remove_all(dir);
}

TEST(CliTrialTest, ReplayOnlyAnswersFromTheCacheWithoutABackend) {
  const fs::path dir = TempDir() / "replay";
  fs::create_directories(dir);
  const std::string cache = (dir / "cache.db").string();
  const auto recorded = RunKecra("trial cross_arm --index 1 --cache " + cache);
  ASSERT_NE(recorded.status, 2) << recorded.output;
  const auto replayed = RunKecra("trial cross_arm --index 1 --cache " + cache + " --cache-mode replay-only");
  EXPECT_EQ(replayed.status, recorded.status) << replayed.output;
  EXPECT_EQ(Field(replayed.output, "status"), Field(recorded.output, "status")) << replayed.output;
  EXPECT_EQ(Field(replayed.output, "steps"), Field(recorded.output, "steps")) << replayed.output;
  EXPECT_NE(replayed.output.find("replay"), std::string::npos) << replayed.output;
  // Replaying for a server that is not there needs no key and no server: a miss is an LLM error.
  const auto missing = RunKecra("trial cross_arm --index 1 --llm openai --cache " + (dir / "empty.db").string() +
                                " --cache-mode replay-only");
  EXPECT_EQ(missing.status, 1) << missing.output;
  EXPECT_EQ(Field(missing.output, "status"), "llm_error") << missing.output;
  EXPECT_EQ(missing.output.find("OPENAI_API_KEY"), std::string::npos) << missing.output;
  fs::remove_all(dir);
}

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

TEST(CliKgTest, TrialsExtendTheGraphFileAndKgReadsIt) {
  const fs::path dir = TempDir() / "kg";
  fs::create_directories(dir);
  const std::string graph = (dir / "kg.db").string();
  const std::string trial = "trial single_arm --index 0 --memory file --kg " + graph;
  const auto first = RunKecra(trial);
  ASSERT_EQ(first.status, 0) << first.output;
  EXPECT_NE(first.output.find("retrieval at plan_tasks: 0 hits"), std::string::npos) << first.output;
  // 23 single-arm families: index 23 is the first family again, on its next instruction and layout.
  const auto second = RunKecra("trial single_arm --index 23 --memory file --kg " + graph);
  ASSERT_NE(second.status, 2) << second.output;
  EXPECT_NE(second.output.find("retrieval at plan_tasks: "), std::string::npos) << second.output;
  EXPECT_EQ(second.output.find("retrieval at plan_tasks: 0 hits"), std::string::npos) << "the first episode is an example\n" << second.output;

  const auto stats = RunKecra("kg stats " + graph);
  ASSERT_EQ(stats.status, 0) << stats.output;
  EXPECT_NE(stats.output.find("  Episode: 2\n"), std::string::npos) << stats.output;
  EXPECT_NE(stats.output.find("HAS_INSTRUCTION: 2"), std::string::npos) << stats.output;
  EXPECT_NE(stats.output.find("offline-ngram"), std::string::npos) << stats.output;

  const std::string thread = first.output.substr(6, first.output.find(' ', 6) - 6);  // "trial LABEL (file), ..."
  ASSERT_EQ(thread.rfind("single_arm/sa_01", 0), 0u) << first.output;
  const auto show = RunKecra("kg show " + graph + " " + thread);
  ASSERT_EQ(show.status, 0) << show.output;
  for (const char* part : {"Episode ", "Instruction ", "Environment ", "TaskList ", "PoseList ", "-PLANNED_AS->", "-GENERATED->"}) {
    EXPECT_NE(show.output.find(part), std::string::npos) << part << "\n" << show.output;
  }
  const auto search = RunKecra("kg search " + graph + " \"put the red cube on the blue one\" --kind Instruction --k 1");
  ASSERT_EQ(search.status, 0) << search.output;
  EXPECT_EQ(CountLines(search.output), 1) << search.output;
  EXPECT_NE(search.output.find("Instruction  episode/"), std::string::npos) << search.output;

  const fs::path graphml = dir / "kg.graphml";
  ASSERT_EQ(RunKecra("kg export " + graph + " --format graphml -o " + graphml.string()).status, 0);
  EXPECT_NE(ReadAll(graphml).find("<graphml"), std::string::npos);
  const auto cypher = RunKecra("kg export " + graph + " --format cypher");
  ASSERT_EQ(cypher.status, 0) << cypher.output;
  EXPECT_NE(cypher.output.find("HAS_INSTRUCTION"), std::string::npos) << cypher.output.substr(0, 2000);

  // no-kg neither reads nor writes the graph; reading commands leave it as it was.
  const std::string before = ReadAll(graph);
  const auto no_kg = RunKecra("trial single_arm --index 2 --mode no-kg --memory file --kg " + graph);
  ASSERT_NE(no_kg.status, 2) << no_kg.output;
  EXPECT_EQ(no_kg.output.find("retrieval at"), std::string::npos) << no_kg.output;
  EXPECT_EQ(ReadAll(graph), before);
  const auto frozen = RunKecra("trial single_arm --index 2 --memory frozen --kg " + graph);
  ASSERT_NE(frozen.status, 2) << frozen.output;
  EXPECT_NE(frozen.output.find("retrieval at plan_tasks: "), std::string::npos) << frozen.output;
  EXPECT_EQ(ReadAll(graph), before) << "a frozen graph is not written";
  fs::remove_all(dir);
}

TEST(CliKgTest, BadGraphFilesAndMemoryOptionsFailWithOneLine) {
  const fs::path dir = TempDir() / "kg_bad";
  fs::create_directories(dir);
  const fs::path text = dir / "notes.txt";
  { std::ofstream(text) << "not a database\n"; }
  // Files that cannot be used as a graph: bad input (exit 2), one line naming the file.
  const std::string unusable[] = {
      "kg stats " + text.string(),
      "kg stats " + (dir / "missing.db").string(),
      "kg show " + text.string() + " episode/00",
      "trial single_arm --index 0 --memory frozen --kg " + (dir / "missing.db").string(),
      "trial single_arm --index 0 --memory file --kg " + text.string(),
  };
  for (const std::string& arguments : unusable) {
    const auto result = RunKecra(arguments);
    EXPECT_EQ(result.status, 2) << arguments << "\n" << result.output;
    EXPECT_EQ(CountLines(result.output), 1) << arguments << "\n" << result.output;
    EXPECT_NE(result.output.find("knowledge graph " + dir.string()), std::string::npos) << result.output;
  }
  // Options that make no sense: exit 2.
  const std::string cases[] = {
      "kg export " + text.string() + " --format yaml",
      "trial single_arm --index 0 --memory fresh --kg " + (dir / "x.db").string(),
      "trial single_arm --index 0 --memory file",
      "trial single_arm --index 0 --memory forever",
      "trial single_arm --index 0 --kg-floor 3",
  };
  for (const std::string& arguments : cases) {
    const auto result = RunKecra(arguments);
    EXPECT_EQ(result.status, 2) << arguments << "\n" << result.output;
    EXPECT_EQ(CountLines(result.output), 1) << arguments << "\n" << result.output;
  }
  EXPECT_EQ(ReadAll(text), "not a database\n");
  EXPECT_FALSE(fs::exists(dir / "missing.db"));
  EXPECT_FALSE(fs::exists(dir / "x.db"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace kecra

namespace kecra {
namespace {

// What a black-box probe found accepted or misreported (issue 15), each now a clear refusal.
class CliProbeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = TempDir() / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // A scenario file: the default scene with `objects` (YAML lines under scene.objects) and `goal` lines.
  std::string Scenario(const std::string& name, const std::string& objects, const std::string& goal = "") {
    const fs::path path = dir_ / (name + ".yaml");
    std::ofstream(path) << "name: " << name << "\nscene:\n  objects:\n" << objects << "goal:\n"
                        << (goal.empty() ? "  - on_top: {object: red_cube, reference: blue_cube}\n" : goal);
    return path.string();
  }
  void ExpectRefused(const std::string& arguments, const std::string& expected) {
    const auto r = RunKecra(arguments);
    EXPECT_EQ(r.status, 2) << arguments << "\n" << r.output;
    EXPECT_EQ(CountLines(r.output), 1) << arguments << "\n" << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << arguments << "\n" << r.output;
  }
  fs::path dir_;
};

TEST_F(CliProbeTest, BadCheckpointFilesAreBadInput) {
  const std::string trial = "trial single_arm --index 0 --checkpoints ";
  ExpectRefused(trial + dir_.string(), dir_.string());
  ExpectRefused(trial + (dir_ / "missing" / "c.db").string(), "missing/c.db");
  std::ofstream(dir_ / "text.db") << "not a database\n";
  ExpectRefused(trial + (dir_ / "text.db").string(), "is not a SQLite database");
  EXPECT_EQ(fs::file_size(dir_ / "text.db"), 15u);  // left as it was
}

TEST_F(CliProbeTest, ResumeWithoutAThreadIsRefused) {
  ExpectRefused("chat --resume '' --checkpoints " + (dir_ / "c.db").string(), "--resume needs the id of a thread");
}

TEST_F(CliProbeTest, FifosAndDevicesAreNamedForWhatTheyAre) {
  const fs::path fifo = dir_ / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Nothing opens the fifo for reading, so nothing waits for a writer.
  ExpectRefused("render --out " + (dir_ / "x.png").string() + " --model " + fifo.string(), "is a fifo, not a file");
  ExpectRefused("exec default " + fifo.string(), "pose file '" + fifo.string() + "' is a fifo, not a file");
  ExpectRefused("exec " + fifo.string() + " scenarios/poses/red_on_blue.json", "is a fifo, not a file");
  ExpectRefused("exec default /dev/zero", "pose file '/dev/zero' is a character device, not a file");
  ExpectRefused("exec default " + dir_.string(), "is a folder, not a file");
}

TEST_F(CliProbeTest, AnotherTextFileGivenAsAScenarioIsNotQuoted) {
  const fs::path other = dir_ / "passwd";
  std::ofstream(other) << "root:x:0:0:root:/root:/bin/bash\ndaemon:x:1:1:daemon:/usr/sbin:/usr/sbin/nologin\n";
  const auto refused = RunKecra("exec " + other.string() + " scenarios/poses/red_on_blue.json", "/dev/null", KECRA_SOURCE_DIR);
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_NE(refused.output.find("the scenario file is plain text of"), std::string::npos) << refused.output;
  EXPECT_EQ(refused.output.find("root:x"), std::string::npos) << refused.output;
}

TEST_F(CliProbeTest, AnglesOutOfRangeAreRefused) {
  const fs::path poses = dir_ / "angles.json";
  std::ofstream(poses) << "[[0.5, 0, 0.1, 1e308, 3.14, 0, 0, 0]]";
  ExpectRefused("exec default " + poses.string(), "pose 0: roll = 1e+308 rad is outside");
  std::ofstream(poses) << "[[0.5, 0, 0.1, 0, 180, 0, 0, 0]]";  // degrees where radians belong
  ExpectRefused("exec default " + poses.string(), "pose 0: pitch = 180 rad is outside");
}

TEST_F(CliProbeTest, NonsenseLayoutsAreRefused) {
  const std::string poses = std::string(KECRA_SOURCE_DIR) + "/scenarios/poses/red_on_blue.json";
  ExpectRefused("exec " + Scenario("sunk", "    red_cube: {position: [0.5, 0.0, -100]}\n") + " " + poses,
                "is below the table");
  ExpectRefused("exec " + Scenario("sky", "    red_cube: {position: [0.5, 0.0, 1000000]}\n") + " " + poses,
                "is far above the table");
  ExpectRefused("exec " + Scenario("same_spot", "    red_cube: {position: [0.5, 0.0]}\n    blue_cube: {position: [0.505, 0.0]}\n") + " " +
                    poses,
                "puts blue cube inside red cube");
  ExpectRefused("exec " + Scenario("tagged", "    red_cube: {position: !!python/tuple [0.5, 0.0]}\n") + " " + poses, "a YAML tag");
  std::string goals;
  for (int i = 0; i < 65; ++i) goals += "  - on_table: {object: red_cube}\n";
  ExpectRefused("exec " + Scenario("many_goals", "    red_cube: {position: [0.5, 0.0]}\n", goals) + " " + poses,
                "goal lists 65 predicates");
  // A stack as a starting layout is fine: the red cube (5 cm) resting on the blue one.
  const auto stacked = RunKecra("exec " + Scenario("stacked", "    blue_cube: {position: [0.5, 0.0]}\n    red_cube: {position: [0.5, 0.0, 1.091]}\n") +
                                " " + poses);
  EXPECT_NE(stacked.status, 2) << stacked.output;
}

}  // namespace
}  // namespace kecra
