// Table 1 and comparisons of results (see table.hpp).
//
// Layout of the outputs:
// - FormatTable1, Markdown: heading, context as a bullet list, a note on the intervals, then two tables (success
//   rate, mean steps) with one row per (variant, mode) and, per category, a measured column and a paper column.
// - FormatTable1, CSV: one header line, one row per (variant, mode, category) cell, cells with n = 0 included
//   (their rates and steps left empty); the context repeated in every row.
// - FormatTable1, LaTeX: the context as % comment lines, then a booktabs tabular shaped like the paper's Table 1
//   ("value [low, high] (paper)" per cell; n per cell in the comment lines).
// - FormatComparison, Markdown: a table of the result sets, then per compared set a table of the cells both sets
//   hold and a list of the cells only one holds, then the leaderboard (when there is more than one model).
// - FormatComparison, CSV: one header line and one row per cell of every (baseline, compared set) pair, cells held
//   by one set only included (column "in" says which); when there is more than one model, a blank line and then the
//   leaderboard as a second block with its own header line.
// - FormatComparison, LaTeX: % comment lines, one tabular per compared set, then a leaderboard tabular.
// Lines end in "\n" (not RFC 4180's CRLF); CSV fields are quoted as RFC 4180 says where they need it.
#include "kecra/runner/table.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <locale>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace kecra::runner {
namespace {

const std::vector<std::string> kPaperCategories = {"single_arm", "cross_arm", "long_horizon"};
const std::vector<std::string> kPaperModes = {"kecra", "no-kg", "prompt-only"};
constexpr const char* kReferencePlannerPrefix = "reference planner";
constexpr const char* kReferencePlannerNote =
    "the offline reference planner, not a language model; its numbers are not an LLM's";
constexpr const char* kDash = "—";  // Markdown: no number

// ---------------------------------------------------------------------------------------------------------------
// Statistics

// The continued fraction of the regularized incomplete beta function (modified Lentz), valid and fast for
// x < (a + 1) / (a + b + 2).
double IncompleteBetaFraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  constexpr double kEpsilon = 1e-15;
  const auto guard = [](double v) { return std::fabs(v) < kTiny ? kTiny : v; };
  double c = 1.0;
  double d = 1.0 / guard(1.0 - (a + b) * x / (a + 1.0));
  double h = d;
  for (int m = 1; m <= 100000; ++m) {
    const double m2 = 2.0 * m;
    const double even = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    d = 1.0 / guard(1.0 + even * d);
    c = guard(1.0 + even / c);
    h *= d * c;
    const double odd = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    d = 1.0 / guard(1.0 + odd * d);
    c = guard(1.0 + odd / c);
    const double step = d * c;
    h *= step;
    if (std::fabs(step - 1.0) < kEpsilon) break;
  }
  return h;
}

// The regularized incomplete beta function I_x(a, b).
double RegularizedIncompleteBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double log_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(log_front);
  if (x < (a + 1.0) / (a + b + 2.0)) return front * IncompleteBetaFraction(a, b, x) / a;
  return 1.0 - front * IncompleteBetaFraction(b, a, 1.0 - x) / b;
}

// P(T > t) for Student's t with `df` (real, > 0) degrees of freedom and t >= 0.
double StudentTUpperTail(double t, double df) {
  return 0.5 * RegularizedIncompleteBeta(df / 2.0, 0.5, df / (df + t * t));
}

// The two-sided 95 % critical value of Student's t, i.e. its 0.975 quantile, for real df > 0: the root of the
// upper tail found by bisection (accurate to far better than 1e-6).
double StudentT975(double df) {
  constexpr double kTail = 0.025;
  double low = 0.0;
  double high = 16.0;
  while (StudentTUpperTail(high, df) > kTail) high *= 2.0;  // df < 1 has heavy tails
  for (int i = 0; i < 200 && high - low > 1e-12 * high; ++i) {
    const double middle = 0.5 * (low + high);
    (StudentTUpperTail(middle, df) > kTail ? low : high) = middle;
  }
  return 0.5 * (low + high);
}

double Mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (const double v : values) sum += v;
  return values.empty() ? 0.0 : sum / static_cast<double>(values.size());
}

// The sample variance (n - 1 in the denominator); 0 for fewer than two values.
double SampleVariance(const std::vector<double>& values) {
  if (values.size() < 2) return 0.0;
  const double mean = Mean(values);
  double sum = 0.0;
  for (const double v : values) sum += (v - mean) * (v - mean);
  return sum / static_cast<double>(values.size() - 1);
}

// Newcombe's hybrid score interval (his method 10) of p1 - p2 from the Wilson intervals of p1 and p2.
Interval NewcombeDifference(double p1, const Interval& ci1, double p2, const Interval& ci2) {
  const double difference = p1 - p2;
  const double below = std::sqrt((p1 - ci1.low) * (p1 - ci1.low) + (ci2.high - p2) * (ci2.high - p2));
  const double above = std::sqrt((ci1.high - p1) * (ci1.high - p1) + (p2 - ci2.low) * (p2 - ci2.low));
  return {difference - below, difference + above};
}

struct WelchResult {
  double difference = 0.0;
  Interval ci;
  double df = 0.0;  // Welch–Satterthwaite; 0 where both variances are 0
};

// Welch's 95 % t interval of mean(a) - mean(b). A set of one value counts as having variance 0 (as in
// MeanInterval); both variances 0 give [difference, difference].
WelchResult WelchDifference(const std::vector<double>& a, const std::vector<double>& b) {
  WelchResult result;
  result.difference = Mean(a) - Mean(b);
  const double term_a = SampleVariance(a) / static_cast<double>(a.size());
  const double term_b = SampleVariance(b) / static_cast<double>(b.size());
  const double variance = term_a + term_b;
  if (variance <= 0.0) {
    result.ci = {result.difference, result.difference};
    return result;
  }
  double denominator = 0.0;
  if (a.size() > 1) denominator += term_a * term_a / static_cast<double>(a.size() - 1);
  if (b.size() > 1) denominator += term_b * term_b / static_cast<double>(b.size() - 1);
  result.df = variance * variance / denominator;
  const double half = StudentT975(result.df) * std::sqrt(variance);
  result.ci = {result.difference - half, result.difference + half};
  return result;
}

