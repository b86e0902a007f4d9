// The results browser on the report tests' fixture database (9 trials of two categories and
// three modes, every trial's video and checkpoint images kept): the runs, Table 1 against the
// trials it counts, the listing's filters and pages, one trial in full with its media, bad
// requests, and files that may not be served (outside the database's folder, not recorded).
#include "kecra/server/results_browser.hpp"

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "kecra/core/error.hpp"
#include "kecra/core/sqlite.hpp"
#include "kecra/harness/trial_result.hpp"
#include "kecra/server/api_error.hpp"

namespace kecra::server {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;

const fs::path kFixture = KECRA_REPORT_FIXTURE;
constexpr int kFixtureTrials = 9;

// Whether `file` resolves to a path strictly inside `folder`.
bool LiesInside(const fs::path& folder, const fs::path& file) {
  const fs::path f = fs::weakly_canonical(folder), p = fs::weakly_canonical(file);
  const auto [in_folder, in_file] = std::mismatch(f.begin(), f.end(), p.begin(), p.end());
  return in_folder == f.end() && in_file != p.end();
}

// The ApiError that `call` throws (status -1 and an empty message when it throws none).
ApiError ApiErrorOf(const std::function<void()>& call) {
  try {
    call();
  } catch (const ApiError& e) {
    return e;
  }
  return ApiError(-1, "");
}

TrialQuery Query(const std::string& status, const std::string& category, const std::string& mode, int offset = 0,
                 int limit = kMaxTrialPage) {
  TrialQuery query;
  query.status = status;
  query.category = category;
  query.mode = mode;
  query.offset = offset;
  query.limit = limit;
  return query;
}

class ResultsBrowserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(kFixture)) << kFixture << " is missing: the report_fixture test makes it";
    browser_ = std::make_unique<ResultsBrowser>(kFixture);
    dir_ = fs::path(KECRA_TEST_BINARY_DIR) / "results_browser_test" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  // The fixture's kecra long-horizon trial (it has task and pose reviews, so images of both).
  json KecraLongHorizonTrial() {
    const json listed = browser_->Trials(Query("", "long_horizon", "kecra"));
    EXPECT_EQ(listed.at("total"), 1);
    return listed.at("trials").at(0);
  }
  // A copy of the fixture database, dir_ / name, whose trial (stream, index) records `video`.
  fs::path CopyRecordingVideo(const std::string& name, const json& trial, const std::string& video) {
    const fs::path copy = dir_ / name;
    fs::copy_file(kFixture, copy);
    sqlite::Database db(copy, "test copy");
    db.Exec("UPDATE trials SET video = '" + video + "' WHERE stream_key = '" + trial.at("stream").get<std::string>() +
            "' AND trial_index = " + std::to_string(trial.at("index").get<int>()));
    return copy;
  }
  std::unique_ptr<ResultsBrowser> browser_;
  fs::path dir_;
};

TEST_F(ResultsBrowserTest, RunsHaveTheirSuiteHostBuildAndTimes) {
  const json runs = browser_->Runs().at("runs");
  ASSERT_FALSE(runs.empty());
  for (const json& run : runs) {
    for (const char* field : {"run_id", "suite", "hash", "shard", "host", "revision", "build", "started_at", "ended_at", "status"}) {
      EXPECT_TRUE(run.contains(field)) << field << " missing in " << run.dump();
    }
    EXPECT_GT(run.at("run_id").get<int>(), 0);
    EXPECT_EQ(run.at("suite"), "report_fixture");
    EXPECT_EQ(run.at("shard"), "1/1");
    EXPECT_EQ(run.at("status"), "finished");
    EXPECT_FALSE(run.at("hash").get<std::string>().empty());
    EXPECT_FALSE(run.at("host").get<std::string>().empty());
    EXPECT_FALSE(run.at("build").get<std::string>().empty());
    EXPECT_THAT(run.at("started_at").get<std::string>(), ::testing::MatchesRegex("[0-9]{4}-[0-9]{2}-[0-9]{2}T.*Z"));
    EXPECT_TRUE(run.at("ended_at").is_string()) << "a finished run has an end time";
  }
}

