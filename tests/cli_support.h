#pragma once
// Running the settle binary (or any command line) from a test: exit code, standard output and standard error.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace settle::test {

struct CliOutcome {
  int code = -1;
  std::string out, err;
};

/// Runs a command line; stderr goes through a file unique to this process and call.
inline CliOutcome runCommand(const std::string& line) {
  static std::atomic<int> calls{0};
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("settle_cli_" + std::to_string(::getpid()) + "_" + std::to_string(calls++));
  std::filesystem::create_directories(dir);
  const std::string err_file = (dir / "stderr.txt").string();
  CliOutcome r;
  FILE* pipe = popen((line + " 2>" + err_file).c_str(), "r");
  if (pipe) {
    std::array<char, 4096> buf;
    size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
    const int status = pclose(pipe);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream e(err_file);
    r.err.assign(std::istreambuf_iterator<char>(e), {});
  }
  std::filesystem::remove_all(dir);
  return r;
}

/// Runs `settle ARGS` (SETTLE_BINARY).
inline CliOutcome runSettle(const std::string& args) { return runCommand(std::string(SETTLE_BINARY) + " " + args); }

}  // namespace settle::test