// ---------------------------------------------------------------------------------------------------------------
// Grouping

using CellKey = std::tuple<std::string, std::string, std::string>;  // variant, mode, category

struct CellTrials {
  int successes = 0;
  std::vector<double> steps;  // one per trial
};

// Trials grouped by cell, with the order of Table 1's rows and columns.
struct GroupedTrials {
  std::vector<std::string> categories;                    // Table1::categories order
  std::vector<std::pair<std::string, std::string>> rows;  // (variant, mode) in Table1::rows order
  std::map<CellKey, CellTrials> cells;                    // only cells with trials
};

// `names` with the entries of `known` first (in that order), then the others sorted.
std::vector<std::string> KnownFirst(std::vector<std::string> names, const std::vector<std::string>& known) {
  const auto rank = [&known](const std::string& name) {
    return static_cast<std::size_t>(std::find(known.begin(), known.end(), name) - known.begin());
  };
  std::sort(names.begin(), names.end(), [&rank](const std::string& a, const std::string& b) {
    return std::make_pair(rank(a), a) < std::make_pair(rank(b), b);
  });
  return names;
}

// Groups trials by (variant, mode, category); rows: variants as first seen, each with its modes in paper order.
GroupedTrials GroupTrials(const std::vector<TrialSummary>& trials) {
  GroupedTrials grouped;
  std::vector<std::string> variants;  // first seen first
  std::map<std::string, std::set<std::string>> modes_of_variant;
  std::set<std::string> categories;
  for (const TrialSummary& trial : trials) {
    if (std::find(variants.begin(), variants.end(), trial.variant) == variants.end()) variants.push_back(trial.variant);
    modes_of_variant[trial.variant].insert(trial.mode);
    categories.insert(trial.category);
    CellTrials& cell = grouped.cells[{trial.variant, trial.mode, trial.category}];
    if (trial.status == "success") ++cell.successes;
    cell.steps.push_back(trial.steps);
  }
  grouped.categories = KnownFirst({categories.begin(), categories.end()}, kPaperCategories);
  for (const std::string& variant : variants) {
    const std::set<std::string>& modes = modes_of_variant[variant];
    for (const std::string& mode : KnownFirst({modes.begin(), modes.end()}, kPaperModes)) {
      grouped.rows.emplace_back(variant, mode);
    }
  }
  return grouped;
}

// A cell's counts, rate, mean steps and intervals; no trials give n = 0, rate 0, [0, 1] and steps 0, [0, 0].
TableCell SummarizeCell(const CellTrials& trials) {
  TableCell cell;
  cell.n = static_cast<int>(trials.steps.size());
  cell.successes = trials.successes;
  cell.success_rate = cell.n > 0 ? static_cast<double>(cell.successes) / cell.n : 0.0;
  cell.success_ci = WilsonInterval(cell.successes, cell.n);
  cell.mean_steps = Mean(trials.steps);
  cell.steps_ci = MeanInterval(trials.steps);
  return cell;
}

std::vector<std::string> DistinctModels(const std::vector<TrialSummary>& trials) {
  std::set<std::string> models;
  for (const TrialSummary& trial : trials) models.insert(trial.model);
  return {models.begin(), models.end()};
}

bool AllReferencePlanner(const std::vector<std::string>& models) {
  return !models.empty() && std::all_of(models.begin(), models.end(), [](const std::string& model) {
    return model.rfind(kReferencePlannerPrefix, 0) == 0;
  });
}

// ---------------------------------------------------------------------------------------------------------------
// Text

// `value` with `decimals` fixed decimals, '.' as the decimal point whatever the global locale; no "-0.0".
std::string Fixed(double value, int decimals) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << std::fixed << std::setprecision(decimals) << value;
  std::string text = out.str();
  if (text.size() > 1 && text[0] == '-' && text.find_first_not_of("0.", 1) == std::string::npos) text.erase(0, 1);
  return text;
}

// Fixed() with a '+' in front of positive numbers (differences).
std::string SignedFixed(double value, int decimals) {
  const std::string text = Fixed(value, decimals);
  return text.find_first_not_of("-0.") != std::string::npos && text[0] != '-' ? "+" + text : text;
}

std::string Percent(double fraction) { return Fixed(100.0 * fraction, 1); }
std::string Steps(double steps) { return Fixed(steps, 2); }

// "[low, high]" with `format` applied to both ends.
template <typename Format>
std::string Bracket(const Interval& interval, Format format) {
  return "[" + format(interval.low) + ", " + format(interval.high) + "]";
}

std::string Join(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i > 0 ? separator : "") + items[i];
  return out;
}

// `text` on one line: line breaks and tabs become spaces (for comment lines and table cells).
std::string OneLine(std::string text) {
  for (char& c : text) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  }
  return text;
}

