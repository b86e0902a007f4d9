#include "kecra/server/results_browser.hpp"

#include <algorithm>
#include <vector>

#include "kecra/core/error.hpp"
#include "kecra/core/text.hpp"
#include "kecra/harness/trial_result.hpp"
#include "kecra/runner/results_db.hpp"
#include "kecra/runner/table.hpp"
#include "kecra/server/api_error.hpp"

namespace kecra::server {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A value from a request, for a message: quoted, valid UTF-8 and short.
std::string Quoted(const std::string& value) { return "'" + Abbreviated(ValidUtf8(value)) + "'"; }

// "trial '|single_arm|kecra|m' #3", how messages name a trial.
std::string TrialName(const std::string& stream, int index) { return "trial " + Quoted(stream) + " #" + std::to_string(index); }

// The family (scenario) of a Table 1 trial, read from its label "CATEGORY/FAMILY/vN/tM"; empty
// for a label of another form (the trials table's rows carry no scenario column).
std::string FamilyFromLabel(const std::string& label, const std::string& category) {
  std::vector<std::string> parts(1);
  for (char c : label) {
    if (c == '/') {
      parts.emplace_back();
    } else {
      parts.back() += c;
    }
  }
  const bool table1_label = parts.size() == 4 && parts[0] == category && !parts[1].empty() && parts[2].rfind('v', 0) == 0 &&
                            parts[3].rfind('t', 0) == 0;
  return table1_label ? parts[1] : "";
}

// Whether `file` (canonical) lies strictly inside `folder` (canonical).
bool Inside(const fs::path& folder, const fs::path& file) {
  const auto [in_folder, in_file] = std::mismatch(folder.begin(), folder.end(), file.begin(), file.end());
  return in_folder == folder.end() && in_file != file.end();
}

// `recorded` (relative to `folder`, or absolute) resolved, when it is a regular file with the
// extension `extension` inside `folder`; empty otherwise.
fs::path ServableFile(const fs::path& folder, const fs::path& recorded, const char* extension) {
  std::error_code error;
  const fs::path resolved = fs::weakly_canonical(folder / recorded, error);
  if (error || resolved.extension() != extension || !Inside(folder, resolved) || !fs::is_regular_file(resolved, error)) return {};
  return resolved;
}

// The video of a trial whose database row records `video` (relative to the database's folder,
// or absolute), when it may be served; empty otherwise.
fs::path VideoFile(const fs::path& folder, const std::string& video) {
  return video.empty() ? fs::path() : ServableFile(folder, video, ".mp4");
}

// The checkpoint images that may be served of a trial whose row records `video`: the PNGs in
// the folder named like the video without ".mp4" (runner/run.cpp keeps them there; report.cpp
// reads them the same way), in checkpoint order: task rounds, then pose rounds, by round.
std::vector<fs::path> CheckpointImages(const fs::path& folder, const std::string& video) {
  std::vector<fs::path> images;
  if (video.empty()) return images;
  fs::path recorded = video;
  recorded.replace_extension();
  std::error_code error;
  const fs::path images_folder = fs::weakly_canonical(folder / recorded, error);
  if (error || !Inside(folder, images_folder)) return images;  // no folder outside is even listed
  for (fs::directory_iterator entry(images_folder, error), end; !error && entry != end; entry.increment(error)) {
    fs::path image = ServableFile(folder, entry->path(), ".png");  // each file resolved again: a link may lead out
    if (!image.empty()) images.push_back(std::move(image));
  }
  runner::SortCheckpointImages(images);
  return images;
}

// The stored trial (stream, index); ApiError 404 when the database holds none.
runner::StoredTrial FindTrial(runner::ResultsDb& db, std::mutex& mutex, const std::string& stream, int index) {
  if (!stream.empty() && index >= 0) {  // an empty key or index -1 would mean "any" to the filter
    runner::TrialFilter filter;
    filter.stream_key = stream;
    filter.trial_index = index;
    std::vector<runner::StoredTrial> found;
    {
      std::lock_guard<std::mutex> lock(mutex);
      found = db.Trials(filter);
    }
    if (found.size() == 1) return std::move(found.front());
  }
  throw ApiError(404, "no " + TrialName(stream, index) + " in " + db.path().filename().string());
}

// The goal's verdicts as the console's outcome gives them: {"holds", "verdicts": [{"what", "holds", "reason"}]}.
json GoalJson(const std::vector<harness::GoalVerdict>& verdicts) {
  json listed = json::array();
  bool holds = !verdicts.empty();
  for (const harness::GoalVerdict& v : verdicts) {
    listed.push_back({{"what", v.predicate}, {"holds", v.holds}, {"reason", v.reason}});
    holds = holds && v.holds;
  }
  return {{"holds", holds}, {"verdicts", listed}};
}

}  // namespace

ResultsBrowser::ResultsBrowser(const fs::path& path) {
  try {
    db_ = runner::ResultsDb::Open(path, sqlite::Access::kReadOnly);
  } catch (const StorageError& e) {
    throw InputError(std::string("results browser: ") + e.what());
  }
  folder_ = fs::weakly_canonical(fs::absolute(path).parent_path());
}

ResultsBrowser::~ResultsBrowser() = default;

