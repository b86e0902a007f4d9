// The report from a small real results database (tests/report/data/report_suite.yaml, run by the
// report_fixture test with every trial's video and checkpoint images): what the page holds, the
// Markdown form's files, and bad input (another schema, an empty run, missing videos, no gnuplot,
// bad options) giving messages while the page still builds from what exists.
#include <sqlite3.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../cli/run_command.hpp"
#include "kecra/core/error.hpp"
#include "kecra/report/report.hpp"
#include "kecra/runner/results_db.hpp"

namespace kecra::report {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const fs::path kFixture = KECRA_REPORT_FIXTURE;
// A kecra trial of the fixture (every mode has one of this label), to show in full with its images.
constexpr const char* kShownLabel = "long_horizon/lh_01_green_on_blue_then_left_of_purple/v0/t0";

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

std::string Joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) out += line + "\n";
  return out;
}

void Sql(const fs::path& db, const std::string& statement) {
  sqlite3* handle = nullptr;
  ASSERT_EQ(sqlite3_open(db.c_str(), &handle), SQLITE_OK);
  char* error = nullptr;
  EXPECT_EQ(sqlite3_exec(handle, statement.c_str(), nullptr, nullptr, &error), SQLITE_OK) << (error ? error : "");
  sqlite3_free(error);
  sqlite3_close(handle);
}

class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(kFixture)) << kFixture << " is missing: the report_fixture test makes it";
    dir_ = fs::path(KECRA_TEST_BINARY_DIR) / "report_test" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  // A copy of the fixture database alone (no videos beside it).
  fs::path CopyOfFixture(const std::string& name) {
    const fs::path copy = dir_ / name;
    fs::copy_file(kFixture, copy);
    return copy;
  }
  ReportOptions Options(const std::vector<fs::path>& databases, const std::string& page = "report.html") {
    ReportOptions options;
    options.databases = databases;
    options.out = dir_ / page;
    options.trials = {kShownLabel};
    return options;
  }
  fs::path dir_;
};

TEST_F(ReportTest, HtmlPageHoldsTablePlotsTrialsAndVideos) {
  const ReportSummary s = WriteReport(Options({kFixture}));
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  EXPECT_EQ(s.sets, 1);
  EXPECT_EQ(s.trials, 9);
  const std::string page = ReadFile(s.page);
  // Table 1: three modes' rows in the success table, the paper's numbers beside.
  EXPECT_THAT(page, HasSubstr("id=\"table1-success\""));
  EXPECT_THAT(page, HasSubstr("id=\"table1-steps\""));
  EXPECT_THAT(page, HasSubstr("KECRA (full)"));
  EXPECT_THAT(page, HasSubstr("Prompt-only baseline"));
  EXPECT_THAT(page, HasSubstr("<td class=\"num\">95</td>"));  // the paper's single-arm success
  EXPECT_THAT(page, HasSubstr("the offline reference planner, not a language model"));
  // Plots: success, steps, a trend per category (2), LLM calls, tokens, perception, failures.
  EXPECT_EQ(s.plots, 8);
  EXPECT_EQ(Count(page, "<img class=\"plot\""), s.plots);
  EXPECT_EQ(Count(page, "src=\"data:image/svg+xml;base64,"), s.plots);
  // Trials in full: the failed ones (prompt-only's long-horizon trial) and the three asked for.
  EXPECT_GE(s.trials_shown, 3);
  EXPECT_EQ(Count(page, "<details class=\"trial\""), s.trials_shown);
  EXPECT_THAT(page, HasSubstr("The dialogue as the operator saw it"));
  EXPECT_THAT(page, HasSubstr("The goal&#39;s verdicts"));
  EXPECT_THAT(page, HasSubstr("Operator: Put the green cube on top of the blue cube"));
  // The kecra trial's checkpoints: its task review and pose reviews, embedded as JPEG.
  EXPECT_GE(s.images, 2);
  EXPECT_EQ(Count(page, "src=\"data:image/jpeg;base64,"), s.images);
  // Videos: copied into the media folder beside the page, linked relatively.
  EXPECT_EQ(s.videos, s.trials_shown);
  EXPECT_EQ(s.media_dir, dir_ / "report_media");
  std::smatch match;
  const std::string video_tag = page.substr(page.find("<video"));
  ASSERT_TRUE(std::regex_search(video_tag, match, std::regex("src=\"(report_media/[^\"]+\\.mp4)\"")));
  EXPECT_GT(fs::file_size(dir_ / match[1].str()), 1000u);
  EXPECT_EQ(Count(page, "<video "), s.videos);
  // Nothing fetched from anywhere: no remote address in the page.
  EXPECT_THAT(page, Not(HasSubstr("http://")));
  EXPECT_THAT(page, Not(HasSubstr("https://")));
}