TEST_F(ResultsBrowserTest, Table1CellsCountTheListedTrials) {
  const json table = browser_->Table1();
  EXPECT_THAT(table.at("markdown").get<std::string>(), HasSubstr("KECRA (full)"));
  const json& rows = table.at("rows");
  ASSERT_EQ(rows.size(), 6u) << "three modes by two categories: " << rows.dump();
  int trials = 0;
  for (const json& row : rows) {
    const std::string category = row.at("category"), mode = row.at("mode");
    SCOPED_TRACE(mode + " / " + category);
    EXPECT_EQ(row.at("set"), "") << "the fixture's suite has no variants";
    const json listed = browser_->Trials(Query("", category, mode)).at("trials");
    const int successes = browser_->Trials(Query("success", category, mode)).at("total");
    ASSERT_EQ(row.at("trials"), listed.size());
    EXPECT_EQ(row.at("successes"), successes);
    const double rate = row.at("rate");
    EXPECT_DOUBLE_EQ(rate, static_cast<double>(successes) / static_cast<double>(listed.size()));
    EXPECT_LE(row.at("rate_low").get<double>(), rate);
    EXPECT_GE(row.at("rate_high").get<double>(), rate);
    EXPECT_GE(row.at("rate_low").get<double>(), 0.0);
    EXPECT_LE(row.at("rate_high").get<double>(), 1.0);
    double steps = 0.0;
    for (const json& trial : listed) steps += trial.at("steps").get<double>();
    const double steps_mean = row.at("steps_mean");
    EXPECT_DOUBLE_EQ(steps_mean, steps / static_cast<double>(listed.size()));
    EXPECT_LE(row.at("steps_low").get<double>(), steps_mean);
    EXPECT_GE(row.at("steps_high").get<double>(), steps_mean);
    trials += row.at("trials").get<int>();
  }
  EXPECT_EQ(trials, kFixtureTrials);
}

TEST_F(ResultsBrowserTest, FiltersGiveOnlyMatchingTrialsAndTotalsAddUp) {
  const json all = browser_->Trials(Query("", "", ""));
  ASSERT_EQ(all.at("total"), kFixtureTrials);
  ASSERT_EQ(all.at("trials").size(), static_cast<std::size_t>(kFixtureTrials));
  // Each of status, category and mode splits the trials into parts that add up to all of them.
  const auto check_split = [&](const char* field, const std::vector<std::string>& values) {
    int sum = 0;
    for (const std::string& value : values) {
      const TrialQuery query = Query(std::string(field) == "status" ? value : "", std::string(field) == "category" ? value : "",
                                     std::string(field) == "mode" ? value : "");
      const json part = browser_->Trials(query);
      EXPECT_EQ(part.at("total"), part.at("trials").size()) << field << " " << value;
      for (const json& trial : part.at("trials")) EXPECT_EQ(trial.at(field), value) << trial.dump();
      sum += part.at("total").get<int>();
    }
    EXPECT_EQ(sum, kFixtureTrials) << field;
  };
  std::vector<std::string> statuses;
  for (const auto& row : harness::kTrialStatusNames) statuses.push_back(row.name);
  check_split("status", statuses);
  check_split("category", {"single_arm", "long_horizon"});
  check_split("mode", {"kecra", "no-kg", "prompt-only"});
  // The fixture's one failure: prompt-only's long-horizon trial misses the goal.
  const json failed = browser_->Trials(Query("goal_not_met", "long_horizon", "prompt-only"));
  ASSERT_EQ(failed.at("total"), 1);
  EXPECT_EQ(failed.at("trials").at(0).at("status"), "goal_not_met");
  EXPECT_EQ(browser_->Trials(Query("success", "long_horizon", "prompt-only")).at("total"), 0);
  EXPECT_EQ(browser_->Trials(Query("", "no_such_category", "")).at("total"), 0);
  // Every listed trial has its fields; its family is the one its full record names.
  for (const json& trial : all.at("trials")) {
    for (const char* field : {"stream", "index", "label", "category", "mode", "model", "status", "detail", "steps", "fixes", "wall_seconds"}) {
      EXPECT_TRUE(trial.contains(field)) << field << " missing in " << trial.dump();
    }
    EXPECT_GT(trial.at("wall_seconds").get<double>(), 0.0);
    const json full = browser_->Trial(trial.at("stream"), trial.at("index"));
    EXPECT_EQ(trial.value("family", "(none)"), full.at("family")) << trial.dump();
    EXPECT_EQ(trial.at("label"), full.at("label"));
    EXPECT_EQ(trial.at("status"), full.at("status"));
  }
}