json ResultsBrowser::Runs() {
  std::vector<runner::RunRecord> runs;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    runs = db_->Runs();
  }
  json out = json::array();
  for (const runner::RunRecord& run : runs) {
    out.push_back({{"run_id", run.run_id},
                   {"suite", run.suite_name},
                   {"hash", run.suite_hash},
                   {"shard", run.shard},
                   {"host", run.context.host},
                   {"revision", run.context.revision},
                   {"build", run.context.build},
                   {"started_at", run.started_at},
                   {"ended_at", run.ended_at.empty() ? json(nullptr) : json(run.ended_at)},
                   {"status", run.status}});
  }
  return {{"runs", out}};
}

json ResultsBrowser::Table1() {
  std::vector<runner::TrialSummary> summaries;
  runner::TableContext context;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    summaries = db_->Summaries();
    context = db_->Context();
  }
  const runner::Table1 table = runner::BuildTable1(summaries, context);
  json rows = json::array();
  for (const runner::Table1Row& row : table.rows) {
    for (std::size_t i = 0; i < table.categories.size(); ++i) {
      const runner::TableCell& cell = row.cells.at(i);
      if (cell.n == 0) continue;  // no trial of this category ran in this row
      rows.push_back({{"set", row.variant},
                      {"variant", runner::ModeTitle(row.mode)},
                      {"mode", row.mode},
                      {"category", table.categories[i]},
                      {"trials", cell.n},
                      {"successes", cell.successes},
                      {"rate", cell.success_rate},
                      {"rate_low", cell.success_ci.low},
                      {"rate_high", cell.success_ci.high},
                      {"steps_mean", cell.mean_steps},
                      {"steps_low", cell.steps_ci.low},
                      {"steps_high", cell.steps_ci.high}});
    }
  }
  return {{"rows", rows}, {"markdown", runner::FormatTable1(table, runner::TableFormat::kMarkdown)}};
}

json ResultsBrowser::Trials(const TrialQuery& query) {
  if (!query.status.empty() && !harness::ParseTrialStatus(query.status)) {
    throw ApiError(400, "status " + Quoted(query.status) + " is not a trial status; expected " + NameList(harness::kTrialStatusNames));
  }
  if (query.offset < 0) throw ApiError(400, "offset " + std::to_string(query.offset) + " is negative");
  if (query.limit < 1 || query.limit > kMaxTrialPage) {
    throw ApiError(400, "limit " + std::to_string(query.limit) + " is outside 1.." + std::to_string(kMaxTrialPage));
  }
  std::vector<runner::TrialRow> rows;  // the scalar columns only: no record is parsed
  {
    std::lock_guard<std::mutex> lock(mutex_);
    rows = db_->Rows();
  }
  const auto passes = [&](const runner::TrialRow& r) {
    return (query.status.empty() || r.status == query.status) && (query.category.empty() || r.category == query.category) &&
           (query.mode.empty() || r.mode == query.mode);
  };
  int total = 0;
  json listed = json::array();
  for (const runner::TrialRow& r : rows) {
    if (!passes(r)) continue;
    if (total++ < query.offset || static_cast<int>(listed.size()) >= query.limit) continue;
    json trial = {{"stream", r.stream_key}, {"index", r.trial_index}, {"label", r.label}, {"category", r.category},
                  {"mode", r.mode},         {"model", r.model},         {"status", r.status}, {"detail", r.detail},
                  {"steps", r.steps},       {"fixes", r.fixes},         {"wall_seconds", r.total_s}};
    if (const std::string family = FamilyFromLabel(r.label, r.category); !family.empty()) trial["family"] = family;
    listed.push_back(std::move(trial));
  }
  return {{"total", total}, {"trials", listed}};
}

json ResultsBrowser::Trial(const std::string& stream, int index) {
  const runner::StoredTrial stored = FindTrial(*db_, mutex_, stream, index);
  json trial = stored.result;  // the harness's codec, whole but for the episode (not shown, and the bulk of a record)
  trial.erase("episode");
  json images = json::array();
  for (const fs::path& image : CheckpointImages(folder_, stored.video)) images.push_back(image.filename().string());
  trial["stream"] = stored.stream_key;
  trial["index"] = stored.result.trial_index;
  trial["family"] = stored.result.scenario;
  trial["set"] = stored.suite_variant;
  trial["run_id"] = stored.run_id;
  trial["goal"] = GoalJson(stored.result.verdicts);
  trial["images"] = images;
  trial["video"] = !VideoFile(folder_, stored.video).empty();
  return trial;
}

fs::path ResultsBrowser::TrialImage(const std::string& stream, int index, int n) {
  const runner::StoredTrial stored = FindTrial(*db_, mutex_, stream, index);
  const std::vector<fs::path> images = CheckpointImages(folder_, stored.video);
  if (n < 0 || n >= static_cast<int>(images.size())) {
    throw ApiError(404, TrialName(stream, index) + " has no checkpoint image " + std::to_string(n) + " (it has " +
                            std::to_string(images.size()) + ")");
  }
  return images[static_cast<std::size_t>(n)];
}

fs::path ResultsBrowser::TrialVideo(const std::string& stream, int index) {
  const runner::StoredTrial stored = FindTrial(*db_, mutex_, stream, index);
  const fs::path video = VideoFile(folder_, stored.video);
  if (video.empty()) {
    throw ApiError(404, TrialName(stream, index) + " has no video" +
                            (stored.video.empty() ? std::string(" (the run kept none)")
                                                  : " (its recorded " + stored.video + " is missing or outside the database's folder)"));
  }
  return video;
}

}  // namespace kecra::server
