#pragma once
// A planner run in the background, as DESIGN.md's "threads in the viewer" has it: the planner works on a thread of
// its own; the GUI asks, once a frame, how far it got, for the trace so far, and whether it finished, and never waits
// for it. Those are the only state the two threads share, under one mutex. The GUI may also pause the run, or step
// it: a paused run holds at its next progress report (the planners report once a wave: every tree a level deeper, or
// one phase of every approach) until it is resumed, stepped to the report after, or cancelled.
#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "settle/grasp.h"
#include "settle/placement.h"
#include "settle/trace.h"

namespace settle::viewer {

class PlannerSession {
 public:
  /// (done, all, the trace so far): a job calls it where the planner reports progress. It also ends a cancelled run
  /// (it throws from there).
  using Progress = std::function<void(int, int, const Trace&)>;
  /// What a run planned: its trace, and the results the planner ranked (placements or grasps).
  struct Planned {
    Trace trace;
    std::optional<PlacementResult> placements;
    std::optional<GraspResult> grasps;
  };
  /// A run: plans and returns what it planned; throws settle::Error when it cannot.
  using Job = std::function<Planned(const Progress&)>;

  struct Status {
    bool running = false;
    std::string what;       // "placements", "grasps"
    int done = 0, all = 0;  // as the planner counts: trees finished (placements), phases (grasps)
    int reports = 0;        // progress reports so far: the run's steps
    bool pausing = false;   // asked to hold at its next report
    bool held = false;      // holding at a report now (the trace so far is that report's)
  };
  struct Finished {
    std::string what;
    std::optional<Planned> planned;  // empty when the run failed or was cancelled
    std::string error;               // why not; "cancelled" for a cancelled run
    double seconds = 0;
  };

  PlannerSession() = default;
  PlannerSession(const PlannerSession&) = delete;
  PlannerSession& operator=(const PlannerSession&) = delete;
  /// Cancels a run still going and waits for its thread.
  ~PlannerSession();

  /// Starts `job` on a thread; false (and nothing started) while another run goes on. A run started `paused` holds at
  /// its first report.
  bool start(std::string what, Job job, bool paused = false);
  /// Asks the run to stop at its next progress report (or where it holds).
  void cancel();
  /// Asks the run to hold at its next report.
  void pause();
  /// Lets a paused run go on.
  void resume();
  /// A held run goes on to its next report and holds there; a running one holds at its next.
  void step();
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
  int steps_ = 0;                 // reports a held run may pass before it holds again
  std::condition_variable wake_;  // a held run: resumed, stepped or cancelled
  std::atomic<bool> cancel_{false};
  std::thread worker_;
};

}  // namespace settle::viewer
