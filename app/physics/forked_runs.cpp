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

// A child's life: its items in order, each as a status (1 ok, -1 failed: the message follows) and the record.
[[noreturn]] void worker(int fd, size_t first, size_t n, size_t step, size_t width,
                         const std::function<std::vector<double>(size_t)>& work) {
  for (size_t i = first; i < n; i += step) {
    std::string failure;
    std::vector<double> record;
    try {
      record = work(i);
      if (record.size() != width) failure = "a record of " + std::to_string(record.size()) + " values, not " +
                                            std::to_string(width);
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
    if (!ok || !failure.empty()) ::_exit(1);
  }
  ::_exit(0);  // no destructors, no atexit: the parent owns everything inherited
}

}  // namespace

void runForked(size_t n, int jobs, size_t width, const std::function<std::vector<double>(size_t)>& work,
               const std::function<void(size_t, const std::vector<double>&)>& done) {
  const size_t k = jobs < 1 ? 1 : std::min<size_t>(size_t(jobs), n);
  if (k <= 1) {
    for (size_t i = 0; i < n; ++i) done(i, work(i));
    return;
  }
  std::fflush(nullptr);  // else buffered output is written once by every child too
  std::vector<int> fds;
  std::vector<pid_t> pids;
  auto stop = [&](bool kill) {
    for (int fd : fds) ::close(fd);
    for (pid_t pid : pids) {
      if (kill) ::kill(pid, SIGKILL);
      int status = 0;
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
    }
    fds.clear(), pids.clear();
  };
  for (size_t c = 0; c < k; ++c) {
    int p[2];
    if (::pipe(p) != 0) {
      stop(true);
      throw Error(std::string("cannot start worker processes: ") + std::strerror(errno));
    }
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::close(p[0]);
      for (int fd : fds) ::close(fd);  // the earlier children's pipes
      worker(p[1], c, n, k, width, work);
    }
    ::close(p[1]);
    if (pid < 0) {
      ::close(p[0]);
      stop(true);
      throw Error(std::string("cannot start worker processes: ") + std::strerror(errno));
    }
    fds.push_back(p[0]);
    pids.push_back(pid);
  }
  try {
    std::vector<double> record(width);
    for (size_t i = 0; i < n; ++i) {
      const int fd = fds[i % k];
      double status = 0;
      if (!readAll(fd, &status, sizeof status)) throw Error("a worker process died (item " + std::to_string(i) + ")");
      if (status < 0) {
        size_t length = 0;
        std::string message;
        if (readAll(fd, &length, sizeof length) && length < (1u << 20)) {
          message.resize(length);
          if (!readAll(fd, message.data(), length)) message.clear();
        }
        throw Error(message.empty() ? "a worker process failed (item " + std::to_string(i) + ")" : message);
      }
      if (!readAll(fd, record.data(), width * sizeof(double)))
        throw Error("a worker process died (item " + std::to_string(i) + ")");
      done(i, record);
    }
  } catch (...) {
    stop(true);
    throw;
  }
  stop(false);
}

}  // namespace settle::physics