// A Markdown table cell: one line, '|' escaped.
std::string MarkdownCell(const std::string& text) {
  std::string out;
  for (const char c : OneLine(text)) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

// A CSV field, quoted (with inner quotes doubled) where it holds a comma, a quote or a line break.
std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string CsvLine(const std::vector<std::string>& fields) {
  std::vector<std::string> quoted;
  for (const std::string& field : fields) quoted.push_back(CsvField(field));
  return Join(quoted, ",") + "\n";
}

// `text` with LaTeX's special characters escaped, on one line.
std::string LatexEscape(const std::string& text) {
  std::string out;
  for (const char c : OneLine(text)) {
    switch (c) {
      case '&':
      case '%':
      case '$':
      case '#':
      case '_':
      case '{':
      case '}':
        out += '\\';
        out += c;
        break;
      case '~': out += "\\textasciitilde{}"; break;
      case '^': out += "\\textasciicircum{}"; break;
      case '\\': out += "\\textbackslash{}"; break;
      default: out += c;
    }
  }
  return out;
}

// A number for LaTeX text: a leading '-' becomes a math minus.
std::string LatexNumber(const std::string& number) {
  return !number.empty() && number[0] == '-' ? "$-$" + number.substr(1) : number;
}

// The mode as the paper names it (Markdown / CSV-free text); `latex` picks an ASCII en dash.
std::string ModeLabel(const std::string& mode, bool latex = false) {
  if (mode == "kecra") return "KECRA (full)";
  if (mode == "no-kg") return latex ? "KECRA -- w/o KG" : "KECRA – w/o KG";
  if (mode == "prompt-only") return "Prompt-only baseline";
  return mode.empty() ? "(none)" : (latex ? LatexEscape(mode) : mode);
}

std::string CategoryLabel(const std::string& category) {
  if (category == "single_arm") return "Single-arm";
  if (category == "cross_arm") return "Cross-arm";
  if (category == "long_horizon") return "Long-horizon";
  return category.empty() ? "(none)" : category;
}

// The paper's short column names in LaTeX (Single, Cross, Long), other categories escaped.
std::string LatexCategoryLabel(const std::string& category) {
  if (category == "single_arm") return "Single";
  if (category == "cross_arm") return "Cross";
  if (category == "long_horizon") return "Long";
  return category.empty() ? "(none)" : LatexEscape(category);
}

std::string VariantLabel(const std::string& variant) { return variant.empty() ? "(none)" : variant; }

// Whether any (variant, mode) row has a variant (then tables get a variant column).
bool AnyVariant(const std::vector<std::pair<std::string, std::string>>& rows) {
  return std::any_of(rows.begin(), rows.end(), [](const auto& row) { return !row.first.empty(); });
}

// "Model: x" / "Models: x, y" with the reference planner note where it applies; "Model: none (no trials)".
std::string ModelsText(const std::vector<std::string>& models, bool reference_planner) {
  if (models.empty()) return "Model: none (no trials)";
  std::string text = (models.size() == 1 ? "Model: " : "Models: ") + OneLine(Join(models, ", "));
  if (reference_planner) text += std::string(": ") + kReferencePlannerNote;
  return text;
}

// "table1 (seed 7)", "table1", "seed 7" or "".
std::string SuiteText(const TableContext& context) {
  if (context.suite.empty()) return context.seed.empty() ? "" : "seed " + context.seed;
  return context.seed.empty() ? context.suite : context.suite + " (seed " + context.seed + ")";
}

// The context as "Name: value" lines, empty fields left out, the models last.
std::vector<std::string> ContextLines(const TableContext& context, const std::vector<std::string>& models,
                                      bool reference_planner) {
  std::vector<std::string> lines;
  const std::vector<std::pair<std::string, std::string>> fields = {{"Source", context.source},
                                                                   {"Suite", SuiteText(context)},
                                                                   {"Revision", context.revision},
                                                                   {"Host", context.host}};
  for (const auto& [name, value] : fields) {
    if (!value.empty()) lines.push_back(name + ": " + OneLine(value));
  }
  lines.push_back(ModelsText(models, reference_planner));
  return lines;
}

// A Markdown table; `numeric` right-aligns a column.
std::string MarkdownTable(const std::vector<std::string>& headers, const std::vector<bool>& numeric,
                          const std::vector<std::vector<std::string>>& rows) {
  std::string out = "|";
  for (const std::string& header : headers) out += " " + MarkdownCell(header) + " |";
  out += "\n|";
  for (const bool right : numeric) out += right ? "---:|" : "---|";
  out += "\n";
  for (const auto& row : rows) {
    out += "|";
    for (const std::string& cell : row) out += " " + MarkdownCell(cell) + " |";
    out += "\n";
  }
  return out;
}

// ---------------------------------------------------------------------------------------------------------------
// Table 1

// Row `row`'s cell of category `index`; a cell without trials where a hand-made row has fewer cells.
const TableCell& CellAt(const Table1Row& row, std::size_t index) {
  static const TableCell kNoTrials = SummarizeCell(CellTrials{});
  return index < row.cells.size() ? row.cells[index] : kNoTrials;
}

// Whether any row of `table` has a variant.
bool HasVariant(const Table1& table) {
  return std::any_of(table.rows.begin(), table.rows.end(), [](const Table1Row& row) { return !row.variant.empty(); });
}

constexpr const char* kTable1Title = "Table 1: success rate and mean steps";
const char* const kIntervalNote =
    "Intervals are 95 %: Wilson score for success rates, Student t for mean steps. Steps are averaged over all "
    "trials of a cell, failed ones with the steps they took.";

std::string Table1Markdown(const Table1& table) {
  std::string out = std::string("## ") + kTable1Title + "\n\n";
  for (const std::string& line : ContextLines(table.context, table.models, table.reference_planner)) {
    out += "- " + line + "\n";
  }
  out += std::string("\n") + kIntervalNote + " \"(paper)\" columns hold the KECRA paper's Table 1; " + kDash +
         " where the paper has no number or a cell has no trials.\n";
  if (table.rows.empty()) return out + "\nNo trials.\n";

  const bool with_variant = HasVariant(table);
  std::vector<std::string> headers;
  std::vector<bool> numeric;
  if (with_variant) {
    headers.push_back("Variant");
    numeric.push_back(false);
  }
  headers.push_back("Mode");
  numeric.push_back(false);
  for (const std::string& category : table.categories) {
    headers.push_back(CategoryLabel(category));
    headers.push_back(CategoryLabel(category) + " (paper)");
    numeric.insert(numeric.end(), {true, true});
  }

  std::vector<std::vector<std::string>> success_rows;
  std::vector<std::vector<std::string>> steps_rows;
  for (const Table1Row& row : table.rows) {
    std::vector<std::string> success;
    if (with_variant) success.push_back(VariantLabel(row.variant));
    success.push_back(ModeLabel(row.mode));
    std::vector<std::string> steps = success;
    for (std::size_t i = 0; i < table.categories.size(); ++i) {
      const TableCell& cell = CellAt(row, i);
      const std::optional<PaperCell> paper = PaperTable1(row.mode, table.categories[i]);
      if (cell.n > 0) {
        success.push_back(Percent(cell.success_rate) + " " + Bracket(cell.success_ci, Percent) +
                          " (n=" + std::to_string(cell.n) + ")");
        steps.push_back(Steps(cell.mean_steps) + " " + Bracket(cell.steps_ci, Steps));
      } else {
        success.push_back(kDash);
        steps.push_back(kDash);
      }
      success.push_back(paper ? Fixed(paper->success_percent, 1) : kDash);
      steps.push_back(paper ? Steps(paper->mean_steps) : kDash);
    }
    success_rows.push_back(std::move(success));
    steps_rows.push_back(std::move(steps));
  }
  out += "\n### Success rate (%)\n\n" + MarkdownTable(headers, numeric, success_rows);
  out += "\n### Mean steps\n\n" + MarkdownTable(headers, numeric, steps_rows);
  return out;
}

std::string Table1Csv(const Table1& table) {
  std::string out = CsvLine({"variant", "mode", "category", "n", "successes", "success_percent", "success_low_percent",
                             "success_high_percent", "mean_steps", "steps_low", "steps_high", "paper_success_percent",
                             "paper_mean_steps", "model", "suite", "seed", "revision", "host", "source"});
  const std::string models = Join(table.models, "; ");
  for (const Table1Row& row : table.rows) {
    for (std::size_t i = 0; i < table.categories.size(); ++i) {
      const TableCell& cell = CellAt(row, i);
      const std::optional<PaperCell> paper = PaperTable1(row.mode, table.categories[i]);
      const bool ran = cell.n > 0;
      out += CsvLine({row.variant, row.mode, table.categories[i], std::to_string(cell.n),
                      std::to_string(cell.successes), ran ? Percent(cell.success_rate) : "",
                      ran ? Percent(cell.success_ci.low) : "", ran ? Percent(cell.success_ci.high) : "",
                      ran ? Steps(cell.mean_steps) : "", ran ? Steps(cell.steps_ci.low) : "",
                      ran ? Steps(cell.steps_ci.high) : "", paper ? Fixed(paper->success_percent, 1) : "",
                      paper ? Steps(paper->mean_steps) : "", models, table.context.suite, table.context.seed,
                      table.context.revision, table.context.host, table.context.source});
    }
  }
  return out;
}

std::string Table1Latex(const Table1& table) {
  std::string out = std::string("% ") + kTable1Title + "\n";
  for (const std::string& line : ContextLines(table.context, table.models, table.reference_planner)) {
    out += "% " + line + "\n";
  }
  out += std::string("% ") + kIntervalNote + "\n";
  out += "% Cells: measured value [95 % interval] (the paper's value); --- where a cell has no trials.\n";
  const bool with_variant = HasVariant(table);
  for (const Table1Row& row : table.rows) {
    std::vector<std::string> counts;
    for (std::size_t i = 0; i < table.categories.size(); ++i) {
      counts.push_back(table.categories[i] + " " + std::to_string(CellAt(row, i).n));
    }
    out += "% n: " + OneLine((with_variant ? VariantLabel(row.variant) + " / " : "") + ModeLabel(row.mode)) + ": " +
           Join(counts, ", ") + "\n";
  }
  out += "% Needs \\usepackage{booktabs}.\n";

  const std::size_t label_columns = with_variant ? 2 : 1;
  const std::size_t categories = table.categories.size();
  out += "\\begin{tabular}{" + std::string(label_columns, 'l') + std::string(2 * categories, 'c') + "}\n\\toprule\n";
  if (categories > 0) {
    const std::string first_success = std::to_string(label_columns + 1);
    const std::string last_success = std::to_string(label_columns + categories);
    const std::string first_steps = std::to_string(label_columns + categories + 1);
    const std::string last_steps = std::to_string(label_columns + 2 * categories);
    const std::string span = std::to_string(categories);
    std::string blank_labels;  // the label columns' empty cells
    for (std::size_t i = 0; i < label_columns; ++i) blank_labels += i == 0 ? "&" : " &";
    out +=
        blank_labels + " \\multicolumn{" + span + "}{c}{Success (\\%)} & \\multicolumn{" + span + "}{c}{Steps} \\\\\n";
    out += "\\cmidrule(lr){" + first_success + "-" + last_success + "} \\cmidrule(lr){" + first_steps + "-" +
           last_steps + "}\n";
  }
  std::vector<std::string> header;
  if (with_variant) header.push_back("Variant");
  header.push_back("Mode");
  for (int pass = 0; pass < 2; ++pass) {
    for (const std::string& category : table.categories) header.push_back(LatexCategoryLabel(category));
  }
  out += Join(header, " & ") + " \\\\\n\\midrule\n";
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const Table1Row& row = table.rows[r];
    if (with_variant && r > 0 && table.rows[r - 1].variant != row.variant) out += "\\midrule\n";
    std::vector<std::string> fields;
    if (with_variant) fields.push_back(LatexEscape(VariantLabel(row.variant)));
    fields.push_back(ModeLabel(row.mode, true));
    std::vector<std::string> steps;
    for (std::size_t i = 0; i < categories; ++i) {
      const TableCell& cell = CellAt(row, i);
      const std::optional<PaperCell> paper = PaperTable1(row.mode, table.categories[i]);
      std::string success_text = "---";
      std::string steps_text = "---";
      if (cell.n > 0) {
        success_text = Percent(cell.success_rate) + " " + Bracket(cell.success_ci, Percent);
        steps_text = Steps(cell.mean_steps) + " " + Bracket(cell.steps_ci, Steps);
      }
      if (paper) {
        success_text += " (" + Fixed(paper->success_percent, 1) + ")";
        steps_text += " (" + Steps(paper->mean_steps) + ")";
      }
      fields.push_back(success_text);
      steps.push_back(steps_text);
    }
    fields.insert(fields.end(), steps.begin(), steps.end());
    out += Join(fields, " & ") + " \\\\\n";
  }
  return out + "\\bottomrule\n\\end{tabular}\n";
}

