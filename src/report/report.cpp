#include "kecra/report/report.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <locale>
#include <map>
#include <set>
#include <sstream>

#include "gnuplot.hpp"
#include "kecra/core/build_info.hpp"
#include "kecra/core/error.hpp"
#include "kecra/core/text.hpp"
#include "kecra/runner/results_db.hpp"
#include "kecra/runner/table.hpp"
#include "kecra/vocab/pose.hpp"
#include "kecra/vocab/task.hpp"
#include "page.hpp"

namespace kecra::report {
namespace {

namespace fs = std::filesystem;
using runner::TrialRow;

// ------------------------------------------------------------------ the data

// One results database, read.
struct ResultSet {
  std::string name;  // its file name (made unique among the sets)
  fs::path path;
  std::vector<runner::RunRecord> runs;
  std::vector<TrialRow> rows;  // suite stream order, then trial index
  runner::NamedResults results;
  std::unique_ptr<runner::ResultsDb> db;
};

// A series of the plots: one mode (of one variant, of one set when there are several).
struct SeriesKey {
  std::string set, variant, mode;
  bool operator<(const SeriesKey& o) const { return std::tie(set, variant, mode) < std::tie(o.set, o.variant, o.mode); }
};

// Every trial of every set, with the series and categories in the page's order.
struct Collected {
  std::vector<SeriesKey> series;      // sets in order, variants as first seen, modes in paper order
  std::vector<std::string> categories;  // paper's first, then others sorted
  bool several_sets = false;
  // (series, category) -> the trials (pointers into the sets' rows), in stream then trial order.
  std::map<std::pair<SeriesKey, std::string>, std::vector<const TrialRow*>> cells;
};

const std::vector<std::string> kPaperModes = {"kecra", "no-kg", "prompt-only"};
const std::vector<std::string> kPaperCategories = {"single_arm", "cross_arm", "long_horizon"};

// The rank of `name` in `known` (known.size() when absent).
std::size_t RankIn(const std::vector<std::string>& known, const std::string& name) {
  return static_cast<std::size_t>(std::find(known.begin(), known.end(), name) - known.begin());
}

Collected Collect(const std::vector<ResultSet>& sets) {
  Collected c;
  c.several_sets = sets.size() > 1;
  std::set<std::string> categories;
  for (const ResultSet& set : sets) {
    std::vector<std::string> variants;
    std::map<std::string, std::set<std::string>> modes;
    for (const TrialRow& row : set.rows) {
      if (std::find(variants.begin(), variants.end(), row.suite_variant) == variants.end()) variants.push_back(row.suite_variant);
      modes[row.suite_variant].insert(row.mode);
      categories.insert(row.category);
      c.cells[{SeriesKey{set.name, row.suite_variant, row.mode}, row.category}].push_back(&row);
    }
    for (const std::string& variant : variants) {
      std::vector<std::string> ordered(modes[variant].begin(), modes[variant].end());
      std::stable_sort(ordered.begin(), ordered.end(), [](const std::string& a, const std::string& b) {
        return RankIn(kPaperModes, a) < RankIn(kPaperModes, b);
      });
      for (const std::string& mode : ordered) c.series.push_back({set.name, variant, mode});
    }
  }
  c.categories.assign(categories.begin(), categories.end());
  std::stable_sort(c.categories.begin(), c.categories.end(), [](const std::string& a, const std::string& b) {
    return RankIn(kPaperCategories, a) < RankIn(kPaperCategories, b);
  });
  return c;
}

std::string SeriesLabel(const SeriesKey& key, bool several_sets) {
  std::string label = key.mode;
  if (!key.variant.empty()) label = key.variant + " " + label;
  if (several_sets) label = key.set + ": " + label;
  return label;
}

std::string CategoryShort(const std::string& category) {
  std::string text = category;
  std::replace(text.begin(), text.end(), '_', ' ');
  return text;
}

// ------------------------------------------------------------------ numbers as text

std::string Fixed(double value, int decimals) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << std::fixed << std::setprecision(decimals) << value;
  std::string text = out.str();
  if (text.find_first_not_of("-0.") == std::string::npos && text[0] == '-') text.erase(0, 1);
  return text;
}

// A data file's number: fixed decimals, or NaN (gnuplot skips it).
std::string DataNumber(double value) { return std::isfinite(value) ? Fixed(value, 4) : "NaN"; }

std::string Percent(double fraction) { return Fixed(100.0 * fraction, 1); }

// ------------------------------------------------------------------ plot styles (readable in grey)

// Colours of different lightness, so that the series stay apart in grey too.
const std::vector<std::string> kColours = {"#1b3a6b", "#d08a2c", "#5a9e4b", "#8c2d3b", "#7f7f7f", "#4b86c2", "#b5a33a", "#3d2b56"};
// Bar fills: solid, then hatchings.
const std::vector<std::string> kFills = {"solid 0.9", "pattern 4", "pattern 2", "pattern 5", "pattern 1", "pattern 6", "pattern 7", "solid 0.35"};
const std::vector<int> kPoints = {7, 5, 9, 13, 11, 15, 6, 4};

std::string Colour(std::size_t i) { return "lc rgb '" + kColours[i % kColours.size()] + "'"; }
std::string Fill(std::size_t i) { return "fs " + kFills[i % kFills.size()] + " border lc rgb 'black'"; }

constexpr const char* kAxes =
    "set border 3\nset xtics nomirror\nset ytics nomirror\nset grid ytics lc rgb '#d0d0d0' lw 1\n"
    "set key outside bottom center horizontal\nset errorbars lc rgb 'black' lw 1.3\n";

// The xtics of grouped positions: one label at each category's centre.
std::string CategoryTics(const std::vector<std::string>& categories, std::size_t series) {
  std::string tics = "set xtics (";
  for (std::size_t k = 0; k < categories.size(); ++k) {
    tics += (k ? ", " : "") + GnuplotQuoted(CategoryShort(categories[k])) + " " +
            Fixed(static_cast<double>(k * (series + 1)) + (static_cast<double>(series) + 1.0) / 2.0, 2);
  }
  return tics + ")\n";
}

// Box plots of one value per trial, grouped by category, one box per series.
PlotSpec BoxPlot(const std::string& id, const std::string& title, const std::string& ylabel, const Collected& c,
                 double (*value)(const TrialRow&)) {
  PlotSpec plot;
  plot.id = id;
  plot.title = title;
  std::ostringstream data, body;
  body << kAxes << "set style data boxplot\nset style boxplot outliers pointtype 7\nset pointsize 0.45\nset boxwidth 0.75\n"
       << "set ylabel " << GnuplotQuoted(ylabel) << "\nset yrange [0:*]\n"
       << CategoryTics(c.categories, c.series.size()) << "set xrange [0:" << c.categories.size() * (c.series.size() + 1) << "]\n";
  std::vector<std::string> clauses;
  int block = 0;
  std::set<std::size_t> titled;
  for (std::size_t k = 0; k < c.categories.size(); ++k) {
    for (std::size_t s = 0; s < c.series.size(); ++s) {
      const auto found = c.cells.find({c.series[s], c.categories[k]});
      if (found == c.cells.end()) continue;
      std::vector<double> values;
      for (const TrialRow* row : found->second) {
        const double v = value(*row);
        if (std::isfinite(v)) values.push_back(v);
      }
      if (values.empty()) continue;
      if (block > 0) data << "\n\n";
      for (double v : values) data << DataNumber(v) << "\n";
      const double x = static_cast<double>(k * (c.series.size() + 1) + s + 1);
      const bool first = titled.insert(s).second;
      clauses.push_back("'box.dat' index " + std::to_string(block) + " using (" + Fixed(x, 1) + "):1 " + Colour(s) + " " + Fill(s) +
                        (first ? " title " + GnuplotQuoted(SeriesLabel(c.series[s], c.several_sets)) : " notitle"));
      ++block;
    }
  }
  if (clauses.empty()) return {};
  body << "plot " << Join(clauses, ", \\\n     ") << "\n";
  plot.body = body.str();
  plot.data.push_back({"box.dat", data.str()});
  return plot;
}

double StepsOf(const TrialRow& r) { return r.steps; }
double LlmCallsOf(const TrialRow& r) { return r.llm_calls; }
double KiloTokensOf(const TrialRow& r) { return static_cast<double>(r.prompt_tokens + r.completion_tokens) / 1000.0; }

// Success rate by category, one bar per series, with the Wilson interval as error bars.
PlotSpec SuccessPlot(const Collected& c) {
  PlotSpec plot;
  plot.id = "success";
  plot.title = "Success rate by category and mode, with 95 % Wilson intervals";
  std::ostringstream data, body;
  for (const std::string& category : c.categories) {
    data << GnuplotQuoted(CategoryShort(category));
    for (const SeriesKey& series : c.series) {
      const auto found = c.cells.find({series, category});
      if (found == c.cells.end()) {
        data << " NaN NaN NaN";
        continue;
      }
      int successes = 0;
      for (const TrialRow* row : found->second) successes += row->status == "success";
      const int n = static_cast<int>(found->second.size());
      const runner::Interval ci = runner::WilsonInterval(successes, n);
      data << " " << DataNumber(100.0 * successes / n) << " " << DataNumber(100.0 * ci.low) << " " << DataNumber(100.0 * ci.high);
    }
    data << "\n";
  }
  body << kAxes << "set style data histogram\nset style histogram errorbars gap 2 lw 1.2\nset boxwidth 0.9\n"
       << "set yrange [0:105]\nset ylabel 'success rate (%)'\n";
  std::vector<std::string> clauses;
  for (std::size_t s = 0; s < c.series.size(); ++s) {
    const int col = static_cast<int>(2 + 3 * s);
    clauses.push_back("'success.dat' using " + std::to_string(col) + ":" + std::to_string(col + 1) + ":" + std::to_string(col + 2) +
                      (s == 0 ? ":xtic(1)" : "") + " " + Colour(s) + " " + Fill(s) + " title " +
                      GnuplotQuoted(SeriesLabel(c.series[s], c.several_sets)));
  }
  body << "plot " << Join(clauses, ", \\\n     ") << "\n";
  plot.body = body.str();
  plot.data.push_back({"success.dat", data.str()});
  return plot;
}

// Steps against trial index in one category, a point per trial and the running mean per series:
// what memory learns over a stream (full mode against no-kg).
PlotSpec TrendPlot(const Collected& c, const std::string& category) {
  PlotSpec plot;
  plot.id = "trend_" + category;
  plot.title = "Steps against trial index, " + CategoryShort(category) + ": each trial (points) and the running mean (lines)";
  std::ostringstream data, body;
  body << kAxes << "set ylabel 'steps'\nset xlabel 'trial index in the stream'\nset yrange [0:*]\nset pointsize 0.5\n";
  std::vector<std::string> clauses;
  int block = 0, first = -1, last = 0;
  for (std::size_t s = 0; s < c.series.size(); ++s) {
    const auto found = c.cells.find({c.series[s], category});
    if (found == c.cells.end()) continue;
    if (block > 0) data << "\n\n";
    for (const TrialRow* row : found->second) {
      first = first < 0 ? row->trial_index : std::min(first, row->trial_index);
      last = std::max(last, row->trial_index);
    }
    double sum = 0.0;
    int n = 0;
    for (const TrialRow* row : found->second) {
      sum += row->steps;
      ++n;
      data << row->trial_index << " " << row->steps << " " << DataNumber(sum / n) << "\n";
    }
    const std::string index = "'trend.dat' index " + std::to_string(block);
    clauses.push_back(index + " using 1:2 with points pt " + std::to_string(kPoints[s % kPoints.size()]) + " " + Colour(s) + " notitle");
    clauses.push_back(index + " using 1:3 with lines lw 2.2 dt " + std::to_string(s % 5 + 1) + " " + Colour(s) + " title " +
                      GnuplotQuoted(SeriesLabel(c.series[s], c.several_sets) + " (running mean)"));
    ++block;
  }
  if (clauses.empty()) return {};
  body << "set xrange [" << first - 0.5 << ":" << last + 0.5 << "]\nset xtics " << std::max(1, (last - first) / 10) << "\n";
  body << "plot " << Join(clauses, ", \\\n     ") << "\n";
  plot.body = body.str();
  plot.data.push_back({"trend.dat", data.str()});
  return plot;
}

// The perception error of the starting scenes per category (each scene once: every mode's trial
// of a label starts from the same layout).
PlotSpec PerceptionPlot(const std::vector<ResultSet>& sets, const std::vector<std::string>& categories) {
  PlotSpec plot;
  plot.id = "perception";
  plot.title = "Perception error against ground truth: mean position error of the detected objects per starting scene";
  std::ostringstream data, body;
  body << kAxes << "set style data boxplot\nset style boxplot outliers pointtype 7\nset pointsize 0.45\nset boxwidth 0.6\n"
       << "set ylabel 'mean position error (mm)'\nset yrange [0:*]\nset key off\n";
  std::vector<std::string> clauses, tics;
  int block = 0;
  for (std::size_t k = 0; k < categories.size(); ++k) {
    std::set<std::string> seen;
    std::vector<double> values;
    for (const ResultSet& set : sets) {
      for (const TrialRow& row : set.rows) {
        if (row.category != categories[k] || row.perception_tp == 0 || !seen.insert(set.name + "|" + row.label).second) continue;
        values.push_back(1000.0 * row.perception_mean_error_m);
      }
    }
    if (values.empty()) continue;
    if (block > 0) data << "\n\n";
    for (double v : values) data << DataNumber(v) << "\n";
    clauses.push_back("'perception.dat' index " + std::to_string(block) + " using (" + std::to_string(k + 1) + "):1 " + Colour(0) + " " +
                      Fill(0) + " notitle");
    tics.push_back(GnuplotQuoted(CategoryShort(categories[k])) + " " + std::to_string(k + 1));
    ++block;
  }
  if (clauses.empty()) return {};
  body << "set xtics (" << Join(tics, ", ") << ")\nset xrange [0.3:" << categories.size() + 0.7 << "]\n";
  body << "plot " << Join(clauses, ", \\\n     ") << "\n";
  plot.body = body.str();
  plot.data.push_back({"perception.dat", data.str()});
  return plot;
}

// Failed trials per cell, stacked by status.
PlotSpec FailurePlot(const Collected& c) {
  PlotSpec plot;
  plot.id = "failures";
  plot.title = "Failure reasons: failed trials per mode and category, by status";
  std::vector<std::string> statuses;  // the closed set's order, those present
  for (const auto& [status, name] : harness::kTrialStatusNames) {
    if (status == harness::TrialStatus::kSuccess) continue;
    for (const auto& [key, rows] : c.cells) {
      if (std::any_of(rows.begin(), rows.end(), [status_name = name](const TrialRow* r) { return r->status == status_name; })) {
        statuses.push_back(name);
        break;
      }
    }
  }
  if (statuses.empty()) return {};
  std::ostringstream data, body;
  long most = 0;
  for (const SeriesKey& series : c.series) {
    for (const std::string& category : c.categories) {
      const auto found = c.cells.find({series, category});
      if (found == c.cells.end()) continue;
      data << GnuplotQuoted(SeriesLabel(series, c.several_sets) + "\n" + CategoryShort(category));
      long failed = 0;
      for (const std::string& status : statuses) {
        const long count = std::count_if(found->second.begin(), found->second.end(), [&](const TrialRow* r) { return r->status == status; });
        data << " " << count;
        failed += count;
      }
      most = std::max(most, failed);
      data << "\n";
    }
  }
  body << kAxes << "set style data histogram\nset style histogram rowstacked\nset boxwidth 0.7\nset ylabel 'failed trials'\n"
       << "set yrange [0:*]\nset ytics " << std::max(1L, (most + 7) / 8) << "\nset xtics rotate by -35 left font ',9'\nset bmargin 7\n";
  std::vector<std::string> clauses;
  for (std::size_t s = 0; s < statuses.size(); ++s) {
    std::string title = statuses[s];
    std::replace(title.begin(), title.end(), '_', ' ');
    clauses.push_back("'failures.dat' using " + std::to_string(s + 2) + (s == 0 ? ":xtic(1)" : "") + " " + Colour(s) + " " + Fill(s) +
                      " title " + GnuplotQuoted(title));
  }
  body << "plot " << Join(clauses, ", \\\n     ") << "\n";
  plot.body = body.str();
  plot.data.push_back({"failures.dat", data.str()});
  plot.height = 460;
  return plot;
}

// The models by success rate over all their trials, with Wilson intervals.
PlotSpec LeaderboardPlot(const std::vector<runner::ModelStanding>& standings) {
  PlotSpec plot;
  plot.id = "leaderboard";
  plot.title = "Leaderboard: success rate of each model over all its trials, with 95 % Wilson intervals";
  std::ostringstream data, body;
  for (const runner::ModelStanding& m : standings) {
    data << GnuplotQuoted(Abbreviated(m.model, 40)) << " " << DataNumber(100.0 * m.all.success_rate) << " "
         << DataNumber(100.0 * m.all.success_ci.low) << " " << DataNumber(100.0 * m.all.success_ci.high) << "\n";
  }
  body << kAxes << "set style data histogram\nset style histogram errorbars gap 1 lw 1.2\nset yrange [0:105]\n"
       << "set ylabel 'success rate (%)'\nset key off\nset xtics rotate by -25 left font ',9'\nset bmargin 6\n"
       << "plot 'leaderboard.dat' using 2:3:4:xtic(1) " << Colour(0) << " " << Fill(0) << " notitle\n";
  plot.body = body.str();
  plot.data.push_back({"leaderboard.dat", data.str()});
  return plot;
}

// ------------------------------------------------------------------ the page's sections

std::string Table1Cell(const runner::TableCell& cell, bool steps) {
  if (cell.n == 0) return "—";
  if (steps) return Fixed(cell.mean_steps, 2) + " [" + Fixed(cell.steps_ci.low, 2) + ", " + Fixed(cell.steps_ci.high, 2) + "]";
  return Percent(cell.success_rate) + " [" + Percent(cell.success_ci.low) + ", " + Percent(cell.success_ci.high) + "]";
}

void WriteTable1(PageWriter& page, const ResultSet& set, bool several_sets) {
  const runner::Table1 table = runner::BuildTable1(set.results.trials, set.results.context);
  page.Heading(2, several_sets ? "Table 1: " + set.name : "Table 1", several_sets ? "" : "table1");
  for (const std::string& line : runner::Table1ContextLines(table)) page.Paragraph(line);
  if (table.rows.empty()) {
    page.Paragraph("No trials.");
    return;
  }
  const bool variants = std::any_of(table.rows.begin(), table.rows.end(), [](const runner::Table1Row& r) { return !r.variant.empty(); });
  for (const bool steps : {false, true}) {
    TableData data;
    data.id = several_sets ? "" : steps ? "table1-steps" : "table1-success";
    data.headers = {steps ? "Mean steps" : "Success rate (%)"};
    data.numeric = {false};
    for (const std::string& category : table.categories) {
      data.headers.insert(data.headers.end(), {runner::CategoryTitle(category) + " [95 %]", "paper"});
      data.numeric.insert(data.numeric.end(), {true, true});
      if (!steps) data.headers.push_back("n"), data.numeric.push_back(true);
    }
    for (const runner::Table1Row& row : table.rows) {
      std::vector<std::string> cells = {(variants ? (row.variant.empty() ? "(none)" : row.variant) + ": " : "") + runner::ModeTitle(row.mode)};
      for (std::size_t k = 0; k < table.categories.size(); ++k) {
        const runner::TableCell& cell = row.cells.at(k);
        const auto paper = runner::PaperTable1(row.mode, table.categories[k]);
        cells.push_back(Table1Cell(cell, steps));
        cells.push_back(!paper ? "—" : steps ? Fixed(paper->mean_steps, 2) : Fixed(paper->success_percent, 0));
        if (!steps) cells.push_back(std::to_string(cell.n));
      }
      data.rows.push_back(std::move(cells));
    }
    page.Table(data);
  }
  page.Paragraph(std::string(runner::kTable1IntervalNote) + " \"paper\" columns hold the KECRA paper's Table 1.");
}

void WriteRuns(PageWriter& page, const std::vector<ResultSet>& sets) {
  page.Heading(2, "Runs", "runs");
  TableData data;
  data.id = "runs";
  data.headers = {"Database", "Run", "Suite", "Shard", "Status", "Started (UTC)", "Ended (UTC)", "Revision", "Build", "Host", "Trials"};
  data.numeric = {false, true, false, false, false, false, false, false, false, false, true};
  for (const ResultSet& set : sets) {
    for (const runner::RunRecord& run : set.runs) {
      const auto written = std::count_if(set.rows.begin(), set.rows.end(), [&](const TrialRow& r) { return r.run_id == run.run_id; });
      data.rows.push_back({set.name, std::to_string(run.run_id), run.suite_name, run.shard, run.status, run.started_at,
                           run.ended_at.empty() ? "—" : run.ended_at, run.context.revision, run.context.build, run.context.host,
                           std::to_string(written)});
    }
    if (set.runs.empty()) data.rows.push_back({set.name, "—", "—", "—", "no run", "—", "—", "—", "—", "—", std::to_string(set.rows.size())});
  }
  page.Table(data);
}

void WritePerceptionTable(PageWriter& page, const std::vector<ResultSet>& sets, const std::vector<std::string>& categories) {
  TableData data;
  data.id = "perception";
  data.headers = {"Category", "Starting scenes", "Objects found (TP)", "Spurious (FP)", "Missed (FN)", "Mean error (mm)", "Worst error (mm)"};
  data.numeric = {false, true, true, true, true, true, true};
  for (const std::string& category : categories) {
    std::set<std::string> seen;
    int scenes = 0, tp = 0, fp = 0, fn = 0;
    double error_sum = 0.0, worst = 0.0;
    for (const ResultSet& set : sets) {
      for (const TrialRow& row : set.rows) {
        if (row.category != category || !seen.insert(set.name + "|" + row.label).second) continue;
        ++scenes;
        tp += row.perception_tp, fp += row.perception_fp, fn += row.perception_fn;
        error_sum += row.perception_mean_error_m * row.perception_tp;
        worst = std::max(worst, row.perception_max_error_m);
      }
    }
    data.rows.push_back({runner::CategoryTitle(category), std::to_string(scenes), std::to_string(tp), std::to_string(fp), std::to_string(fn),
                         tp ? Fixed(1000.0 * error_sum / tp, 1) : "—", tp ? Fixed(1000.0 * worst, 1) : "—"});
  }
  page.Table(data);
}

// ------------------------------------------------------------------ trials in full

std::string Speaker(const std::string& speaker) {
  if (speaker == "operator") return "Operator";
  if (speaker == "assistant") return "Assistant";
  if (speaker == "world") return "Execution";
  return speaker;
}

std::string TrialAnchor(const std::string& set, const std::string& stream, int index) {
  std::string anchor = "trial-" + set + "-" + stream + "-" + std::to_string(index);
  for (char& ch : anchor) {
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '-')) ch = '_';
  }
  return anchor;
}

