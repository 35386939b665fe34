#pragma once
// Starts hilemu (or another executable, such as qemu-system-arm) as a child process, reads the
// line it prints first, stops it with a signal and reports its exit status.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

extern char** environ;

namespace hil::test {

class HilemuProcess {
 public:
  explicit HilemuProcess(const std::vector<std::string>& arguments)
      : HilemuProcess(HILEMU_EXE, arguments) {}

  HilemuProcess(const std::string& executable, const std::vector<std::string>& arguments) {
    int out[2];
    int err[2];
    if (::pipe(out) != 0 || ::pipe(err) != 0) {
      return;
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions, err[1], STDERR_FILENO);
    posix_spawn_file_actions_addclose(&actions, out[0]);
    posix_spawn_file_actions_addclose(&actions, err[0]);
    std::vector<std::string> argv_storage{executable};
    argv_storage.insert(argv_storage.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (auto& argument : argv_storage) {
      argv.push_back(argument.data());
    }
    argv.push_back(nullptr);
    if (posix_spawnp(&pid_, argv[0], &actions, nullptr, argv.data(), environ) != 0) {
      pid_ = -1;
    }
    posix_spawn_file_actions_destroy(&actions);
    ::close(out[1]);
    ::close(err[1]);
    stdout_fd_ = out[0];
    stderr_fd_ = err[0];
  }

  ~HilemuProcess() {
    if (pid_ > 0 && !status_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    ::close(stdout_fd_);
    ::close(stderr_fd_);
  }

  bool started() const { return pid_ > 0; }

  // The first stdout line, or nothing if none arrives within the timeout.
  std::optional<std::string> first_line(std::chrono::milliseconds timeout) {
    std::string line;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      pollfd watched{stdout_fd_, POLLIN, 0};
      if (::poll(&watched, 1, 50) <= 0) {
        continue;
      }
      char c = 0;
      if (::read(stdout_fd_, &c, 1) != 1) {
        return std::nullopt;
      }
      if (c == '\n') {
        return line;
      }
      line.push_back(c);
    }
    return std::nullopt;
  }

  // Sends the signal and waits for the exit; nothing if it does not exit within the timeout.
  std::optional<int> stop(int signal_number, std::chrono::milliseconds timeout) {
    ::kill(pid_, signal_number);
    return wait_exit(timeout);
  }

  std::optional<int> wait_exit(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        return status_;
      }
      ::usleep(10000);
    }
    return std::nullopt;
  }

  std::string stderr_text() {
    std::string text;
    ::fcntl(stderr_fd_, F_SETFL, O_NONBLOCK);
    char buffer[256];
    ssize_t n = 0;
    while ((n = ::read(stderr_fd_, buffer, sizeof buffer)) > 0) {
      text.append(buffer, static_cast<std::size_t>(n));
    }
    return text;
  }

 private:
  pid_t pid_ = -1;
  int stdout_fd_ = -1;
  int stderr_fd_ = -1;
  std::optional<int> status_;
};

}  // namespace hil::test