// ---------------------------------------------------------------------------------------------------------------
// Comparison

// One cell of a (baseline, compared) pair; a side without trials has n = 0.
struct ComparedCell {
  std::string variant;
  std::string mode;
  std::string category;
  CellTrials baseline;
  CellTrials compared;
  bool in_baseline = false;
  bool in_compared = false;
};

struct ComparedPair {
  std::vector<ComparedCell> cells;  // Table 1 order of both sets together
  bool with_variant = false;
};

// The cells of `baseline` and `compared`, in the order Table 1 of both sets together would have.
ComparedPair ComparePair(const NamedResults& baseline, const NamedResults& compared) {
  std::vector<TrialSummary> both = baseline.trials;
  both.insert(both.end(), compared.trials.begin(), compared.trials.end());
  const GroupedTrials order = GroupTrials(both);
  const GroupedTrials base = GroupTrials(baseline.trials);
  const GroupedTrials other = GroupTrials(compared.trials);
  ComparedPair pair;
  pair.with_variant = AnyVariant(order.rows);
  for (const auto& [variant, mode] : order.rows) {
    for (const std::string& category : order.categories) {
      const CellKey key{variant, mode, category};
      if (order.cells.count(key) == 0) continue;
      ComparedCell cell;
      cell.variant = variant;
      cell.mode = mode;
      cell.category = category;
      if (const auto it = base.cells.find(key); it != base.cells.end()) {
        cell.baseline = it->second;
        cell.in_baseline = true;
      }
      if (const auto it = other.cells.find(key); it != other.cells.end()) {
        cell.compared = it->second;
        cell.in_compared = true;
      }
      pair.cells.push_back(std::move(cell));
    }
  }
  return pair;
}

