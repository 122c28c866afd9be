#include "view/regenerate_worker.h"

#include <exception>

#include "core/report.h"

namespace relievo::view {

void JobProgress::stage(const std::string& name, float fraction) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stage_ = name;
  }
  fraction_.store(fraction);
}

std::string JobProgress::stage_name() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stage_;
}

RegenerateWorker::RegenerateWorker() : thread_([this] { loop(); }) {}

RegenerateWorker::~RegenerateWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    pending_.reset();
  }
  wake_.notify_all();
  thread_.join();
}

void RegenerateWorker::request(Job job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = std::move(job);
  }
  wake_.notify_all();
}

bool RegenerateWorker::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return running_ || pending_.has_value();
}

bool RegenerateWorker::take_result(RegenerateResult* result) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!has_result_) return false;
  *result = std::move(result_);
  result_ = RegenerateResult();
  has_result_ = false;
  return true;
}

void RegenerateWorker::loop() {
  for (;;) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || pending_.has_value(); });
      if (stopping_) return;
      job = std::move(*pending_);
      pending_.reset();
      running_ = true;
    }
    progress_.stage("starting", 0.0f);
    RegenerateResult result;
    const Stopwatch watch;
    try {
      result.scene = job(progress_);
      result.succeeded = true;
    } catch (const std::exception& e) {
      result.error = e.what();
    }
    result.ms = watch.elapsed_ms();
    progress_.stage(result.error.empty() ? "done" : "failed", 1.0f);
    std::lock_guard<std::mutex> lock(mutex_);
    result_ = std::move(result);
    has_result_ = true;
    running_ = false;
  }
}

}  // namespace relievo::view
