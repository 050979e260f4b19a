#pragma once
/// @file A ROS master of the test's own: rosmaster on a free port, ROS_MASTER_URI pointing at it,
/// logs in a temporary folder, stopped when the object goes. No global ROS state, no fixed port,
/// so suites run in parallel with each other and with a ROS installation in use.

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>

namespace strata::ros::test {

/// A TCP port nobody listens on now (the kernel's pick for port 0).
inline int free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof(a);
  if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    if (fd >= 0) ::close(fd);
    throw std::runtime_error("no free TCP port on 127.0.0.1");
  }
  const int port = ntohs(a.sin_port);
  ::close(fd);
  return port;
}

inline bool accepts_connections(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<uint16_t>(port));
  const bool ok = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)) == 0;
  ::close(fd);
  return ok;
}

class RosMaster {
 public:
  RosMaster() {
    const std::string tag = std::to_string(::getpid()) + "_" + std::to_string(free_port());
    home_ = std::filesystem::temp_directory_path() / ("strata_ros_" + tag);
    std::filesystem::create_directories(home_);
    for (int attempt = 0; attempt < 5 && pid_ <= 0; ++attempt) {
      port_ = free_port();
      uri_ = "http://127.0.0.1:" + std::to_string(port_);
      ::setenv("ROS_MASTER_URI", uri_.c_str(), 1);
      ::setenv("ROS_IP", "127.0.0.1", 1);
      ::setenv("ROS_HOME", home_.c_str(), 1);
      ::setenv("ROS_LOG_DIR", (home_ / "log").c_str(), 1);
      const std::string port = std::to_string(port_);
      const std::string log = (home_ / "master.log").string();
      const pid_t pid = ::fork();
      if (pid == 0) {
        // Only async-signal-safe calls between fork and exec.
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
          ::dup2(fd, 1);
          ::dup2(fd, 2);
        }
        ::execlp("rosmaster", "rosmaster", "--core", "-p", port.c_str(), "-w", "2", nullptr);
        std::_Exit(127);
      }
      const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);
      while (std::chrono::steady_clock::now() < deadline) {
        int status = 0;
        if (::waitpid(pid, &status, WNOHANG) == pid) break;  // died: the port was taken
        if (accepts_connections(port_)) {
          pid_ = pid;
          break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      if (pid_ <= 0) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, nullptr, 0);
      }
    }
    if (pid_ <= 0) throw std::runtime_error("rosmaster did not start (see " + home_.string() + ")");
  }
  ~RosMaster() {
    ::kill(pid_, SIGTERM);
    int status = 0;
    for (int i = 0; i < 100 && ::waitpid(pid_, &status, WNOHANG) == 0; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, &status, WNOHANG);
    std::error_code ec;
    std::filesystem::remove_all(home_, ec);
  }
  RosMaster(const RosMaster&) = delete;
  RosMaster& operator=(const RosMaster&) = delete;

  const std::string& uri() const { return uri_; }
  int port() const { return port_; }
  const std::filesystem::path& home() const { return home_; }

 private:
  pid_t pid_ = -1;
  int port_ = 0;
  std::string uri_;
  std::filesystem::path home_;
};

}  // namespace strata::ros::test
