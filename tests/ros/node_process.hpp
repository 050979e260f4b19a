#pragma once
/// @file A ROS node run as a child process of a test: started with command-line arguments
/// (`__name:=`, `__ns:=`, `_param:=value`), its stdout and stderr in a log file, stopped (SIGINT,
/// then SIGKILL) when the object goes, so that no test leaves a node behind.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace strata::ros::test {

class NodeProcess {
 public:
  NodeProcess(const std::string& executable, const std::vector<std::string>& args,
              std::filesystem::path log)
      : log_(std::move(log)) {
    std::vector<char*> argv;
    std::vector<std::string> all{executable};
    all.insert(all.end(), args.begin(), args.end());
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      // Only async-signal-safe calls between fork and exec: the test has ROS threads running.
      const int fd = ::open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) {
        ::dup2(fd, 1);
        ::dup2(fd, 2);
      }
      ::execv(executable.c_str(), argv.data());
      std::_Exit(127);
    }
  }
  ~NodeProcess() { stop(); }
  NodeProcess(const NodeProcess&) = delete;
  NodeProcess& operator=(const NodeProcess&) = delete;

  /// The exit code once it has exited within `timeout` (128 + n for signal n), else nullopt.
  std::optional<int> wait_exit(std::chrono::milliseconds timeout) {
    if (status_) return status_;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    do {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        return status_;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    } while (std::chrono::steady_clock::now() < deadline);
    return std::nullopt;
  }

  /// Stops it as Ctrl-C would, killing it when it does not end within 5 s; the exit code.
  int stop() {
    if (status_) return *status_;
    ::kill(pid_, SIGINT);
    if (const auto code = wait_exit(std::chrono::seconds(5))) return *code;
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    status_ = 128 + SIGKILL;
    return *status_;
  }

  /// Its output so far.
  std::string log() const {
    std::ifstream in(log_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  std::filesystem::path log_;
  pid_t pid_ = -1;
  std::optional<int> status_;
};

}  // namespace strata::ros::test