// The numbers of a cell both sets hold: compared minus baseline.
struct CellDifference {
  TableCell baseline;
  TableCell compared;
  Interval success_ci;  // fraction
  WelchResult steps;
};

CellDifference Difference(const ComparedCell& cell) {
  CellDifference difference;
  difference.baseline = SummarizeCell(cell.baseline);
  difference.compared = SummarizeCell(cell.compared);
  difference.success_ci = NewcombeDifference(difference.compared.success_rate, difference.compared.success_ci,
                                             difference.baseline.success_rate, difference.baseline.success_ci);
  difference.steps = WelchDifference(cell.compared.steps, cell.baseline.steps);
  return difference;
}

struct LeaderboardEntry {
  std::string model;
  CellTrials trials;
  std::vector<std::string> sets;  // names of the sets holding the model
};

// Models by success rate over all their trials (highest first), ties by name; empty for fewer than two models.
std::vector<LeaderboardEntry> Leaderboard(const std::vector<NamedResults>& results,
                                          const std::vector<std::string>& names) {
  std::map<std::string, LeaderboardEntry> by_model;
  for (std::size_t i = 0; i < results.size(); ++i) {
    for (const TrialSummary& trial : results[i].trials) {
      LeaderboardEntry& entry = by_model[trial.model];
      entry.model = trial.model;
      if (trial.status == "success") ++entry.trials.successes;
      entry.trials.steps.push_back(trial.steps);
      if (entry.sets.empty() || entry.sets.back() != names[i]) entry.sets.push_back(names[i]);
    }
  }
  std::vector<LeaderboardEntry> entries;
  if (by_model.size() < 2) return entries;
  for (auto& [model, entry] : by_model) entries.push_back(std::move(entry));
  std::stable_sort(entries.begin(), entries.end(), [](const LeaderboardEntry& a, const LeaderboardEntry& b) {
    const long long left = static_cast<long long>(a.trials.successes) * static_cast<long long>(b.trials.steps.size());
    const long long right = static_cast<long long>(b.trials.successes) * static_cast<long long>(a.trials.steps.size());
    return left != right ? left > right : a.model < b.model;
  });
  return entries;
}

// The sets' names: their own, or "set N" where empty.
std::vector<std::string> SetNames(const std::vector<NamedResults>& results) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < results.size(); ++i) {
    names.push_back(results[i].name.empty() ? "set " + std::to_string(i + 1) : OneLine(results[i].name));
  }
  return names;
}

constexpr const char* kComparisonNote =
    "Differences are set minus baseline, 95 %: success rate in percentage points with Newcombe's hybrid score "
    "interval (method 10, from the two Wilson intervals), mean steps with Welch's t interval (Welch–Satterthwaite "
    "degrees of freedom).";
constexpr const char* kLeaderboardTitle = "Leaderboard: all trials of each model (every set, mode and category)";

