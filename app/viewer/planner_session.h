#pragma once
// A planner run in the background, as DESIGN.md's "threads in the viewer" has it: the planner works on a thread of
// its own; the GUI asks, once a frame, how far it got, for the trace so far, and whether it finished, and never waits
// for it. Those are the only state the two threads share, under one mutex.
#include <atomic>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "settle/trace.h"

namespace settle::viewer {

class PlannerSession {
 public:
  /// (done, all, the trace so far): a job calls it where the planner reports progress. It also ends a cancelled run
  /// (it throws from there).
  using Progress = std::function<void(int, int, const Trace&)>;
  /// A run: plans and returns its trace; throws settle::Error when it cannot.
  using Job = std::function<Trace(const Progress&)>;

  struct Status {
    bool running = false;
    std::string what;  // "placements", "grasps"
    int done = 0, all = 0;
  };
  struct Finished {
    std::string what;
    std::optional<Trace> trace;  // empty when the run failed or was cancelled
    std::string error;           // why not; "cancelled" for a cancelled run
    double seconds = 0;
  };

  PlannerSession() = default;
  PlannerSession(const PlannerSession&) = delete;
  PlannerSession& operator=(const PlannerSession&) = delete;
  /// Cancels a run still going and waits for its thread.
  ~PlannerSession();

  /// Starts `job` on a thread; false (and nothing started) while another run goes on.
  bool start(std::string what, Job job);
  /// Asks the run to stop at its next progress report.
  void cancel() { cancel_ = true; }
  Status status() const;
  /// The run that finished since the last call, once; the GUI's one look at the planner's results.
  std::optional<Finished> sync();
  /// The trace as the running planner last reported it, when it reported since the last call.
  std::optional<Trace> partial();

 private:
  mutable std::mutex mutex_;
  Status status_;
  std::optional<Finished> finished_;
  std::optional<Trace> partial_;
  std::atomic<bool> cancel_{false};
  std::thread worker_;
};

}  // namespace settle::viewer