TEST_F(ResultsBrowserTest, PagesOfTheListingMakeTheWholeListing) {
  const json all = browser_->Trials(Query("", "", "")).at("trials");
  json paged = json::array();
  for (int offset = 0; offset < kFixtureTrials + 2; offset += 2) {
    const json page = browser_->Trials(Query("", "", "", offset, 2));
    EXPECT_EQ(page.at("total"), kFixtureTrials) << "the total does not depend on the page";
    EXPECT_LE(page.at("trials").size(), 2u);
    for (const json& trial : page.at("trials")) paged.push_back(trial);
  }
  EXPECT_EQ(paged, all);
  EXPECT_TRUE(browser_->Trials(Query("", "", "", 100, 5)).at("trials").empty());
}

TEST_F(ResultsBrowserTest, BadListingQueriesAre400NamingTheValue) {
  const ApiError status = ApiErrorOf([&] { browser_->Trials(Query("finished", "", "")); });
  EXPECT_EQ(status.status(), 400);
  EXPECT_THAT(status.what(), HasSubstr("'finished'"));
  EXPECT_THAT(status.what(), HasSubstr("goal_not_met"));  // the allowed names
  EXPECT_THAT(status.what(), HasSubstr("simulation_error"));
  for (const int limit : {0, -3, kMaxTrialPage + 1}) {
    const ApiError e = ApiErrorOf([&] { browser_->Trials(Query("", "", "", 0, limit)); });
    EXPECT_EQ(e.status(), 400) << limit;
    EXPECT_THAT(e.what(), HasSubstr("limit " + std::to_string(limit)));
  }
  const ApiError offset = ApiErrorOf([&] { browser_->Trials(Query("", "", "", -1, 10)); });
  EXPECT_EQ(offset.status(), 400);
  EXPECT_THAT(offset.what(), HasSubstr("offset -1"));
  EXPECT_EQ(browser_->Trials(Query("", "", "", 0, kMaxTrialPage)).at("total"), kFixtureTrials);  // the bound itself is fine
  EXPECT_EQ(browser_->Trials(Query("", "", "", 0, 1)).at("trials").size(), 1u);
}

TEST_F(ResultsBrowserTest, UnknownTrialsAre404NamingStreamAndIndex) {
  const json trial = KecraLongHorizonTrial();
  const std::string stream = trial.at("stream");
  const ApiError missing = ApiErrorOf([&] { browser_->Trial(stream, 99); });
  EXPECT_EQ(missing.status(), 404);
  EXPECT_THAT(missing.what(), HasSubstr("'" + stream + "' #99"));
  const ApiError no_stream = ApiErrorOf([&] { browser_->Trial("|no|such|stream", 0); });
  EXPECT_EQ(no_stream.status(), 404);
  EXPECT_THAT(no_stream.what(), HasSubstr("'|no|such|stream' #0"));
  // The filter's "any" values are not trials.
  EXPECT_EQ(ApiErrorOf([&] { browser_->Trial(stream, -1); }).status(), 404);
  EXPECT_EQ(ApiErrorOf([&] { browser_->Trial("", 0); }).status(), 404);
  EXPECT_EQ(ApiErrorOf([&] { browser_->TrialImage(stream, 99, 0); }).status(), 404);
  EXPECT_EQ(ApiErrorOf([&] { browser_->TrialVideo("|no|such|stream", 0); }).status(), 404);
}

