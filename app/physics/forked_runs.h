#pragma once
// Side by side simulations without threads. Bullet as Debian builds it is not thread-safe (no BT_THREADSAFE: its
// profiler and some caches are globals), so independent runs go to forked processes instead: each child inherits
// what was built before the fork (the scene's shapes, copy-on-write), runs every jobs-th item and sends a fixed-size
// record of doubles per item back through a pipe; the parent takes them in item order. Runs must not depend on each
// other (BulletScene::hold releases a fresh body each time, so its verdicts do not depend on the order).
#include <cstddef>
#include <functional>
#include <vector>

namespace settle::physics {

/// Calls work(i) for every i in [0, n) over `jobs` processes (1 or fewer: in this one), and done(i, record) in the
/// order of i as the records come in. Every record has `width` doubles. Throws settle::Error when a worker fails:
/// work threw (its message), or the process died.
void runForked(size_t n, int jobs, size_t width, const std::function<std::vector<double>(size_t)>& work,
               const std::function<void(size_t, const std::vector<double>&)>& done);

}  // namespace settle::physics
