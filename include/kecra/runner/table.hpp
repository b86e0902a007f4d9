// Tables from results: the paper's Table 1 (success % and mean steps per category and mode) with
// 95 % intervals, n per cell and the paper's numbers beside; comparisons of several results
// (per-cell differences with intervals, a leaderboard of models). Pure functions over trial
// summaries read from a results database (results_db.hpp); no I/O.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace kecra::runner {

// What a table needs from one trial.
struct TrialSummary {
  std::string variant;   // the suite variant ("" when the suite has none)
  std::string category;  // "single_arm", "cross_arm", "long_horizon" (or another category name)
  std::string mode;      // "kecra", "no-kg", "prompt-only"
  std::string model;     // the chat model as it describes itself, e.g. "reference planner (seed 1)"
  std::string status;    // a TrialStatus name: "success", "goal_not_met", ..., "crash"
  int steps = 0;         // the paper's steps
};

// Where the results came from, printed with the table.
struct TableContext {
  std::string source;    // e.g. "results/table1.db" (or several, joined by ", ")
  std::string suite;     // suite name
  std::string seed;      // suite seed, as text
  std::string revision;  // kecra revision the trials were run with
  std::string host;      // host name(s)
};

// A closed interval [low, high].
struct Interval {
  double low = 0.0;
  double high = 0.0;
};

// The 95 % Wilson score interval of a binomial proportion successes / n (as fractions in [0, 1]);
// n = 0 gives [0, 1].
Interval WilsonInterval(int successes, int n, double z = 1.959963984540054);

// The 95 % Student-t interval of the mean of `values` (n - 1 degrees of freedom); a single value
// or values that are all equal give [mean, mean]; no values give [0, 0].
Interval MeanInterval(const std::vector<double>& values);

// One cell of Table 1: the trials of one (variant, mode, category).
struct TableCell {
  int n = 0;
  int successes = 0;
  double success_rate = 0.0;  // successes / n, fraction
  Interval success_ci;        // Wilson, fraction
  double mean_steps = 0.0;    // over all n trials (failed ones with the steps they took)
  Interval steps_ci;          // Student t
};

// The paper's published cell (Table 1 of the KECRA paper), when it has one.
struct PaperCell {
  double success_percent = 0.0;
  double mean_steps = 0.0;
};

// The paper's Table 1: KECRA (full) 95/89/77 % and 4.38/4.99/6.74 steps; w/o KG 86/78/55 % and
// 6.78/7.19/10.13; prompt-only 71/28/5 % and 1.00 steps; for mode "kecra", "no-kg", "prompt-only"
// and category "single_arm", "cross_arm", "long_horizon". nullopt for anything else.
std::optional<PaperCell> PaperTable1(const std::string& mode, const std::string& category);

struct Table1Row {
  std::string variant;
  std::string mode;
  std::vector<TableCell> cells;  // one per Table1::categories entry (n = 0 where none ran)
};

struct Table1 {
  TableContext context;
  std::vector<std::string> models;      // distinct models in the trials, sorted
  bool reference_planner = false;       // every model is the offline reference planner
  std::vector<std::string> categories;  // single_arm, cross_arm, long_horizon first (those present), then others sorted
  std::vector<Table1Row> rows;          // by variant (suite order: first seen), then mode kecra, no-kg, prompt-only, others
};

// Builds Table 1 from trial summaries (any order).
Table1 BuildTable1(const std::vector<TrialSummary>& trials, const TableContext& context);

// People's names of the paper's modes and categories ("KECRA (full)", "Single-arm"); others as they are.
std::string ModeTitle(const std::string& mode);
std::string CategoryTitle(const std::string& category);

// The table's context as "Name: value" lines (source, suite and seed, revision, host, the models),
// and the note on what its intervals are.
std::vector<std::string> Table1ContextLines(const Table1& table);
extern const char* const kTable1IntervalNote;

enum class TableFormat { kMarkdown, kCsv, kLatex };
// "md", "csv", "latex"; nullopt otherwise.
std::optional<TableFormat> ParseTableFormat(const std::string& name);

// The table as text in `format`, with the context and the model named above it (Markdown,
// LaTeX comments) or in columns (CSV), and the paper's numbers beside each measured cell.
std::string FormatTable1(const Table1& table, TableFormat format);

// One result set in a comparison (one results database).
struct NamedResults {
  std::string name;  // e.g. the file name
  TableContext context;
  std::vector<TrialSummary> trials;
};

// One model's standing over all its trials (every set, mode and category).
struct ModelStanding {
  std::string model;
  TableCell all;                  // n, successes, rate with Wilson interval, mean steps with t interval
  std::vector<std::string> sets;  // names of the sets holding the model
};

// Models by success rate over all their trials (highest first, ties by name); empty when the sets
// hold fewer than two models.
std::vector<ModelStanding> RankModels(const std::vector<NamedResults>& results);

// Per-cell differences of every result set against the first (success-rate difference with
// Newcombe's hybrid Wilson interval, mean-steps difference with Welch's interval), and, when the
// sets hold more than one model, a leaderboard of models by success rate over all their trials
// (with the Wilson interval and n). Throws std::invalid_argument for fewer than two sets.
std::string FormatComparison(const std::vector<NamedResults>& results, TableFormat format);

}  // namespace kecra::runner