std::string ComparisonMarkdown(const std::vector<NamedResults>& results, const std::vector<std::string>& names) {
  std::string out = "## Comparison against the baseline " + names[0] + "\n\n";
  std::vector<std::vector<std::string>> set_rows;
  std::vector<std::string> notes;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const TableContext& context = results[i].context;
    const std::vector<std::string> models = DistinctModels(results[i].trials);
    const bool reference = AllReferencePlanner(models);
    const auto or_dash = [](const std::string& text) { return text.empty() ? std::string(kDash) : text; };
    set_rows.push_back({names[i] + (i == 0 ? " (baseline)" : ""), or_dash(context.source), or_dash(SuiteText(context)),
                        or_dash(context.revision), or_dash(context.host),
                        models.empty() ? std::string("none") : Join(models, ", ") + (reference ? " *" : ""),
                        std::to_string(results[i].trials.size())});
    if (i > 0 && (context.suite != results[0].context.suite || context.seed != results[0].context.seed)) {
      notes.push_back("Note: " + names[i] + " ran " + or_dash(SuiteText(context)) + ", the baseline " +
                      or_dash(SuiteText(results[0].context)) + "; its cells may not hold the same tasks.");
    }
  }
  out += MarkdownTable({"Set", "Source", "Suite", "Revision", "Host", "Model", "Trials"},
                       {false, false, false, false, false, false, true}, set_rows);
  const bool any_reference = std::any_of(results.begin(), results.end(), [](const NamedResults& set) {
    return AllReferencePlanner(DistinctModels(set.trials));
  });
  if (any_reference) out += std::string("\n\\* marks ") + kReferencePlannerNote + ".\n";
  for (const std::string& note : notes) out += "\n" + note + "\n";
  out += std::string("\n") + kComparisonNote + "\n";

  for (std::size_t i = 1; i < results.size(); ++i) {
    const ComparedPair pair = ComparePair(results[0], results[i]);
    out += "\n### " + names[i] + " against " + names[0] + "\n\n";
    out += "n, success % and mean steps: " + names[0] + " → " + names[i] + ".\n\n";
    std::vector<std::string> headers;
    std::vector<bool> numeric;
    if (pair.with_variant) {
      headers.push_back("Variant");
      numeric.push_back(false);
    }
    headers.insert(headers.end(), {"Mode", "Category", "n", "Success %", "Δ success (pp) [95 %]", "Mean steps",
                                   "Δ mean steps [95 %]"});
    numeric.insert(numeric.end(), {false, false, true, true, true, true, true});
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> only_baseline;
    std::vector<std::string> only_compared;
    for (const ComparedCell& cell : pair.cells) {
      const std::string label = (pair.with_variant ? VariantLabel(cell.variant) + " / " : "") + ModeLabel(cell.mode) +
                                " / " + CategoryLabel(cell.category);
      if (!cell.in_compared) {
        only_baseline.push_back(label + " (n=" + std::to_string(cell.baseline.steps.size()) + ")");
        continue;
      }
      if (!cell.in_baseline) {
        only_compared.push_back(label + " (n=" + std::to_string(cell.compared.steps.size()) + ")");
        continue;
      }
      const CellDifference d = Difference(cell);
      std::vector<std::string> row;
      if (pair.with_variant) row.push_back(VariantLabel(cell.variant));
      row.insert(row.end(), {ModeLabel(cell.mode), CategoryLabel(cell.category),
                             std::to_string(d.baseline.n) + " → " + std::to_string(d.compared.n),
                             Percent(d.baseline.success_rate) + " → " + Percent(d.compared.success_rate),
                             SignedFixed(100.0 * (d.compared.success_rate - d.baseline.success_rate), 1) + " " +
                                 Bracket(d.success_ci, [](double v) { return SignedFixed(100.0 * v, 1); }),
                             Steps(d.baseline.mean_steps) + " → " + Steps(d.compared.mean_steps),
                             SignedFixed(d.steps.difference, 2) + " " +
                                 Bracket(d.steps.ci, [](double v) { return SignedFixed(v, 2); })});
      rows.push_back(std::move(row));
    }
    if (rows.empty()) {
      out += "No cell holds trials of both sets.\n";
    } else {
      out += MarkdownTable(headers, numeric, rows);
    }
    if (!only_baseline.empty() || !only_compared.empty()) out += "\n";
    if (!only_baseline.empty()) out += "- Only in " + names[0] + ": " + Join(only_baseline, "; ") + "\n";
    if (!only_compared.empty()) out += "- Only in " + names[i] + ": " + Join(only_compared, "; ") + "\n";
  }

  const std::vector<LeaderboardEntry> leaderboard = Leaderboard(results, names);
  if (leaderboard.empty()) return out;
  out += std::string("\n### ") + kLeaderboardTitle + "\n\n";
  std::vector<std::vector<std::string>> rows;
  for (std::size_t rank = 0; rank < leaderboard.size(); ++rank) {
    const LeaderboardEntry& entry = leaderboard[rank];
    const TableCell cell = SummarizeCell(entry.trials);
    rows.push_back({std::to_string(rank + 1), entry.model,
                    std::to_string(cell.successes) + "/" + std::to_string(cell.n),
                    Percent(cell.success_rate) + " " + Bracket(cell.success_ci, Percent),
                    Steps(cell.mean_steps) + " " + Bracket(cell.steps_ci, Steps), Join(entry.sets, ", ")});
  }
  return out + MarkdownTable({"Rank", "Model", "Successes/n", "Success % [95 %]", "Mean steps [95 %]", "Sets"},
                             {true, false, true, true, true, false}, rows);
}

