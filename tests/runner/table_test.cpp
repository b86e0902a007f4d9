// Tables from results: the Wilson and Student-t intervals, Table 1's grouping and order, the paper's numbers, the
// Markdown / CSV / LaTeX texts (checked against files under tests/runner/data), and comparisons of result sets.
// KECRA_UPDATE_EXPECTED=1 writes the expected files from the current output instead of comparing.
#include "kecra/runner/table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <locale>
#include <sstream>
#include <stdexcept>

namespace kecra::runner {
namespace {

constexpr double kTolerance = 1e-4;

// Trials of one cell from a compact code: "S4 F9" is a success in 4 steps and a failure (goal not met) in 9;
// "C2" a crash after 2 steps.
void AddTrials(std::vector<TrialSummary>& trials, const std::string& variant, const std::string& mode,
               const std::string& category, const std::string& model, const std::string& code) {
  std::istringstream in(code);
  std::string trial;
  while (in >> trial) {
    const std::string status = trial[0] == 'S' ? "success" : (trial[0] == 'C' ? "crash" : "goal_not_met");
    trials.push_back({variant, category, mode, model, status, std::stoi(trial.substr(1))});
  }
}

constexpr const char* kReferencePlanner = "reference planner (seed 1)";

// The trials the expected files are built from: 3 modes x the paper's 3 categories with a handful of trials each,
// and a category the paper does not have (kecra only), given in an order Table 1 does not have.
std::vector<TrialSummary> Table1Trials(const std::string& model = kReferencePlanner) {
  std::vector<TrialSummary> trials;
  AddTrials(trials, "", "prompt-only", "long_horizon", model, "F1 F1 F1");
  AddTrials(trials, "", "kecra", "tool_handover", model, "S3 S3");
  AddTrials(trials, "", "no-kg", "cross_arm", model, "S7 F12 F11 S8");
  AddTrials(trials, "", "kecra", "single_arm", model, "S4 S4 S5 S4 F9");
  AddTrials(trials, "", "prompt-only", "single_arm", model, "S1 S1 F1");
  AddTrials(trials, "", "kecra", "long_horizon", model, "S7 S6 F12 C14");
  AddTrials(trials, "", "no-kg", "single_arm", model, "S6 S7 F10 S7");
  AddTrials(trials, "", "kecra", "cross_arm", model, "S5 S5 S6 F11");
  AddTrials(trials, "", "no-kg", "long_horizon", model, "F15 S10 F16");
  AddTrials(trials, "", "prompt-only", "cross_arm", model, "F1 S1 F1");
  return trials;
}

TableContext Table1Context() { return {"results/table1.db", "table1", "7", "3f2c9a1", "lab-1, rack 2"}; }

// A second result set of another model, without two of the first set's cells and with one it does not have.
NamedResults QwenResults() {
  const std::string model = "qwen2.5-7b-instruct";
  NamedResults results{"table1_qwen.db", {"results/table1_qwen.db", "table1", "7", "3f2c9a1", "gpu-2"}, {}};
  AddTrials(results.trials, "", "kecra", "single_arm", model, "S4 S5 S4 S4 S6 S5");
  AddTrials(results.trials, "", "kecra", "cross_arm", model, "S6 F13 S5 S7");
  AddTrials(results.trials, "", "kecra", "long_horizon", model, "F14 S8 F15 F16");
  AddTrials(results.trials, "", "no-kg", "single_arm", model, "S8 F12 S7 F11");
  AddTrials(results.trials, "", "no-kg", "cross_arm", model, "F12 F13 S9 F12");
  AddTrials(results.trials, "", "no-kg", "long_horizon", model, "F16 F17 F15");
  AddTrials(results.trials, "", "no-kg", "tool_handover", model, "S5 F8");
  AddTrials(results.trials, "", "prompt-only", "single_arm", model, "S1 F1 F1");
  AddTrials(results.trials, "", "prompt-only", "cross_arm", model, "F1 F1 F1");
  return results;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Compares `text` byte for byte with tests/runner/data/<file> (KECRA_DATA_DIR is the source root); with
// KECRA_UPDATE_EXPECTED=1 writes the file instead.
void ExpectMatchesFile(const std::string& text, const std::string& file) {
  const char* root = std::getenv("KECRA_DATA_DIR");
  ASSERT_TRUE(root && *root) << "set KECRA_DATA_DIR to the source root (the folder holding tests/runner/data)";
  const std::string path = std::string(root) + "/tests/runner/data/" + file;
  if (const char* update = std::getenv("KECRA_UPDATE_EXPECTED"); update && std::string(update) == "1") {
    std::ofstream(path, std::ios::binary) << text;
  }
  const std::string expected = ReadFile(path);
  ASSERT_FALSE(expected.empty()) << path << " is missing; got:\n" << text;
  EXPECT_EQ(text, expected) << file << " differs (KECRA_UPDATE_EXPECTED=1 rewrites it)";
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// A CSV line split at commas (for lines without quoted fields).
std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

// The value of column `name` in a CSV whose first line is its header.
std::string CsvValue(const std::string& csv, std::size_t row, const std::string& name) {
  const std::vector<std::string> lines = Lines(csv);
  const std::vector<std::string> header = Fields(lines.at(0));
  const std::vector<std::string> fields = Fields(lines.at(row));
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return fields.at(i);
  }
  ADD_FAILURE() << "no column " << name;
  return "";
}

// ---------------------------------------------------------------------------------------------------------------

TEST(WilsonIntervalTest, MatchesKnownValues) {
  const Interval high = WilsonInterval(95, 100);
  EXPECT_NEAR(high.low, 0.8882, kTolerance);
  EXPECT_NEAR(high.high, 0.9785, kTolerance);
  const Interval half = WilsonInterval(5, 10);
  EXPECT_NEAR(half.low, 0.2366, kTolerance);
  EXPECT_NEAR(half.high, 0.7634, kTolerance);
  const Interval none = WilsonInterval(0, 10);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 0.2775, kTolerance);
  const Interval all = WilsonInterval(10, 10);
  EXPECT_NEAR(all.low, 0.7225, kTolerance);
  EXPECT_EQ(all.high, 1.0);
  const Interval empty = WilsonInterval(0, 0);
  EXPECT_EQ(empty.low, 0.0);
  EXPECT_EQ(empty.high, 1.0);
  const Interval z1 = WilsonInterval(95, 100, 1.0);  // another z narrows it
  EXPECT_GT(z1.low, high.low);
  EXPECT_LT(z1.high, high.high);
}

TEST(WilsonIntervalTest, RejectsImpossibleCounts) {
  EXPECT_THROW(WilsonInterval(11, 10), std::invalid_argument);
  EXPECT_THROW(WilsonInterval(-1, 10), std::invalid_argument);
  EXPECT_THROW(WilsonInterval(0, -1), std::invalid_argument);
}

TEST(MeanIntervalTest, MatchesAHandComputedCase) {
  // mean 3, sd 1.5811, se 0.7071, t(0.975, 4) = 2.7764
  const Interval interval = MeanInterval({1, 2, 3, 4, 5});
  EXPECT_NEAR(interval.low, 1.0368, kTolerance);
  EXPECT_NEAR(interval.high, 4.9632, kTolerance);
}

TEST(MeanIntervalTest, UsesStudentTQuantilesForSmallAndLargeSamples) {
  // Values {0, ..., 0, 1}: the half width over the standard error is t(0.975, n - 1).
  const std::vector<std::pair<int, double>> quantiles = {{2, 12.7062}, {3, 4.3027},  {5, 2.7764},   {11, 2.2281},
                                                         {31, 2.0423}, {32, 2.0395}, {101, 1.9840}, {1001, 1.9623}};
  for (const auto& [n, t] : quantiles) {
    std::vector<double> values(n, 0.0);
    values[0] = 1.0;
    const double mean = 1.0 / n;
    const double variance = ((1.0 - mean) * (1.0 - mean) + (n - 1) * mean * mean) / (n - 1);
    const Interval interval = MeanInterval(values);
    EXPECT_NEAR((interval.high - mean) / std::sqrt(variance / n), t, 1e-3) << "n " << n;
    EXPECT_NEAR(interval.low + interval.high, 2.0 * mean, 1e-12) << "n " << n;
  }
}

TEST(MeanIntervalTest, DegenerateInputs) {
  const Interval none = MeanInterval({});
  EXPECT_EQ(none.low, 0.0);
  EXPECT_EQ(none.high, 0.0);
  const Interval one = MeanInterval({4.5});
  EXPECT_EQ(one.low, 4.5);
  EXPECT_EQ(one.high, 4.5);
  const Interval equal = MeanInterval({0.1, 0.1, 0.1});
  EXPECT_EQ(equal.low, 0.1);
  EXPECT_EQ(equal.high, 0.1);
}

TEST(PaperTable1Test, HoldsThePublishedNumbers) {
  const auto kecra_single = PaperTable1("kecra", "single_arm");
  ASSERT_TRUE(kecra_single);
  EXPECT_EQ(kecra_single->success_percent, 95.0);
  EXPECT_EQ(kecra_single->mean_steps, 4.38);
  const auto no_kg_long = PaperTable1("no-kg", "long_horizon");
  ASSERT_TRUE(no_kg_long);
  EXPECT_EQ(no_kg_long->success_percent, 55.0);
  EXPECT_EQ(no_kg_long->mean_steps, 10.13);
  const auto prompt_cross = PaperTable1("prompt-only", "cross_arm");
  ASSERT_TRUE(prompt_cross);
  EXPECT_EQ(prompt_cross->success_percent, 28.0);
  EXPECT_EQ(prompt_cross->mean_steps, 1.0);
  EXPECT_EQ(PaperTable1("kecra", "long_horizon")->success_percent, 77.0);
  EXPECT_EQ(PaperTable1("no-kg", "cross_arm")->mean_steps, 7.19);
  EXPECT_FALSE(PaperTable1("kecra", "tool_handover"));
  EXPECT_FALSE(PaperTable1("other", "single_arm"));
  EXPECT_FALSE(PaperTable1("KECRA", "single_arm"));
}

TEST(ParseTableFormatTest, KnowsTheThreeNames) {
  EXPECT_EQ(ParseTableFormat("md"), TableFormat::kMarkdown);
  EXPECT_EQ(ParseTableFormat("csv"), TableFormat::kCsv);
  EXPECT_EQ(ParseTableFormat("latex"), TableFormat::kLatex);
  EXPECT_FALSE(ParseTableFormat("html"));
  EXPECT_FALSE(ParseTableFormat(""));
  EXPECT_FALSE(ParseTableFormat("MD"));
}

TEST(BuildTable1Test, GroupsAndOrdersCells) {
  std::vector<TrialSummary> trials;
  AddTrials(trials, "hard", "zz-mode", "zeta", "model b", "S2");
  AddTrials(trials, "hard", "prompt-only", "cross_arm", "model a", "F1 S1");
  AddTrials(trials, "easy", "kecra", "single_arm", "model b", "S4 F6 S5");
  AddTrials(trials, "hard", "kecra", "alpha", "model a", "C3");
  AddTrials(trials, "hard", "aa-mode", "single_arm", "model a", "S9");
  AddTrials(trials, "easy", "no-kg", "cross_arm", "model a", "S7");
  AddTrials(trials, "hard", "kecra", "single_arm", "model b", "S4");
  const Table1 table = BuildTable1(trials, Table1Context());

  EXPECT_EQ(table.context.source, "results/table1.db");
  EXPECT_EQ(table.models, (std::vector<std::string>{"model a", "model b"}));
  EXPECT_FALSE(table.reference_planner);
  EXPECT_EQ(table.categories, (std::vector<std::string>{"single_arm", "cross_arm", "alpha", "zeta"}));
  std::vector<std::pair<std::string, std::string>> rows;
  for (const Table1Row& row : table.rows) {
    rows.emplace_back(row.variant, row.mode);
    EXPECT_EQ(row.cells.size(), table.categories.size());
  }
  const std::vector<std::pair<std::string, std::string>> expected_rows = {{"hard", "kecra"},   {"hard", "prompt-only"},
                                                                          {"hard", "aa-mode"}, {"hard", "zz-mode"},
                                                                          {"easy", "kecra"},   {"easy", "no-kg"}};
  EXPECT_EQ(rows, expected_rows);

  const TableCell& easy_kecra_single = table.rows[4].cells[0];
  EXPECT_EQ(easy_kecra_single.n, 3);
  EXPECT_EQ(easy_kecra_single.successes, 2);
  EXPECT_NEAR(easy_kecra_single.success_rate, 2.0 / 3.0, 1e-12);
  EXPECT_EQ(easy_kecra_single.success_ci.low, WilsonInterval(2, 3).low);
  EXPECT_EQ(easy_kecra_single.success_ci.high, WilsonInterval(2, 3).high);
  EXPECT_NEAR(easy_kecra_single.mean_steps, 5.0, 1e-12);  // failed trials count with their steps
  EXPECT_NEAR(easy_kecra_single.steps_ci.low, MeanInterval({4, 6, 5}).low, 1e-12);
  EXPECT_NEAR(easy_kecra_single.steps_ci.high, MeanInterval({4, 6, 5}).high, 1e-12);

  const TableCell& hard_kecra_alpha = table.rows[0].cells[2];
  EXPECT_EQ(hard_kecra_alpha.n, 1);
  EXPECT_EQ(hard_kecra_alpha.successes, 0);  // a crash is no success
  EXPECT_EQ(hard_kecra_alpha.mean_steps, 3.0);
  const TableCell& hard_kecra_cross = table.rows[0].cells[1];  // none ran
  EXPECT_EQ(hard_kecra_cross.n, 0);
  EXPECT_EQ(hard_kecra_cross.success_rate, 0.0);
  EXPECT_EQ(hard_kecra_cross.success_ci.high, 1.0);
  EXPECT_EQ(hard_kecra_cross.mean_steps, 0.0);
}

TEST(BuildTable1Test, ReferencePlannerOnlyWhenEveryModelIsIt) {
  std::vector<TrialSummary> trials;
  AddTrials(trials, "", "kecra", "single_arm", "reference planner (seed 1)", "S4");
  AddTrials(trials, "", "kecra", "single_arm", "reference planner (seed 2)", "S4");
  EXPECT_TRUE(BuildTable1(trials, {}).reference_planner);
  EXPECT_EQ(BuildTable1(trials, {}).models.size(), 2u);
  AddTrials(trials, "", "kecra", "single_arm", "llama3 (reference planner)", "S4");
  EXPECT_FALSE(BuildTable1(trials, {}).reference_planner);
  const Table1 empty = BuildTable1({}, {});
  EXPECT_FALSE(empty.reference_planner);
  EXPECT_TRUE(empty.rows.empty());
  EXPECT_TRUE(empty.categories.empty());
  EXPECT_NE(FormatTable1(empty, TableFormat::kMarkdown).find("No trials."), std::string::npos);
}

TEST(FormatTable1Test, MarkdownMatchesTheExpectedFile) {
  const std::string text = FormatTable1(BuildTable1(Table1Trials(), Table1Context()), TableFormat::kMarkdown);
  ExpectMatchesFile(text, "table1_expected.md");
  EXPECT_NE(text.find("not a language model"), std::string::npos);
  EXPECT_NE(text.find("| KECRA (full) | 80.0 [37.6, 96.4] (n=5) | 95.0 |"), std::string::npos);
  EXPECT_EQ(text.find("| Variant"), std::string::npos);  // no variant in these trials
}

TEST(FormatTable1Test, CsvMatchesTheExpectedFile) {
  const std::string text = FormatTable1(BuildTable1(Table1Trials(), Table1Context()), TableFormat::kCsv);
  ExpectMatchesFile(text, "table1_expected.csv");
  EXPECT_EQ(Lines(text).size(), 1u + 3u * 4u);  // header, 3 modes x 4 categories
}

TEST(FormatTable1Test, LatexMatchesTheExpectedFile) {
  const std::string text = FormatTable1(BuildTable1(Table1Trials(), Table1Context()), TableFormat::kLatex);
  ExpectMatchesFile(text, "table1_expected.tex");
  EXPECT_NE(text.find("\\toprule"), std::string::npos);
  EXPECT_NE(text.find("tool\\_handover"), std::string::npos);
}

TEST(FormatTable1Test, OtherModelsAreNotCalledTheReferencePlanner) {
  const std::string text = FormatTable1(BuildTable1(Table1Trials("gpt-4o"), Table1Context()), TableFormat::kMarkdown);
  EXPECT_NE(text.find("- Model: gpt-4o\n"), std::string::npos);
  EXPECT_EQ(text.find("reference planner"), std::string::npos);
}

TEST(FormatTable1Test, VariantsGetAColumnAndTextIsEscaped) {
  std::vector<TrialSummary> trials;
  AddTrials(trials, "a&b_c 50%", "kecra", "single_arm", "gpt \"4\", large", "S4 F5");
  AddTrials(trials, "", "x^y~z\\w|v", "single_arm", "gpt \"4\", large", "S2");
  const Table1 table = BuildTable1(trials, {"db", "suite#1", "1", "r", "h"});

  const std::string markdown = FormatTable1(table, TableFormat::kMarkdown);
  EXPECT_NE(markdown.find("| Variant | Mode |"), std::string::npos);
  EXPECT_NE(markdown.find("| a&b_c 50% | KECRA (full) |"), std::string::npos);
  EXPECT_NE(markdown.find("| (none) | x^y~z\\w\\|v |"), std::string::npos);

  const std::string latex = FormatTable1(table, TableFormat::kLatex);
  EXPECT_NE(latex.find("a\\&b\\_c 50\\% & KECRA (full) &"), std::string::npos);
  EXPECT_NE(latex.find("x\\textasciicircum{}y\\textasciitilde{}z\\textbackslash{}w|v &"), std::string::npos);
  EXPECT_NE(latex.find("\\midrule\n(none) &"), std::string::npos);  // a rule between variants

  const std::string csv = FormatTable1(table, TableFormat::kCsv);
  EXPECT_NE(csv.find("\"gpt \"\"4\"\", large\""), std::string::npos);
  EXPECT_NE(csv.find("\na&b_c 50%,kecra,single_arm,2,1,50.0,"), std::string::npos);
}

TEST(FormatTable1Test, NumbersIgnoreTheGlobalLocale) {
  // The classic locale's numpunct replaced by one with a decimal comma, as a German locale would have.
  struct CommaDecimal : std::numpunct<char> {
    char do_decimal_point() const override { return ','; }
  };
  const std::locale previous = std::locale::global(std::locale(std::locale::classic(), new CommaDecimal));
  const std::string text = FormatTable1(BuildTable1(Table1Trials(), Table1Context()), TableFormat::kCsv);
  std::locale::global(previous);
  EXPECT_EQ(text, FormatTable1(BuildTable1(Table1Trials(), Table1Context()), TableFormat::kCsv));
  EXPECT_NE(text.find(",80.0,"), std::string::npos);
}

TEST(FormatComparisonTest, MarkdownMatchesTheExpectedFile) {
  const std::vector<NamedResults> results = {{"table1_reference.db", Table1Context(), Table1Trials()}, QwenResults()};
  const std::string text = FormatComparison(results, TableFormat::kMarkdown);
  ExpectMatchesFile(text, "compare_expected.md");
  EXPECT_NE(text.find("### Leaderboard"), std::string::npos);
  EXPECT_NE(text.find("- Only in table1_reference.db: KECRA (full) / tool_handover (n=2); "
                      "Prompt-only baseline / Long-horizon (n=3)"),
            std::string::npos);
  EXPECT_NE(text.find("- Only in table1_qwen.db: KECRA – w/o KG / tool_handover (n=2)"), std::string::npos);
}

TEST(FormatComparisonTest, CsvAndLatexHoldEveryCellAndTheLeaderboard) {
  const std::vector<NamedResults> results = {{"table1_reference.db", Table1Context(), Table1Trials()}, QwenResults()};
  const std::string csv = FormatComparison(results, TableFormat::kCsv);
  const std::vector<std::string> lines = Lines(csv);
  // header, 11 cells (8 in both, 2 only in the baseline, 1 only in the other), blank, leaderboard header, 2 models
  ASSERT_EQ(lines.size(), 1u + 11u + 1u + 1u + 2u);
  EXPECT_EQ(lines[12], "");
  EXPECT_EQ(lines[13].rfind("rank,model,n,successes,", 0), 0u);
  EXPECT_EQ(CsvValue(csv, 1, "mode"), "kecra");
  EXPECT_EQ(CsvValue(csv, 1, "category"), "single_arm");
  EXPECT_EQ(CsvValue(csv, 1, "in"), "both");
  EXPECT_EQ(CsvValue(csv, 4, "category"), "tool_handover");
  EXPECT_EQ(CsvValue(csv, 4, "in"), "baseline");
  EXPECT_EQ(CsvValue(csv, 4, "success_difference_pp"), "");

  const std::string latex = FormatComparison(results, TableFormat::kLatex);
  EXPECT_NE(latex.find("\\multicolumn{7}{l}{KECRA (full) / tool\\_handover ($n$=2, only in table1\\_reference.db)}"),
            std::string::npos);
  EXPECT_NE(latex.find("Rank & Model &"), std::string::npos);
  EXPECT_NE(latex.find("qwen2.5-7b-instruct"), std::string::npos);
}

TEST(FormatComparisonTest, NewcombeAndWelchIntervalsMatchHandComputedValues) {
  // Newcombe (1998), method 10: 56/70 - 48/80 = 0.2000 [0.0524, 0.3339]. Welch: {2, 4, 6, 8} - {1, 2, 3, 4, 5}
  // = 2 with df 4.7494 and t(0.975, 4.7494) = 2.6119: [-1.8446, 5.8446].
  NamedResults baseline{"a", {}, {}};
  NamedResults compared{"b", {}, {}};
  for (int i = 0; i < 80; ++i) baseline.trials.push_back({"", "single_arm", "kecra", "m", i < 48 ? "success" : "x", 4});
  for (int i = 0; i < 70; ++i) compared.trials.push_back({"", "single_arm", "kecra", "m", i < 56 ? "success" : "x", 4});
  AddTrials(baseline.trials, "", "kecra", "cross_arm", "m", "S1 S2 S3 S4 S5");
  AddTrials(compared.trials, "", "kecra", "cross_arm", "m", "S2 S4 S6 S8");
  const std::string csv = FormatComparison({baseline, compared}, TableFormat::kCsv);
  EXPECT_EQ(Lines(csv).size(), 3u);  // one model: no leaderboard
  EXPECT_EQ(CsvValue(csv, 1, "success_difference_pp"), "20.0");
  EXPECT_EQ(CsvValue(csv, 1, "success_difference_low_pp"), "5.2");
  EXPECT_EQ(CsvValue(csv, 1, "success_difference_high_pp"), "33.4");
  EXPECT_EQ(CsvValue(csv, 1, "steps_difference"), "0.00");
  EXPECT_EQ(CsvValue(csv, 1, "steps_df"), "");  // no variance on either side
  EXPECT_EQ(CsvValue(csv, 2, "category"), "cross_arm");
  EXPECT_EQ(CsvValue(csv, 2, "steps_difference"), "2.00");
  EXPECT_EQ(CsvValue(csv, 2, "steps_difference_low"), "-1.84");
  EXPECT_EQ(CsvValue(csv, 2, "steps_difference_high"), "5.84");
  EXPECT_EQ(CsvValue(csv, 2, "steps_df"), "4.75");

  const std::string markdown = FormatComparison({baseline, compared}, TableFormat::kMarkdown);
  EXPECT_NE(markdown.find("| +20.0 [+5.2, +33.4] |"), std::string::npos);
  EXPECT_NE(markdown.find("| +2.00 [-1.84, +5.84] |"), std::string::npos);
  EXPECT_EQ(markdown.find("Leaderboard"), std::string::npos);
  EXPECT_NE(FormatComparison({baseline, compared}, TableFormat::kLatex).find("+2.00 [$-$1.84, +5.84]"),
            std::string::npos);
}

TEST(FormatComparisonTest, NeedsAtLeastTwoSets) {
  EXPECT_THROW(FormatComparison({}, TableFormat::kMarkdown), std::invalid_argument);
  EXPECT_THROW(FormatComparison({{"a", Table1Context(), Table1Trials()}}, TableFormat::kMarkdown),
               std::invalid_argument);
  EXPECT_THROW(FormatComparison({{"a", Table1Context(), Table1Trials()}}, TableFormat::kCsv), std::invalid_argument);
}

}  // namespace
}  // namespace kecra::runner
