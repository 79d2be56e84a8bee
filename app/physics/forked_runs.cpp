#include "physics/forked_runs.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "settle/error.h"

namespace settle::physics {
namespace {

bool writeAll(int fd, const void* data, size_t bytes) {
  const char* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const ssize_t k = ::write(fd, p, bytes);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k, bytes -= size_t(k);
  }
  return true;
}

bool readAll(int fd, void* data, size_t bytes) {
  char* p = static_cast<char*>(data);
  while (bytes > 0) {
    const ssize_t k = ::read(fd, p, bytes);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k, bytes -= size_t(k);
  }
  return true;
}

// A child's life: one item, sent as a status (1 ok, -1 failed: the message follows) and the record.
[[noreturn]] void worker(int fd, size_t i, size_t width, const std::function<std::vector<double>(size_t)>& work) {
  std::string failure;
  std::vector<double> record;
  try {
    record = work(i);
    if (record.size() != width)
      failure = "a record of " + std::to_string(record.size()) + " values, not " + std::to_string(width);
  } catch (const std::exception& e) {
    failure = e.what();
  }
  const double status = failure.empty() ? 1 : -1;
  bool ok = writeAll(fd, &status, sizeof status);
  if (failure.empty()) {
    ok = ok && writeAll(fd, record.data(), width * sizeof(double));
  } else {
    const size_t length = failure.size();
    ok = ok && writeAll(fd, &length, sizeof length) && writeAll(fd, failure.data(), length);
  }
  ::_exit(ok && failure.empty() ? 0 : 1);  // no destructors, no atexit: the parent owns everything inherited
}

struct Child {
  pid_t pid = -1;
  int fd = -1;
};

void reap(Child& c, bool kill) {
  if (c.fd >= 0) ::close(c.fd);
  if (c.pid > 0) {
    if (kill) ::kill(c.pid, SIGKILL);
    int status = 0;
    while (::waitpid(c.pid, &status, 0) < 0 && errno == EINTR) {
    }
  }
  c = Child{};
}

Child start(size_t i, size_t width, const std::function<std::vector<double>(size_t)>& work,
            const std::vector<Child>& running) {
  int p[2];
  if (::pipe(p) != 0) throw Error(std::string("cannot start a worker process: ") + std::strerror(errno));
  std::fflush(nullptr);  // else buffered output is written again by the child
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(p[0]);
    for (const Child& c : running)
      if (c.fd >= 0) ::close(c.fd);  // the other children's pipes
    worker(p[1], i, width, work);
  }
  ::close(p[1]);
  if (pid < 0) {
    ::close(p[0]);
    throw Error(std::string("cannot start a worker process: ") + std::strerror(errno));
  }
  return {pid, p[0]};
}

}  // namespace

void runForked(size_t n, int jobs, size_t width, const std::function<std::vector<double>(size_t)>& work,
               const std::function<void(size_t, const std::vector<double>&)>& done) {
  const size_t k = std::max<size_t>(1, std::min<size_t>(jobs < 1 ? 1 : size_t(jobs), n));
  std::vector<Child> slots(k);  // item i runs in slot i % k
  try {
    for (size_t i = 0; i < std::min(k, n); ++i) slots[i] = start(i, width, work, slots);
    std::vector<double> record(width);
    for (size_t i = 0; i < n; ++i) {
      Child& c = slots[i % k];
      double status = 0;
      if (!readAll(c.fd, &status, sizeof status)) throw Error("a worker process died (item " + std::to_string(i) + ")");
      if (status < 0) {
        size_t length = 0;
        std::string message;
        if (readAll(c.fd, &length, sizeof length) && length < (1u << 20)) {
          message.resize(length);
          if (!readAll(c.fd, message.data(), length)) message.clear();
        }
        throw Error(message.empty() ? "a worker process failed (item " + std::to_string(i) + ")" : message);
      }
      if (!readAll(c.fd, record.data(), width * sizeof(double)))
        throw Error("a worker process died (item " + std::to_string(i) + ")");
      reap(c, false);
      if (i + k < n) c = start(i + k, width, work, slots);
      done(i, record);
    }
  } catch (...) {
    for (Child& c : slots) reap(c, true);
    throw;
  }
}

}  // namespace settle::physics
