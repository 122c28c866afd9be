// RegenerateWorker: runs the pipeline on one background thread so the window stays responsive. A new
// request while a run is going replaces any request still waiting (only the latest parameters matter);
// the main thread polls take_result() each frame and swaps the finished Scene in.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "view/scene.h"

namespace relievo::view {

/// What a job reports while it runs; safe to call from the worker thread.
class JobProgress {
 public:
  void stage(const std::string& name, float fraction);
  float fraction() const { return fraction_.load(); }
  std::string stage_name() const;

 private:
  std::atomic<float> fraction_{0.0f};
  mutable std::mutex mutex_;
  std::string stage_;
};

struct RegenerateResult {
  bool succeeded = false;
  Scene scene;        ///< on success
  std::string error;  ///< one-line message on failure
  double ms = 0.0;    ///< wall time of the job
};

class RegenerateWorker {
 public:
  using Job = std::function<Scene(JobProgress&)>;

  RegenerateWorker();
  /// Waits for the running job (jobs cannot be interrupted mid-stage) and stops the thread.
  ~RegenerateWorker();
  RegenerateWorker(const RegenerateWorker&) = delete;
  RegenerateWorker& operator=(const RegenerateWorker&) = delete;

  /// Queues a job, replacing a queued one that has not started.
  void request(Job job);
  /// A job is queued or running.
  bool busy() const;
  const JobProgress& progress() const { return progress_; }
  /// Moves the result of the last finished job into `result`, once; false when there is none.
  bool take_result(RegenerateResult* result);

 private:
  void loop();

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<Job> pending_;
  bool running_ = false;
  bool stopping_ = false;
  RegenerateResult result_;
  bool has_result_ = false;
  JobProgress progress_;
  std::thread thread_;
};

}  // namespace relievo::view