std::string ComparisonCsv(const std::vector<NamedResults>& results, const std::vector<std::string>& names) {
  std::string out = CsvLine({"baseline",
                             "compared",
                             "variant",
                             "mode",
                             "category",
                             "in",
                             "baseline_n",
                             "baseline_successes",
                             "baseline_success_percent",
                             "compared_n",
                             "compared_successes",
                             "compared_success_percent",
                             "success_difference_pp",
                             "success_difference_low_pp",
                             "success_difference_high_pp",
                             "baseline_mean_steps",
                             "compared_mean_steps",
                             "steps_difference",
                             "steps_difference_low",
                             "steps_difference_high",
                             "steps_df"});
  for (std::size_t i = 1; i < results.size(); ++i) {
    const ComparedPair pair = ComparePair(results[0], results[i]);
    for (const ComparedCell& cell : pair.cells) {
      const TableCell base = SummarizeCell(cell.baseline);
      const TableCell other = SummarizeCell(cell.compared);
      std::vector<std::string> fields = {
          names[0],
          names[i],
          cell.variant,
          cell.mode,
          cell.category,
          cell.in_baseline && cell.in_compared ? "both" : (cell.in_baseline ? "baseline" : "compared"),
          std::to_string(base.n),
          std::to_string(base.successes),
          cell.in_baseline ? Percent(base.success_rate) : "",
          std::to_string(other.n),
          std::to_string(other.successes),
          cell.in_compared ? Percent(other.success_rate) : ""};
      if (cell.in_baseline && cell.in_compared) {
        const CellDifference d = Difference(cell);
        fields.insert(fields.end(),
                      {Fixed(100.0 * (other.success_rate - base.success_rate), 1), Fixed(100.0 * d.success_ci.low, 1),
                       Fixed(100.0 * d.success_ci.high, 1), Steps(base.mean_steps), Steps(other.mean_steps),
                       Steps(d.steps.difference), Steps(d.steps.ci.low), Steps(d.steps.ci.high),
                       d.steps.df > 0.0 ? Fixed(d.steps.df, 2) : ""});
      } else {
        fields.insert(fields.end(), {"", "", "", cell.in_baseline ? Steps(base.mean_steps) : "",
                                     cell.in_compared ? Steps(other.mean_steps) : "", "", "", "", ""});
      }
      out += CsvLine(fields);
    }
  }
  const std::vector<LeaderboardEntry> leaderboard = Leaderboard(results, names);
  if (leaderboard.empty()) return out;
  out += "\n" + CsvLine({"rank", "model", "n", "successes", "success_percent", "success_low_percent",
                         "success_high_percent", "mean_steps", "steps_low", "steps_high", "sets"});
  for (std::size_t rank = 0; rank < leaderboard.size(); ++rank) {
    const TableCell cell = SummarizeCell(leaderboard[rank].trials);
    out += CsvLine({std::to_string(rank + 1), leaderboard[rank].model, std::to_string(cell.n),
                    std::to_string(cell.successes), Percent(cell.success_rate), Percent(cell.success_ci.low),
                    Percent(cell.success_ci.high), Steps(cell.mean_steps), Steps(cell.steps_ci.low),
                    Steps(cell.steps_ci.high), Join(leaderboard[rank].sets, "; ")});
  }
  return out;
}

std::string ComparisonLatex(const std::vector<NamedResults>& results, const std::vector<std::string>& names) {
  std::string out = "% Comparison against the baseline " + names[0] + "\n";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const std::vector<std::string> models = DistinctModels(results[i].trials);
    out += "% " + names[i] + (i == 0 ? " (baseline)" : "") + ":\n";
    for (const std::string& line : ContextLines(results[i].context, models, AllReferencePlanner(models))) {
      out += "%   " + line + "\n";
    }
  }
  out += std::string("% ") + kComparisonNote + "\n";
  out += "% n, success and steps columns: baseline / compared; cells only one set holds are listed below the rows.\n";
  out += "% Needs \\usepackage{booktabs}.\n";
  const std::string separator = " / ";
  for (std::size_t i = 1; i < results.size(); ++i) {
    const ComparedPair pair = ComparePair(results[0], results[i]);
    const std::size_t columns = pair.with_variant ? 8 : 7;
    out += "\n% " + names[i] + " against " + names[0] + "\n";
    out += "\\begin{tabular}{" + std::string(columns - 5, 'l') + "ccccc}\n\\toprule\n";
    out += std::string(pair.with_variant ? "Variant & " : "") +
           "Mode & Category & $n$ & Success (\\%) & $\\Delta$ success (pp) & Mean steps & $\\Delta$ mean steps "
           "\\\\\n\\midrule\n";
    std::vector<std::string> only;
    for (const ComparedCell& cell : pair.cells) {
      std::vector<std::string> fields;
      if (pair.with_variant) fields.push_back(LatexEscape(VariantLabel(cell.variant)));
      fields.push_back(ModeLabel(cell.mode, true));
      fields.push_back(LatexEscape(CategoryLabel(cell.category)));
      if (!(cell.in_baseline && cell.in_compared)) {
        const std::size_t n = cell.in_baseline ? cell.baseline.steps.size() : cell.compared.steps.size();
        only.push_back(Join(fields, " / ") + " ($n$=" + std::to_string(n) + ", only in " +
                       LatexEscape(cell.in_baseline ? names[0] : names[i]) + ")");
        continue;
      }
      const CellDifference d = Difference(cell);
      const auto signed_percent = [](double v) { return LatexNumber(SignedFixed(100.0 * v, 1)); };
      const auto signed_steps = [](double v) { return LatexNumber(SignedFixed(v, 2)); };
      fields.insert(fields.end(), {std::to_string(d.baseline.n) + separator + std::to_string(d.compared.n),
                                   Percent(d.baseline.success_rate) + separator + Percent(d.compared.success_rate),
                                   signed_percent(d.compared.success_rate - d.baseline.success_rate) + " " +
                                       Bracket(d.success_ci, signed_percent),
                                   Steps(d.baseline.mean_steps) + separator + Steps(d.compared.mean_steps),
                                   signed_steps(d.steps.difference) + " " + Bracket(d.steps.ci, signed_steps)});
      out += Join(fields, " & ") + " \\\\\n";
    }
    if (!only.empty()) out += "\\midrule\n";
    for (const std::string& line : only) {
      out += "\\multicolumn{" + std::to_string(columns) + "}{l}{" + line + "} \\\\\n";
    }
    out += "\\bottomrule\n\\end{tabular}\n";
  }

  const std::vector<LeaderboardEntry> leaderboard = Leaderboard(results, names);
  if (leaderboard.empty()) return out;
  out += std::string("\n% ") + kLeaderboardTitle + "\n";
  out +=
      "\\begin{tabular}{rlccc}\n\\toprule\nRank & Model & Successes/$n$ & Success (\\%) & Mean steps \\\\\n\\midrule\n";
  for (std::size_t rank = 0; rank < leaderboard.size(); ++rank) {
    const TableCell cell = SummarizeCell(leaderboard[rank].trials);
    out += std::to_string(rank + 1) + " & " + LatexEscape(leaderboard[rank].model) + " & " +
           std::to_string(cell.successes) + "/" + std::to_string(cell.n) + " & " + Percent(cell.success_rate) + " " +
           Bracket(cell.success_ci, Percent) + " & " + Steps(cell.mean_steps) + " " + Bracket(cell.steps_ci, Steps) +
           " \\\\\n";
  }
  return out + "\\bottomrule\n\\end{tabular}\n";
}

}  // namespace