// The checkpoint images a trial's run kept beside its video (docs/results.md: the folder named
// like the video without ".mp4"), in checkpoint order: task rounds, then pose rounds.
std::vector<fs::path> CheckpointImages(const fs::path& video) {
  std::vector<fs::path> images;
  fs::path folder = video;
  folder.replace_extension();
  std::error_code error;
  if (!fs::is_directory(folder, error)) return images;
  for (const auto& entry : fs::directory_iterator(folder, error)) {
    if (entry.path().extension() == ".png") images.push_back(entry.path());
  }
  runner::SortCheckpointImages(images);
  return images;
}

class TrialWriter {
 public:
  TrialWriter(PageWriter& page, const ReportOptions& options, ReportSummary& summary)
      : page_(page), summary_(summary), media_dir_(MediaDirOf(options.out)) {}

  void Write(const ResultSet& set, const runner::StoredTrial& stored, bool several_sets) {
    const harness::TrialResult& r = stored.result;
    page_.BeginTrial((several_sets ? set.name + ": " : "") + r.label + " — " + r.mode + " — " + harness::TrialStatusName(r.status) + ", " +
                         std::to_string(r.steps) + " steps",
                     TrialAnchor(set.name, stored.stream_key, r.trial_index), false);
    TableData facts;
    facts.headers = {"Field", "Value"};
    facts.rows = {{"Instruction", r.instruction},
                  {"Scenario", r.scenario + " (" + r.category + "), instruction variant " + std::to_string(r.variant) +
                                   ", layout seed " + std::to_string(r.layout_seed)},
                  {"Mode, model", r.mode + ", " + r.model},
                  {"Operator", r.operator_description},
                  {"Status", std::string(harness::TrialStatusName(r.status)) + (r.episode_status.empty() ? "" : " (episode: " + r.episode_status + ")")},
                  {"Why", r.detail},
                  {"Steps, Pose Fix calls, LLM calls", std::to_string(r.steps) + ", " + std::to_string(r.fixes) + ", " + std::to_string(r.llm_calls)},
                  {"Tokens (prompt + completion)", std::to_string(r.prompt_tokens) + " + " + std::to_string(r.completion_tokens)},
                  {"Time", Fixed(r.timings.total_s, 1) + " s wall, " + Fixed(r.timings.sim_s, 1) + " s simulated"}};
    if (r.against_convention) facts.rows.push_back({"Note", "the family reads a word against the system prompt's convention"});
    page_.Table(facts);

    if (!r.verdicts.empty()) {
      page_.Heading(4, "The goal's verdicts");
      TableData verdicts;
      verdicts.headers = {"Predicate", "Holds", "Measured"};
      for (const harness::GoalVerdict& v : r.verdicts) verdicts.rows.push_back({v.predicate, v.holds ? "yes" : "NO", v.reason});
      page_.Table(verdicts);
    }
    if (!r.dialogue.empty()) {
      page_.Heading(4, "The dialogue as the operator saw it");
      std::string text;
      for (const harness::DialogueTurn& turn : r.dialogue) text += Speaker(turn.speaker) + ": " + turn.text + "\n";
      page_.Preformatted(text);
    }
    if (r.episode) WriteEpisode(*r.episode);
    WriteMedia(set, stored);
    page_.EndTrial();
    ++summary_.trials_shown;
  }