TEST_F(ReportTest, MarkdownPageLinksItsPngPlotsImagesAndVideos) {
  ReportOptions options = Options({kFixture}, "report.md");
  options.format = ReportFormat::kMarkdown;
  const ReportSummary s = WriteReport(options);
  EXPECT_TRUE(s.warnings.empty());
  const std::string page = ReadFile(s.page);
  EXPECT_THAT(page, HasSubstr("| Success rate (%) |"));
  EXPECT_THAT(page, Not(HasSubstr("<img")));
  // Every link names a file that exists; plots and images are PNG.
  const std::regex link("\\]\\((report_media/[^)]+)\\)");
  int pngs = 0, videos = 0;
  for (auto it = std::sregex_iterator(page.begin(), page.end(), link); it != std::sregex_iterator(); ++it) {
    const fs::path file = dir_ / (*it)[1].str();
    ASSERT_TRUE(fs::is_regular_file(file)) << file;
    if (file.extension() == ".png") {
      EXPECT_EQ(ReadFile(file).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << file;
      ++pngs;
    } else if (file.extension() == ".mp4") {
      ++videos;
    }
  }
  EXPECT_EQ(pngs, s.plots + s.images);
  EXPECT_EQ(videos, s.videos);
  EXPECT_EQ(s.plots, 8);
}

TEST_F(ReportTest, MissingVideosAreSaidAndThePageStillBuilds) {
  const fs::path alone = CopyOfFixture("alone.db");  // its videos folder is not beside it
  const ReportSummary s = WriteReport(Options({alone}));
  EXPECT_EQ(s.videos, 0);
  EXPECT_EQ(s.images, 0);
  ASSERT_FALSE(s.warnings.empty());
  EXPECT_THAT(s.warnings.front(), HasSubstr("is missing"));
  EXPECT_THAT(s.warnings.front(), HasSubstr(".mp4"));
  const std::string page = ReadFile(s.page);
  EXPECT_THAT(page, HasSubstr("id=\"warnings\""));
  EXPECT_THAT(page, HasSubstr("id=\"table1-success\""));
  EXPECT_EQ(Count(page, "<img class=\"plot\""), 8);
  EXPECT_EQ(Count(page, "<video "), 0);
}

TEST_F(ReportTest, DatabaseOfAnotherSchemaIsRefusedByNameAndTheOthersShown) {
  const fs::path newer = CopyOfFixture("newer.db");
  Sql(newer, "UPDATE results_meta SET value = '99' WHERE name = 'schema_version'");
  try {
    WriteReport(Options({newer}));
    FAIL() << "a database of schema version 99 was read";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("newer.db"));
    EXPECT_THAT(e.what(), HasSubstr("schema version 99"));
  }
  EXPECT_FALSE(fs::exists(dir_ / "report.html"));
  const ReportSummary s = WriteReport(Options({newer, kFixture}));
  EXPECT_EQ(s.sets, 1);
  ASSERT_FALSE(s.warnings.empty());
  EXPECT_THAT(s.warnings.front(), HasSubstr("schema version 99"));
  EXPECT_THAT(ReadFile(s.page), HasSubstr("schema version 99"));
}

TEST_F(ReportTest, FilesThatAreNotResultsDatabasesAreRefused) {
  std::ofstream(dir_ / "notes.db") << "not a database\n";
  EXPECT_THROW(WriteReport(Options({dir_ / "notes.db"})), InputError);
  EXPECT_THROW(WriteReport(Options({dir_ / "absent.db"})), InputError);
  try {
    WriteReport(Options({dir_ / "absent.db"}));
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("absent.db' does not exist"));
  }
}

TEST_F(ReportTest, EmptyRunGivesAPageThatSaysSo) {
  const fs::path empty = CopyOfFixture("empty.db");
  Sql(empty, "DELETE FROM trials; DELETE FROM node_events; DELETE FROM llm_calls; DELETE FROM retrievals;");
  const ReportSummary s = WriteReport(Options({empty}));
  EXPECT_EQ(s.trials, 0);
  EXPECT_EQ(s.plots, 0);
  ASSERT_GE(s.warnings.size(), 1u);
  EXPECT_THAT(Joined(s.warnings), HasSubstr("holds no trials"));
  EXPECT_THAT(Joined(s.warnings), HasSubstr("no trial is labelled"));
  const std::string page = ReadFile(s.page);
  EXPECT_THAT(page, HasSubstr("No trials."));
  EXPECT_THAT(page, HasSubstr("id=\"runs\""));
}

TEST_F(ReportTest, WithoutGnuplotThePageHasTablesAndSaysWhy) {
  ReportOptions options = Options({kFixture});
  options.gnuplot = (dir_ / "no-such-gnuplot").string();
  const ReportSummary s = WriteReport(options);
  EXPECT_EQ(s.plots, 0);
  ASSERT_FALSE(s.warnings.empty());
  EXPECT_THAT(s.warnings.front(), HasSubstr("install gnuplot-nox"));
  const std::string page = ReadFile(s.page);
  EXPECT_THAT(page, HasSubstr("install gnuplot-nox"));
  EXPECT_THAT(page, HasSubstr("id=\"table1-success\""));
  EXPECT_GE(s.videos, 1);
}

