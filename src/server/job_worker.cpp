#include "job_worker.hpp"

namespace kecra::server {

JobWorker::JobWorker() : thread_([this] { Loop(); }) {}

JobWorker::~JobWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

std::future<void> JobWorker::Post(std::function<void()> job) {
  std::packaged_task<void()> task(std::move(job));
  std::future<void> done = task.get_future();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    jobs_.push_back(std::move(task));
  }
  wake_.notify_one();
  return done;
}

void JobWorker::Loop() {
  for (;;) {
    std::packaged_task<void()> task;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
      if (jobs_.empty()) return;  // stopping, and everything posted has run
      task = std::move(jobs_.front());
      jobs_.pop_front();
    }
    task();  // an exception lands in the task's future
  }
}

}  // namespace kecra::server