TEST_F(ResultsBrowserTest, TrialInFullHasDialogueGoalImagesAndVideo) {
  const json listed = KecraLongHorizonTrial();
  const json trial = browser_->Trial(listed.at("stream"), listed.at("index"));
  EXPECT_EQ(trial.at("stream"), listed.at("stream"));
  EXPECT_EQ(trial.at("index"), listed.at("index"));
  EXPECT_EQ(trial.at("category"), "long_horizon");
  EXPECT_EQ(trial.at("mode"), "kecra");
  EXPECT_EQ(trial.at("status"), "success");
  EXPECT_EQ(trial.at("family"), "lh_01_green_on_blue_then_left_of_purple");
  for (const char* field : {"label", "model", "detail", "steps", "fixes", "llm_calls", "prompt_tokens", "completion_tokens"}) {
    EXPECT_TRUE(trial.contains(field)) << field;
  }
  EXPECT_GT(trial.at("steps").get<int>(), 0);
  EXPECT_GT(trial.at("llm_calls").get<int>(), 0);
  EXPECT_GT(trial.at("timings").at("total_s").get<double>(), 0.0);
  // The dialogue as the operator saw it, starting with the instruction.
  const json& dialogue = trial.at("dialogue");
  ASSERT_GE(dialogue.size(), 2u);
  EXPECT_EQ(dialogue.at(0).at("speaker"), "operator");
  EXPECT_THAT(dialogue.at(0).at("text").get<std::string>(), HasSubstr("green cube"));
  // The goal holds, every verdict with its reason.
  EXPECT_TRUE(trial.at("goal").at("holds").get<bool>());
  ASSERT_FALSE(trial.at("goal").at("verdicts").empty());
  for (const json& verdict : trial.at("goal").at("verdicts")) {
    EXPECT_TRUE(verdict.at("holds").get<bool>());
    EXPECT_FALSE(verdict.at("what").get<std::string>().empty());
    EXPECT_FALSE(verdict.at("reason").get<std::string>().empty());
  }
  // Its checkpoint images in checkpoint order (the task review, then the pose reviews), its video.
  const json& images = trial.at("images");
  ASSERT_EQ(images.size(), 3u) << images.dump();
  EXPECT_THAT(images.at(0).get<std::string>(), HasSubstr("confirm_tasks_0.png"));
  EXPECT_THAT(images.at(1).get<std::string>(), HasSubstr("confirm_poses_0.png"));
  EXPECT_THAT(images.at(2).get<std::string>(), HasSubstr("confirm_poses_1.png"));
  EXPECT_TRUE(trial.at("video").get<bool>());
}

TEST_F(ResultsBrowserTest, ImagesAndVideoAreFilesInsideTheDatabasesFolder) {
  const json listed = KecraLongHorizonTrial();
  const std::string stream = listed.at("stream");
  const int index = listed.at("index");
  const json images = browser_->Trial(stream, index).at("images");
  ASSERT_FALSE(images.empty());
  for (std::size_t n = 0; n < images.size(); ++n) {
    const fs::path image = browser_->TrialImage(stream, index, static_cast<int>(n));
    EXPECT_TRUE(fs::is_regular_file(image)) << image;
    EXPECT_EQ(image.filename(), images.at(n).get<std::string>());
    EXPECT_TRUE(LiesInside(kFixture.parent_path(), image)) << image;
    std::ifstream in(image, std::ios::binary);
    char signature[4] = {};
    in.read(signature, 4);
    EXPECT_EQ(std::string(signature + 1, 3), "PNG") << image;
  }
  const fs::path video = browser_->TrialVideo(stream, index);
  EXPECT_TRUE(fs::is_regular_file(video)) << video;
  EXPECT_EQ(video.extension(), ".mp4");
  EXPECT_GT(fs::file_size(video), 1000u);
  EXPECT_TRUE(LiesInside(kFixture.parent_path(), video)) << video;
  // Past the last image, or before the first: 404 naming the trial and the number.
  const int past = static_cast<int>(images.size());
  const ApiError e = ApiErrorOf([&] { browser_->TrialImage(stream, index, past); });
  EXPECT_EQ(e.status(), 404);
  EXPECT_THAT(e.what(), HasSubstr("#" + std::to_string(index) + " has no checkpoint image " + std::to_string(past)));
  EXPECT_EQ(ApiErrorOf([&] { browser_->TrialImage(stream, index, -1); }).status(), 404);
}

