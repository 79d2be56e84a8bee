#include "viewer/planner_session.h"

#include <chrono>
#include <exception>

#include "settle/error.h"

namespace settle::viewer {
namespace {

struct Cancelled {};  // thrown through the planner from its progress callback; never leaves the worker

}  // namespace

PlannerSession::~PlannerSession() {
  cancel();
  if (worker_.joinable()) worker_.join();
}

void PlannerSession::cancel() {
  std::lock_guard lock(mutex_);
  cancel_ = true;
  wake_.notify_all();
}

void PlannerSession::pause() {
  std::lock_guard lock(mutex_);
  if (status_.running) status_.pausing = true;
}

void PlannerSession::resume() {
  std::lock_guard lock(mutex_);
  status_.pausing = false;
  steps_ = 0;
  wake_.notify_all();
}

void PlannerSession::step() {
  std::lock_guard lock(mutex_);
  if (!status_.running) return;
  status_.pausing = true;
  if (status_.held) ++steps_;
  wake_.notify_all();
}

bool PlannerSession::start(std::string what, Job job, bool paused) {
  {
    std::lock_guard lock(mutex_);
    if (status_.running) return false;
    status_ = Status{.running = true, .what = what, .pausing = paused};
    steps_ = 0;
  }
  if (worker_.joinable()) worker_.join();  // the last run's thread, finished already
  cancel_ = false;
  worker_ = std::thread([this, what, job = std::move(job)] {
    Finished f{what, std::nullopt, "", 0};
    const auto start = std::chrono::steady_clock::now();
    const Progress progress = [this](int done, int all, const Trace& so_far) {
      if (cancel_) throw Cancelled{};
      Trace copy = so_far;  // copied outside the lock: the GUI never waits for a copy
      std::unique_lock lock(mutex_);
      status_.done = done, status_.all = all;
      ++status_.reports;
      partial_ = std::move(copy);
      if (status_.pausing && steps_ == 0) {
        status_.held = true;
        wake_.wait(lock, [this] { return cancel_ || !status_.pausing || steps_ > 0; });
        status_.held = false;
      }
      if (steps_ > 0) --steps_;
      if (cancel_) throw Cancelled{};
    };
    try {
      f.planned = job(progress);
    } catch (const Cancelled&) {
      f.error = "cancelled";
    } catch (const std::exception& e) {
      f.error = e.what();
    }
    f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::lock_guard lock(mutex_);
    status_.running = status_.pausing = status_.held = false;
    partial_.reset();
    finished_ = std::move(f);
  });
  return true;
}

PlannerSession::Status PlannerSession::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

std::optional<Trace> PlannerSession::partial() {
  std::lock_guard lock(mutex_);
  std::optional<Trace> t = std::move(partial_);
  partial_.reset();
  return t;
}

std::optional<PlannerSession::Finished> PlannerSession::sync() {
  std::lock_guard lock(mutex_);
  std::optional<Finished> f = std::move(finished_);
  finished_.reset();
  return f;
}

}  // namespace settle::viewer