const char* const kTable1IntervalNote = kIntervalNote;
std::vector<std::string> Table1ContextLines(const Table1& table) {
  return ContextLines(table.context, table.models, table.reference_planner);
}

std::string ModeTitle(const std::string& mode) { return ModeLabel(mode); }
std::string CategoryTitle(const std::string& category) { return CategoryLabel(category); }

std::vector<ModelStanding> RankModels(const std::vector<NamedResults>& results) {
  std::vector<ModelStanding> out;
  for (const LeaderboardEntry& entry : Leaderboard(results, SetNames(results))) {
    out.push_back({entry.model, SummarizeCell(entry.trials), entry.sets});
  }
  return out;
}

Interval WilsonInterval(int successes, int n, double z) {
  if (n < 0 || successes < 0 || successes > n) {
    throw std::invalid_argument("WilsonInterval: need 0 <= successes <= n, got " + std::to_string(successes) + " of " +
                                std::to_string(n));
  }
  if (n == 0) return {0.0, 1.0};
  const double count = n;
  const double p = successes / count;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / count;
  const double centre = (p + z2 / (2.0 * count)) / denominator;
  const double half = z / denominator * std::sqrt(p * (1.0 - p) / count + z2 / (4.0 * count * count));
  // The ends are exactly 0 and 1 at 0 and n successes; clamp away rounding.
  return {successes == 0 ? 0.0 : std::max(0.0, centre - half), successes == n ? 1.0 : std::min(1.0, centre + half)};
}

Interval MeanInterval(const std::vector<double>& values) {
  if (values.empty()) return {0.0, 0.0};
  const double mean = Mean(values);
  if (std::all_of(values.begin(), values.end(), [&values](double v) { return v == values.front(); })) {
    return {values.front(), values.front()};
  }
  const double n = static_cast<double>(values.size());
  const double half = StudentT975(n - 1.0) * std::sqrt(SampleVariance(values) / n);
  return {mean - half, mean + half};
}

std::optional<PaperCell> PaperTable1(const std::string& mode, const std::string& category) {
  static const std::map<std::pair<std::string, std::string>, PaperCell> kPaper = {
      {{"kecra", "single_arm"}, {95.0, 4.38}},        {{"kecra", "cross_arm"}, {89.0, 4.99}},
      {{"kecra", "long_horizon"}, {77.0, 6.74}},      {{"no-kg", "single_arm"}, {86.0, 6.78}},
      {{"no-kg", "cross_arm"}, {78.0, 7.19}},         {{"no-kg", "long_horizon"}, {55.0, 10.13}},
      {{"prompt-only", "single_arm"}, {71.0, 1.00}},  {{"prompt-only", "cross_arm"}, {28.0, 1.00}},
      {{"prompt-only", "long_horizon"}, {5.0, 1.00}},
  };
  const auto it = kPaper.find({mode, category});
  if (it == kPaper.end()) return std::nullopt;
  return it->second;
}

Table1 BuildTable1(const std::vector<TrialSummary>& trials, const TableContext& context) {
  Table1 table;
  table.context = context;
  table.models = DistinctModels(trials);
  table.reference_planner = AllReferencePlanner(table.models);
  const GroupedTrials grouped = GroupTrials(trials);
  table.categories = grouped.categories;
  for (const auto& [variant, mode] : grouped.rows) {
    Table1Row row;
    row.variant = variant;
    row.mode = mode;
    for (const std::string& category : table.categories) {
      const auto it = grouped.cells.find({variant, mode, category});
      row.cells.push_back(it == grouped.cells.end() ? SummarizeCell(CellTrials{}) : SummarizeCell(it->second));
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

std::optional<TableFormat> ParseTableFormat(const std::string& name) {
  if (name == "md") return TableFormat::kMarkdown;
  if (name == "csv") return TableFormat::kCsv;
  if (name == "latex") return TableFormat::kLatex;
  return std::nullopt;
}

std::string FormatTable1(const Table1& table, TableFormat format) {
  switch (format) {
    case TableFormat::kMarkdown: return Table1Markdown(table);
    case TableFormat::kCsv: return Table1Csv(table);
    case TableFormat::kLatex: return Table1Latex(table);
  }
  throw std::invalid_argument("FormatTable1: unknown table format");
}

std::string FormatComparison(const std::vector<NamedResults>& results, TableFormat format) {
  if (results.size() < 2) {
    throw std::invalid_argument("FormatComparison: need at least two result sets, got " +
                                std::to_string(results.size()));
  }
  const std::vector<std::string> names = SetNames(results);
  switch (format) {
    case TableFormat::kMarkdown: return ComparisonMarkdown(results, names);
    case TableFormat::kCsv: return ComparisonCsv(results, names);
    case TableFormat::kLatex: return ComparisonLatex(results, names);
  }
  throw std::invalid_argument("FormatComparison: unknown table format");
}

}  // namespace kecra::runner
