// A thread that runs jobs one after another, in the order they were posted (private to the
// server). The console has two: the agent's (episode steps: MuJoCo, rendering and perception of
// the agent's cells) and the viewer's (checkpoint images on a world and GL context of its own).
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <mutex>
#include <thread>

namespace kecra::server {

class JobWorker {
 public:
  JobWorker();
  // Runs the jobs already posted, then stops the thread.
  ~JobWorker();
  JobWorker(const JobWorker&) = delete;
  JobWorker& operator=(const JobWorker&) = delete;

  // Queues `job`; the future holds its exception, if it throws.
  std::future<void> Post(std::function<void()> job);
  // Runs `job` on the worker and waits for it; its exception reaches the caller.
  void Run(std::function<void()> job) { Post(std::move(job)).get(); }

 private:
  void Loop();

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::packaged_task<void()>> jobs_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace kecra::server
