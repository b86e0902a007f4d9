// `kecra report`: a page (HTML or Markdown) of one or more results databases. It parses options,
// calls the report component and prints what it wrote; the work is in src/report/.
#include <iostream>

#include "commands.hpp"
#include "kecra/cli/app.hpp"
#include "kecra/core/error.hpp"
#include "kecra/report/report.hpp"

namespace kecra::cli {
namespace {

namespace fs = std::filesystem;

class ReportCommand final : public Command {
 public:
  CLI::App* Register(CLI::App& app) override {
    CLI::App* cmd = app.add_subcommand(
        "report", "Write a report page of results databases: Table 1, plots, failed trials with dialogue, images and video");
    cmd->add_option("results", dbs_, "Results databases (each shown as a set of its own)")->required()->expected(1, 64);
    cmd->add_option("--out,-o", out_, "The page to write (report.html; its media go to report_media/ beside it)")->required();
    cmd->add_option("--format", format_, "html (self-contained) or md (Markdown with PNG plots)")->capture_default_str();
    cmd->add_option("--failures", options_.failures_per_cell, "Failed trials shown in full per cell (0.." +
                                                                  std::to_string(report::kMaxFailuresPerCell) + ")")
        ->capture_default_str();
    cmd->add_option("--trial", options_.trials, "Also show this trial in full (a label, as kecra trials prints it); repeatable");
    cmd->add_option("--gnuplot", options_.gnuplot, "The gnuplot program")->capture_default_str();
    return cmd;
  }

  int Run() override {
    const auto format = ValueOf(report::kReportFormatNames, format_ == "markdown" ? "md" : format_);
    if (!format) throw InputError("unknown --format '" + format_ + "'; use " + NameList(report::kReportFormatNames));
    options_.format = *format;
    options_.out = out_;
    for (const std::string& db : dbs_) options_.databases.emplace_back(db);
    const report::ReportSummary s = report::WriteReport(options_);
    for (const std::string& warning : s.warnings) std::cerr << "kecra report: warning: " << warning << "\n";
    std::cout << "wrote " << s.page.string() << ": " << s.sets << (s.sets == 1 ? " database, " : " databases, ") << s.trials << " trials, "
              << s.plots << " plots, " << s.trials_shown << " trials in full, " << s.images << " checkpoint images, " << s.videos << " videos"
              << (s.media_dir.empty() ? "" : " (media in " + s.media_dir.string() + ")") << (s.warnings.empty() ? "" : ", " + std::to_string(s.warnings.size()) + " warnings")
              << "\n";
    return kExitOk;
  }

 private:
  std::vector<std::string> dbs_;
  std::string out_, format_ = "html";
  report::ReportOptions options_;
};

}  // namespace

std::unique_ptr<Command> MakeReportCommand() { return std::make_unique<ReportCommand>(); }

}  // namespace kecra::cli