 private:
  void WriteEpisode(const agent::AgentState& e) {
    if (!e.task_lists.empty() || !e.tasks.empty()) {
      page_.Heading(4, "Sub-tasks: proposed and corrected");
      std::string text;
      for (std::size_t i = 0; i < e.task_lists.size(); ++i) {
        text += "Proposed list " + std::to_string(i + 1) + ":\n" + vocab::DescribeTaskList(e.task_lists[i]) + "\n";
        if (i < e.task_feedback.size()) text += "  Operator's correction: " + e.task_feedback[i] + "\n";
      }
      text += "Final list:\n" + vocab::DescribeTaskList(e.tasks) + "\n";
      page_.Preformatted(text);
    }
    if (!e.executions.empty() || !e.poses.empty()) {
      page_.Heading(4, "Poses: executed, with what happened");
      std::string text;
      for (std::size_t j = 0; j < e.executions.size(); ++j) {
        const agent::ExecutionRecord& x = e.executions[j];
        text += "Execution " + std::to_string(j + 1) + " (" + std::to_string(x.poses.size()) + " poses):\n" + vocab::FormatPoseList(x.poses) +
                "\n" + x.report.Summary() + "\n";
        if (j < e.pose_feedback.size()) text += "  Operator's correction: " + e.pose_feedback[j] + "\n";
        text += "\n";
      }
      if (e.executions.empty()) text += "Latest valid pose list (not executed):\n" + vocab::FormatPoseList(e.poses) + "\n";
      page_.Preformatted(text);
    }
    if (!e.pose_fix_events.empty() || !e.validation_errors.empty()) {
      page_.Heading(4, "Validation problems and Pose Fix rounds");
      std::string text;
      for (const agent::PoseFixEvent& fix : e.pose_fix_events) {
        text += "Pose Fix in pose round " + std::to_string(fix.pose_round) + ":\n";
        for (const std::string& problem : fix.problems) text += "  - " + problem + "\n";
      }
      if (e.pose_fix_events.empty()) {
        for (const std::string& problem : e.validation_errors) text += "- " + problem + "\n";
      }
      page_.Preformatted(text);
    }
    if (!e.retrievals.empty()) {
      page_.Heading(4, "Retrieved from memory");
      TableData table;
      table.headers = {"Point", "Query", "Hits", "Best similarity"};
      table.numeric = {false, false, true, true};
      for (const agent::RetrievalRecord& q : e.retrievals) {
        double best = -1.0;
        for (const agent::RetrievalHit& hit : q.hits) best = std::max(best, hit.similarity);
        table.rows.push_back({std::string(NameOf(agent::kRetrievalPointNames, q.point)), q.query, std::to_string(q.hits.size()),
                              q.hits.empty() ? "—" : Fixed(best, 3)});
      }
      page_.Table(table);
    }
  }

