// The results browser's reading of one results database (read-only): the runs, Table 1 with its
// intervals, the trials with filters, one trial in full with its images and video. Every answer
// is JSON in the shapes docs/console.md gives; files are found from what the database records,
// never from a path in a request.
#pragma once

#include <filesystem>
#include <memory>
#include <mutex>
#include <string>

#include <nlohmann/json.hpp>

namespace kecra::runner {
class ResultsDb;
}  // namespace kecra::runner

namespace kecra::server {

// Which trials a listing shows (empty strings: any).
struct TrialQuery {
  std::string status, category, mode;
  int offset = 0;
  int limit = 100;  // at most kMaxTrialPage
};
inline constexpr int kMaxTrialPage = 500;

class ResultsBrowser {
 public:
  // Opens `path` read-only. Throws InputError naming the file when it is missing or not a kecra
  // results database.
  explicit ResultsBrowser(const std::filesystem::path& path);
  ~ResultsBrowser();

  // {"runs": [...]}: every run with its suite, hash, shard, host, revision, build, times, status.
  nlohmann::json Runs();
  // {"rows": [...], "markdown": "..."}: Table 1's cells with Wilson and Student-t intervals.
  nlohmann::json Table1();
  // {"total", "trials": [...]}: the trials that pass the query. Throws ApiError 400 for an
  // unknown status, a negative offset or a limit outside [1, kMaxTrialPage].
  nlohmann::json Trials(const TrialQuery& query);
  // One trial in full (facts, dialogue, goal, images, video). ApiError 404 when none.
  nlohmann::json Trial(const std::string& stream, int index);
  // The file of the trial's n-th checkpoint image (0-based, in Trial()'s "images" order), or its
  // video. ApiError 404 when the trial, the image or the video is not there.
  std::filesystem::path TrialImage(const std::string& stream, int index, int n);
  std::filesystem::path TrialVideo(const std::string& stream, int index);

 private:
  std::unique_ptr<runner::ResultsDb> db_;
  std::mutex mutex_;  // guards db_ (one connection)
  std::filesystem::path folder_;  // the database's folder, canonical: every file served lies inside it
};

}  // namespace kecra::server