TEST_F(ResultsBrowserTest, PromptOnlyTrialsHaveAVideoButNoCheckpointImages) {
  const json listed = browser_->Trials(Query("", "long_horizon", "prompt-only")).at("trials").at(0);
  const json trial = browser_->Trial(listed.at("stream"), listed.at("index"));
  EXPECT_TRUE(trial.at("images").empty()) << "prompt-only has no reviews";
  EXPECT_TRUE(trial.at("video").get<bool>());
  EXPECT_FALSE(trial.at("goal").at("holds").get<bool>());
  EXPECT_EQ(ApiErrorOf([&] { browser_->TrialImage(listed.at("stream"), listed.at("index"), 0); }).status(), 404);
}

TEST_F(ResultsBrowserTest, FilesOutsideTheDatabasesFolderAreNotServed) {
  const json listed = KecraLongHorizonTrial();
  const std::string stream = listed.at("stream");
  const int index = listed.at("index");
  const fs::path real_video = browser_->TrialVideo(stream, index);  // in the fixture's folder, outside dir_
  const std::string relative = fs::relative(real_video, dir_).string();  // "../../report_fixture/..."
  ASSERT_EQ(relative.rfind("..", 0), 0u) << relative;
  fs::create_directories(dir_ / "media");
  fs::create_symlink(real_video, dir_ / "media" / "linked.mp4");
  fs::create_directory_symlink(real_video.parent_path() / real_video.stem(), dir_ / "media" / "linked");
  int copies = 0;
  for (const std::string& recorded : {real_video.string(), relative, std::string("media/linked.mp4"), std::string("copy_0.db")}) {
    SCOPED_TRACE(recorded);
    ResultsBrowser copy(CopyRecordingVideo("copy_" + std::to_string(copies++) + ".db", listed, recorded));
    const json trial = copy.Trial(stream, index);
    EXPECT_FALSE(trial.at("video").get<bool>());
    EXPECT_TRUE(trial.at("images").empty()) << trial.at("images").dump();
    const ApiError video = ApiErrorOf([&] { copy.TrialVideo(stream, index); });
    EXPECT_EQ(video.status(), 404);
    EXPECT_THAT(video.what(), HasSubstr("no video"));
    EXPECT_EQ(ApiErrorOf([&] { copy.TrialImage(stream, index, 0); }).status(), 404);
  }
  // The same files copied beside the copy are served from there, but not a link among them
  // that leads out of its folder.
  fs::copy(real_video.parent_path(), dir_ / "fixture_videos", fs::copy_options::recursive);
  fs::create_symlink(browser_->TrialImage(stream, index, 0), dir_ / "fixture_videos" / real_video.stem() / "linked_confirm_poses_9.png");
  ResultsBrowser copy(CopyRecordingVideo("served.db", listed, fs::relative(real_video, kFixture.parent_path()).string()));
  EXPECT_TRUE(LiesInside(dir_, copy.TrialVideo(stream, index)));
  EXPECT_TRUE(LiesInside(dir_, copy.TrialImage(stream, index, 0)));
  EXPECT_EQ(copy.Trial(stream, index).at("images").size(), 3u);
}

TEST_F(ResultsBrowserTest, FilesThatAreNoResultsDatabaseAreInputErrors) {
  const fs::path text = dir_ / "notes.db";
  std::ofstream(text) << "not a database\n";
  const fs::path other = dir_ / "other.db";
  sqlite::Database(other, "test store").Exec("CREATE TABLE checkpoints(id INTEGER)");
  for (const fs::path& path : {text, other, dir_ / "missing.db", dir_}) {
    try {
      ResultsBrowser browser(path);
      ADD_FAILURE() << path << " was opened";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(path.string())) << path;
    }
  }
}

}  // namespace
}  // namespace kecra::server