  void WriteMedia(const ResultSet& set, const runner::StoredTrial& stored) {
    if (stored.video.empty()) {
      page_.Paragraph("No video or checkpoint images: the run kept none for this trial (kecra run --video failures or all keeps them).");
      return;
    }
    const fs::path source = fs::path(stored.video).is_absolute() ? fs::path(stored.video) : set.path.parent_path() / stored.video;
    const std::vector<fs::path> images = CheckpointImages(source);
    if (!images.empty()) {
      page_.Heading(4, "Checkpoint images (the scene the operator saw at each review)");
      for (const fs::path& image : images) {
        if (page_.Image(image.stem().string(), image)) {
          ++summary_.images;
        } else {
          Warn("the checkpoint image " + image.string() + " could not be read");
        }
      }
    }
    std::error_code error;
    if (!fs::is_regular_file(source, error)) {
      const std::string message = "the video " + source.string() + " of " + stored.result.label + " (" + stored.result.mode + ") is missing";
      Warn(message);
      page_.Paragraph("Video: " + message + ".");
      return;
    }
    const std::string name = set.name + "_" + source.filename().string();
    fs::create_directories(media_dir_);
    fs::copy_file(source, media_dir_ / name, fs::copy_options::overwrite_existing, error);
    if (error) {
      Warn("the video " + source.string() + " could not be copied into " + media_dir_.string() + ": " + error.message());
      return;
    }
    ++summary_.videos;
    page_.Video(stored.result.label + " (" + stored.result.mode + "): " + harness::TrialStatusName(stored.result.status),
                media_dir_.filename().string() + "/" + name);
  }

