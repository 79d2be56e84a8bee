#pragma once
// Side by side simulations without threads. Bullet as Debian builds it is not thread-safe (no BT_THREADSAFE: its
// profiler and some caches are globals), so independent runs go to forked processes instead. Each item runs in a
// child of its own, forked from the caller as it is (the scene built once, copy-on-write), which sends a fixed-size
// record of doubles back through a pipe; the parent takes them in item order. So every item starts from the same
// world: a Bullet world keeps its broadphase's pair order from run to run, and a grasp shaken after another could
// come out otherwise than shaken first. The results are the same for any number of jobs.
#include <cstddef>
#include <functional>
#include <vector>

namespace settle::physics {

/// Calls work(i) for every i in [0, n), each in a forked child, at most `jobs` (at least 1) at once, and done(i, record)
/// in this process in the order of i as the records come in. Every record has `width` doubles. Throws settle::Error
/// when a worker fails: work threw (its message), or the process died.
void runForked(size_t n, int jobs, size_t width, const std::function<std::vector<double>(size_t)>& work,
               const std::function<void(size_t, const std::vector<double>&)>& done);

}  // namespace settle::physics
