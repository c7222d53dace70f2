#pragma once
// Test harness for the simserver-lite executable: a child process with its stdout
// on a pipe, and the parser of its "agent port N monitor port M" line.
// SIMSERVER_LITE_EXE (the executable's path) is defined by tests/server/CMakeLists.txt.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <optional>
#include <regex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace rc3d::sim::server::test {

/// A child process running simserver-lite with its stdout on a pipe (stderr is
/// inherited, so the server's log shows in the test output). Killed (SIGKILL) on
/// destruction if still running.
class Process {
 public:
  explicit Process(std::vector<std::string> args, std::string exe = SIMSERVER_LITE_EXE)
      : exe_(std::move(exe)), args_(std::move(args)) {
    // argv is built before fork(): the child only calls async-signal-safe functions.
    std::vector<char*> argv;
    argv.push_back(exe_.data());
    for (auto& a : args_) argv.push_back(a.data());
    argv.push_back(nullptr);
    int out[2];
    if (::pipe(out) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(out[1], STDOUT_FILENO);
      ::close(out[0]);
      ::close(out[1]);
      ::execv(exe_.c_str(), argv.data());
      ::_exit(127);
    }
    ::close(out[1]);
    stdout_ = ::fdopen(out[0], "r");
  }
  ~Process() {
    if (pid_ > 0 && !exited_) {
      ::kill(pid_, SIGKILL);
      wait(std::chrono::seconds(2));
    }
    if (stdout_) std::fclose(stdout_);
  }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  /// One line of stdout (blocking); empty at end of file.
  std::string line() {
    char buffer[4096];
    if (!stdout_ || !std::fgets(buffer, sizeof buffer, stdout_)) return {};
    return buffer;
  }
  /// All of stdout until the process closes it.
  std::string rest() {
    std::string all;
    for (std::string l = line(); !l.empty(); l = line()) all += l;
    return all;
  }
  void signal(int sig) { ::kill(pid_, sig); }
  /// Exit code (128 + signal if killed), or nullopt if still running after `timeout`.
  std::optional<int> wait(std::chrono::milliseconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return std::nullopt;
  }

 private:
  std::string exe_;
  std::vector<std::string> args_;
  pid_t pid_ = -1;
  FILE* stdout_ = nullptr;
  bool exited_ = false;
};

/// Agent and monitor port from the executable's ports line, nullopt if it is not one.
inline std::optional<std::pair<int, int>> ports_of(const std::string& line) {
  std::smatch m;
  if (!std::regex_search(line, m,
                         std::regex(R"(^simserver-lite: agent port (\d+) monitor port (\d+)\n?$)")))
    return std::nullopt;
  return std::make_pair(std::stoi(m[1]), std::stoi(m[2]));
}

}  // namespace rc3d::sim::server::test
