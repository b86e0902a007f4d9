// Reports of benchmark results: one page per set of results databases (runner/results_db.hpp),
// as self-contained HTML (plots and images embedded, videos in a media folder beside it) or as
// Markdown with PNG plots. The page holds the runs' context, Table 1 with 95 % intervals and the
// paper's numbers, plots drawn by gnuplot from the data the report extracts (success by category
// and mode, steps distributions, steps against trial index with a running mean, LLM calls and
// tokens, perception error, failure reasons, a leaderboard of models), and the failed trials in
// full (dialogue, tasks and poses, verdicts, checkpoint images, video). What cannot be shown (a
// database that does not open, an empty run, a missing video, no gnuplot) is said on the page and
// in the summary; the page is built from what exists.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "kecra/core/enum_names.hpp"

namespace kecra::report {

enum class ReportFormat { kHtml, kMarkdown };
inline constexpr EnumName<ReportFormat> kReportFormatNames[] = {{ReportFormat::kHtml, "html"}, {ReportFormat::kMarkdown, "md"}};
static_assert(IsCompleteTable(kReportFormatNames));

// The most failed trials shown in full per cell (--failures).
inline constexpr int kMaxFailuresPerCell = 1000;

struct ReportOptions {
  std::vector<std::filesystem::path> databases;  // results databases, each a set of its own
  std::filesystem::path out;                     // the page (report.html, report.md)
  ReportFormat format = ReportFormat::kHtml;
  int failures_per_cell = 10;                    // failed trials shown in full per (set, variant, mode, category), 0..kMaxFailuresPerCell
  std::vector<std::string> trials;               // labels of more trials to show in full (each mode's trial with that label)
  std::string gnuplot = "gnuplot";               // the plotting program: a name on PATH or a path
  double plot_timeout_s = 60.0;                  // the limit for drawing one plot, wall seconds
};

struct ReportSummary {
  std::filesystem::path page;
  std::filesystem::path media_dir;    // videos (and, for Markdown, plots and images); empty when nothing went there
  int sets = 0;                       // databases read
  int trials = 0;                     // trials in them
  int plots = 0;                      // plots drawn
  int trials_shown = 0;               // trials shown in full
  int videos = 0;                     // videos placed beside the page
  int images = 0;                     // checkpoint images shown
  std::vector<std::string> warnings;  // what could not be shown, and why (the page says the same)
};

// The media folder of a page: "report.html" -> "report_media" beside it.
std::filesystem::path MediaDirOf(const std::filesystem::path& page);

// Writes the report page and its media folder. Throws InputError, writing nothing, for options
// out of range, an `out` that is a folder, or when none of the databases opens (each one's reason
// named); a database that does not open while others do, a database without trials, a missing
// video or image, gnuplot missing or failing are warnings: the page is built from what exists.
ReportSummary WriteReport(const ReportOptions& options);

}  // namespace kecra::report