  void Warn(const std::string& warning) { summary_.warnings.push_back(warning); }

  PageWriter& page_;
  ReportSummary& summary_;
  fs::path media_dir_;
};

// The trials to show in full: the first failures of each cell (up to the limit), then the trials asked for.
std::vector<std::pair<std::size_t, const TrialRow*>> ChooseTrials(const std::vector<ResultSet>& sets, const ReportOptions& options,
                                                                   std::vector<std::string>& warnings) {
  std::vector<std::pair<std::size_t, const TrialRow*>> chosen;
  std::set<const TrialRow*> taken;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    std::map<std::tuple<std::string, std::string, std::string>, int> shown;
    for (const TrialRow& row : sets[i].rows) {
      if (row.status == "success") continue;
      int& count = shown[{row.suite_variant, row.mode, row.category}];
      if (count >= options.failures_per_cell) continue;
      ++count;
      chosen.emplace_back(i, &row);
      taken.insert(&row);
    }
  }
  for (const std::string& label : options.trials) {
    bool found = false;
    for (std::size_t i = 0; i < sets.size(); ++i) {
      for (const TrialRow& row : sets[i].rows) {
        if (row.label != label) continue;
        found = true;
        if (taken.insert(&row).second) chosen.emplace_back(i, &row);
      }
    }
    if (!found) warnings.push_back("no trial is labelled '" + Abbreviated(label) + "' (--trial): kecra trials lists the labels");
  }
  return chosen;
}