TEST_F(ReportTest, TwoDatabasesGiveATableEachAndSeriesNamedBySet) {
  const fs::path copy = CopyOfFixture("fixture.db");
  fs::copy(kFixture.parent_path() / "fixture_videos", dir_ / "fixture_videos", fs::copy_options::recursive);
  ReportOptions options = Options({kFixture, copy});
  options.failures_per_cell = 0;
  options.trials.clear();
  const ReportSummary s = WriteReport(options);
  EXPECT_EQ(s.sets, 2);
  EXPECT_EQ(s.trials, 18);
  EXPECT_EQ(s.trials_shown, 0);
  const std::string page = ReadFile(s.page);
  EXPECT_THAT(page, HasSubstr("Table 1: fixture.db#1"));
  EXPECT_THAT(page, HasSubstr("Table 1: fixture.db#2"));
  EXPECT_THAT(page, Not(HasSubstr("Leaderboard of models")));  // one model in both
}

TEST_F(ReportTest, SeveralModelsGetALeaderboard) {
  const fs::path other = CopyOfFixture("other_model.db");
  Sql(other, "UPDATE trials SET model = 'another model', status = CASE WHEN mode = 'kecra' THEN 'goal_not_met' ELSE status END");
  ReportOptions options = Options({kFixture, other});
  options.failures_per_cell = 0;
  options.trials.clear();
  const ReportSummary s = WriteReport(options);
  EXPECT_EQ(s.plots, 9);  // the leaderboard's plot too
  const std::string page = ReadFile(s.page);
  ASSERT_THAT(page, HasSubstr("Leaderboard of models"));
  // The reference planner ranks first: the other model's kecra trials were made failures.
  EXPECT_LT(page.find("<td>reference planner"), page.find("<td>another model"));
}

// A stand-in gnuplot (a shell script) that answers the probe and then hangs or fails.
fs::path FakeGnuplot(const fs::path& dir, const std::string& then) {
  const fs::path program = dir / "fake-gnuplot";
  std::ofstream(program) << "#!/bin/sh\ncase \"$1\" in probe.gp) exit 0;; esac\n" << then << "\n";
  fs::permissions(program, fs::perms::owner_all);
  return program;
}

TEST_F(ReportTest, GnuplotThatHangsIsStoppedAndSaid) {
  ReportOptions options = Options({kFixture});
  options.gnuplot = FakeGnuplot(dir_, "sleep 30").string();
  options.plot_timeout_s = 0.3;
  const ReportSummary s = WriteReport(options);
  EXPECT_EQ(s.plots, 0);
  EXPECT_THAT(Joined(s.warnings), HasSubstr("ran past the 0.3 s limit"));
  EXPECT_THAT(ReadFile(s.page), HasSubstr("id=\"table1-success\""));
}

TEST_F(ReportTest, GnuplotErrorsAreQuotedInTheWarnings) {
  ReportOptions options = Options({kFixture});
  options.gnuplot = FakeGnuplot(dir_, "echo 'line 7: undefined variable: nonsense' >&2; exit 1").string();
  const ReportSummary s = WriteReport(options);
  EXPECT_EQ(s.plots, 0);
  EXPECT_THAT(Joined(s.warnings), HasSubstr("gnuplot could not draw the plot 'Success rate by category and mode"));
  EXPECT_THAT(Joined(s.warnings), HasSubstr("undefined variable: nonsense"));
}

TEST_F(ReportTest, OptionsOutOfRangeAreRefused) {
  ReportOptions options = Options({kFixture});
  options.failures_per_cell = kMaxFailuresPerCell + 1;
  EXPECT_THROW(WriteReport(options), InputError);
  options.failures_per_cell = -1;
  EXPECT_THROW(WriteReport(options), InputError);
  options = Options({kFixture});
  options.out = dir_;  // a folder
  EXPECT_THROW(WriteReport(options), InputError);
  options.out = dir_ / "missing" / "report.html";
  EXPECT_THROW(WriteReport(options), InputError);
}

TEST_F(ReportTest, CommandLineExitsTwoWithOneLineForBadInput) {
  using kecra::testing::RunKecra;
  for (const std::string& arguments :
       {std::string("report ") + (dir_ / "absent.db").string() + " -o " + (dir_ / "r.html").string(),
        "report " + kFixture.string() + " -o " + (dir_ / "r.html").string() + " --format pdf",
        "report " + kFixture.string() + " -o " + (dir_ / "r.html").string() + " --failures 5000",
        "report " + kFixture.string() + " -o " + dir_.string()}) {
    const auto r = RunKecra(arguments);
    EXPECT_EQ(r.status, 2) << arguments << "\n" << r.output;
    EXPECT_EQ(Count(r.output, "\n"), 1) << arguments << "\n" << r.output;
  }
  const auto ok = RunKecra("report " + kFixture.string() + " -o " + (dir_ / "r.html").string());
  EXPECT_EQ(ok.status, 0) << ok.output;
  EXPECT_THAT(ok.output, HasSubstr("9 trials, 8 plots"));
}

}  // namespace
}  // namespace kecra::report