// A unique name for each set: its file name, or the file name with its folder where two match.
void NameSets(std::vector<ResultSet>& sets) {
  std::map<std::string, int> count;
  for (const ResultSet& set : sets) count[set.path.filename().string()]++;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const std::string file = sets[i].path.filename().string();
    sets[i].name = count[file] > 1 ? file + "#" + std::to_string(i + 1) : file;
    sets[i].results.name = sets[i].name;
  }
}

void Draw(PageWriter& page, Gnuplot& gnuplot, const PlotSpec& plot, ReportSummary& summary) {
  if (plot.body.empty()) return;
  try {
    page.Plot(plot, gnuplot.Draw(plot, page.plot_format()));
    ++summary.plots;
  } catch (const Error& e) {
    summary.warnings.push_back(e.what());
    page.Paragraph("Plot not drawn: " + std::string(e.what()));
  }
}

}  // namespace

fs::path MediaDirOf(const fs::path& page) {
  fs::path dir = page;
  dir.replace_extension();
  dir += "_media";
  return dir;
}

ReportSummary WriteReport(const ReportOptions& options) {
  if (options.databases.empty()) throw InputError("report: no results database given");
  if (options.failures_per_cell < 0 || options.failures_per_cell > kMaxFailuresPerCell) {
    throw InputError("report: --failures " + std::to_string(options.failures_per_cell) + " is out of range; expected 0.." +
                     std::to_string(kMaxFailuresPerCell));
  }
  if (options.out.empty() || options.out.filename().empty()) throw InputError("report: --out needs a file name");
  std::error_code error;
  if (fs::is_directory(options.out, error)) throw InputError("report: --out '" + options.out.string() + "' is a folder; give a file name");
  if (!options.out.parent_path().empty() && !fs::is_directory(options.out.parent_path(), error)) {
    throw InputError("report: the folder of --out '" + options.out.string() + "' does not exist");
  }

  ReportSummary summary;
  summary.page = options.out;
  std::vector<ResultSet> sets;
  std::vector<std::string> refused;
  for (const fs::path& path : options.databases) {
    if (!fs::is_regular_file(path, error)) {
      refused.push_back("the results database '" + path.string() + "' does not exist");
      continue;
    }
    try {
      ResultSet set;
      set.path = path;
      set.db = runner::ResultsDb::Open(path, sqlite::Access::kReadOnly);
      set.runs = set.db->Runs();
      set.rows = set.db->Rows();
      set.results.context = set.db->Context();
      set.results.trials = set.db->Summaries();
      sets.push_back(std::move(set));
    } catch (const Error& e) {
      refused.push_back(e.what());
    }
  }
  if (sets.empty()) throw InputError("report: no results database could be read: " + Join(refused, "; "));
  summary.warnings = refused;
  NameSets(sets);
  for (const ResultSet& set : sets) {
    summary.trials += static_cast<int>(set.rows.size());
    if (set.rows.empty()) {
      summary.warnings.push_back(set.path.string() + " holds no trials" +
                                 (set.runs.empty() ? "" : " (its run is " + set.runs.back().status + ")"));
    }
    for (const runner::RunRecord& run : set.runs) {
      if (run.status != "finished") {
        summary.warnings.push_back(set.name + ": run " + std::to_string(run.run_id) + " is " + run.status +
                                   (run.status == "interrupted" ? " (kecra run ... --resume continues it)" : ""));
      }
    }
  }
  summary.sets = static_cast<int>(sets.size());

  const fs::path media_dir = MediaDirOf(options.out);
  fs::remove_all(media_dir, error);  // a page's media are its own: no leftovers of an older page
  const auto make_writer = [&] {
    return options.format == ReportFormat::kHtml ? MakeHtmlWriter() : MakeMarkdownWriter(media_dir, media_dir.filename().string());
  };
  const Collected collected = Collect(sets);
  std::vector<std::string> suites;
  for (const ResultSet& set : sets) {
    if (!set.results.context.suite.empty() && std::find(suites.begin(), suites.end(), set.results.context.suite) == suites.end()) {
      suites.push_back(set.results.context.suite);
    }
  }
  const std::string title = "kecra report: " + (suites.empty() ? std::string("results") : Join(suites, ", "));

  // The content is written first; the head, with every warning found while drawing and copying, goes above it.
  std::unique_ptr<PageWriter> content_writer = make_writer();
  PageWriter& content = *content_writer;
  WriteRuns(content, sets);
  for (const ResultSet& set : sets) WriteTable1(content, set, sets.size() > 1);

  std::vector<runner::NamedResults> named;
  for (const ResultSet& set : sets) named.push_back(set.results);
  const std::vector<runner::ModelStanding> standings = runner::RankModels(named);

  Gnuplot gnuplot(options.gnuplot, options.plot_timeout_s);
  if (!gnuplot.unavailable().empty()) summary.warnings.push_back("no plots: " + gnuplot.unavailable());
  const bool plots = gnuplot.unavailable().empty() && summary.trials > 0;
  if (!standings.empty()) {
    content.Heading(2, "Leaderboard of models", "leaderboard");
    TableData table;
    table.headers = {"Rank", "Model", "Success % [95 %]", "Mean steps [95 %]", "n", "Databases"};
    table.numeric = {true, false, true, true, true, false};
    for (std::size_t i = 0; i < standings.size(); ++i) {
      table.rows.push_back({std::to_string(i + 1), standings[i].model, Table1Cell(standings[i].all, false), Table1Cell(standings[i].all, true),
                            std::to_string(standings[i].all.n), Join(standings[i].sets, ", ")});
    }
    content.Table(table);
    if (plots) Draw(content, gnuplot, LeaderboardPlot(standings), summary);
  }
  if (plots) {
    content.Heading(2, "Plots", "plots");
    Draw(content, gnuplot, SuccessPlot(collected), summary);
    Draw(content, gnuplot, BoxPlot("steps", "Steps per trial by category and mode (box: quartiles, whiskers: 1.5 IQR, points: outliers)",
                                   "steps per trial", collected, StepsOf),
         summary);
    content.Heading(3, "What memory learns: steps over each stream");
    content.Paragraph("Trials run in index order within a stream; in the full mode each trial's episode is remembered before the next one "
                      "starts, so a falling running mean against no-kg is what the knowledge graph adds.");
    for (const std::string& category : collected.categories) Draw(content, gnuplot, TrendPlot(collected, category), summary);
    content.Heading(3, "The language model's work");
    Draw(content, gnuplot, BoxPlot("llm_calls", "LLM calls per trial by category and mode", "LLM calls per trial", collected, LlmCallsOf),
         summary);
    Draw(content, gnuplot,
         BoxPlot("tokens", "Tokens per trial (prompt + completion) by category and mode", "tokens per trial (thousands)", collected,
                 KiloTokensOf),
         summary);
  }
  content.Heading(2, "Perception against ground truth", "perception-section");
  content.Paragraph("Each starting scene once (every mode's trial of a label starts from the same layout); errors are the distances of the "
                    "detected objects' estimated centres from the true ones.");
  WritePerceptionTable(content, sets, collected.categories);
  if (plots) Draw(content, gnuplot, PerceptionPlot(sets, collected.categories), summary);

  content.Heading(2, "Failures", "failures");
  {
    std::map<std::string, int> by_status;
    for (const ResultSet& set : sets) {
      for (const TrialRow& row : set.rows) by_status[row.status]++;
    }
    TableData table;
    table.id = "statuses";
    table.headers = {"Status", "Trials"};
    table.numeric = {false, true};
    for (const auto& [status, name] : harness::kTrialStatusNames) {
      if (by_status.count(name)) table.rows.push_back({name, std::to_string(by_status[name])});
    }
    content.Table(table);
    if (plots) Draw(content, gnuplot, FailurePlot(collected), summary);
  }

  const auto chosen = ChooseTrials(sets, options, summary.warnings);
  content.Heading(2, "Trials in full", "trials");
  content.Paragraph(chosen.empty() ? "No failed trials, and none asked for (--trial LABEL)."
                                   : "The first " + std::to_string(options.failures_per_cell) +
                                         " failed trials of each cell (--failures N), then the trials asked for (--trial LABEL): " +
                                         std::to_string(chosen.size()) + " in all.");
  TrialWriter trials(content, options, summary);
  for (const auto& [set_index, row] : chosen) {
    const ResultSet& set = sets[set_index];
    runner::TrialFilter filter;
    filter.stream_key = row->stream_key;
    filter.trial_index = row->trial_index;
    try {
      const std::vector<runner::StoredTrial> stored = set.db->Trials(filter);
      if (!stored.empty()) trials.Write(set, stored.front(), sets.size() > 1);
    } catch (const Error& e) {
      summary.warnings.push_back(e.what());
      content.Paragraph("Trial not shown: " + std::string(e.what()));
    }
  }

  std::unique_ptr<PageWriter> head = make_writer();
  head->Heading(1, title);
  head->Paragraph("Made by kecra " + std::string(build_info::kVersion) + " (" + build_info::kGitRevision + ") at " + runner::UtcNow() + " from " +
                  std::to_string(sets.size()) + (sets.size() == 1 ? " results database, " : " results databases, ") +
                  std::to_string(summary.trials) + " trials.");
  head->Warnings(summary.warnings);
  const std::string text = head->Page(title, head->Fragment() + content.Fragment());
  const fs::path partial = fs::path(options.out.string() + ".partial");
  {
    std::ofstream file(partial, std::ios::binary);
    if (!file || !(file << text) || !file.flush()) throw Error("report: cannot write " + partial.string());
  }
  fs::rename(partial, options.out);
  if (fs::is_directory(media_dir, error)) summary.media_dir = media_dir;
  return summary;
}

}  // namespace kecra::report
