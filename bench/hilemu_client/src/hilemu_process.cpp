#include "hil/bench/hilemu_client/hilemu_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <condition_variable>
#include <cstring>
#include <mutex>
#include <system_error>
#include <thread>
#include <utility>

namespace hil::bench::hilemu_client {
namespace {

using Clock = std::chrono::steady_clock;
using transport::Error;
using transport::ErrorCode;

class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  Fd(Fd&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  Fd& operator=(Fd&& other) noexcept {
    std::swap(fd_, other.fd_);
    return *this;
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() { reset(); }
  [[nodiscard]] int get() const { return fd_; }
  void reset() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_ = -1;
};

struct Pipe {
  Fd read;
  Fd write;
};

transport::Result<Pipe> make_pipe() {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    return Error{ErrorCode::kIo, std::string("cannot create a pipe to start hilemu: ") +
                                     std::strerror(errno)};
  }
  return Pipe{Fd(fds[0]), Fd(fds[1])};
}

std::string quoted_command_line(const std::filesystem::path& executable,
                                const std::vector<std::string>& arguments) {
  std::string line = executable.string();
  for (const std::string& argument : arguments) {
    const bool plain =
        !argument.empty() && argument.find_first_of(" \t'\"\\$") == std::string::npos;
    line += ' ';
    line += plain ? argument : "'" + argument + "'";
  }
  return line;
}

bool is_executable(const std::filesystem::path& path) {
  std::error_code ignored;
  return std::filesystem::is_regular_file(path, ignored) && ::access(path.c_str(), X_OK) == 0;
}

std::string signal_name(int number) {
  const char* abbreviation = ::sigabbrev_np(number);
  return abbreviation != nullptr ? std::string("SIG") + abbreviation : std::to_string(number);
}

HilemuExit exit_from_status(int status, bool killed) {
  HilemuExit exit;
  if (WIFEXITED(status)) exit.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) exit.signal = WTERMSIG(status);
  exit.killed = killed;
  return exit;
}

// The child between fork and exec: only async-signal-safe calls. An exec failure's errno goes
// back through `status_fd`, which exec closes on success.
[[noreturn]] void exec_child(pid_t parent, int stdin_fd, int stdout_fd, int stderr_fd,
                             int status_fd, char* const* argv) {
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (::getppid() != parent) ::_exit(127);  // the bench died before prctl took effect
  if ((stdin_fd >= 0 && ::dup2(stdin_fd, STDIN_FILENO) < 0) ||
      ::dup2(stdout_fd, STDOUT_FILENO) < 0 || ::dup2(stderr_fd, STDERR_FILENO) < 0) {
    const int error = errno;
    (void)!::write(status_fd, &error, sizeof error);
    ::_exit(127);
  }
  ::execv(argv[0], argv);
  const int error = errno;
  (void)!::write(status_fd, &error, sizeof error);
  ::_exit(127);
}

}  // namespace

std::string HilemuExit::describe() const {
  std::string text;
  if (exit_code) text = "exit status " + std::to_string(*exit_code);
  if (signal) text = "killed by signal " + signal_name(*signal);
  if (killed) text += " (it ignored SIGTERM: SIGKILL was sent)";
  return text;
}

transport::Result<std::filesystem::path> find_hilemu() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) {
    return Error{ErrorCode::kIo, "cannot tell where this executable is (/proc/self/exe: " +
                                     error.message() + "); pass --hilemu PATH"};
  }
  const std::filesystem::path candidate = (self.parent_path() / "hilemu").lexically_normal();
  if (is_executable(candidate)) return candidate;
  return Error{ErrorCode::kDeviceMissing,
               "no hilemu executable found next to " + self.string() + " (looked at " +
                   candidate.string() + "); build the hilemu target or pass --hilemu PATH"};
}

std::vector<std::string> serve_arguments(const transport::LinkSpec& link,
                                         const std::string& plant_file, std::uint64_t seed) {
  return {"--link", transport::to_string(link), "--plant", plant_file, "--seed",
          std::to_string(seed)};
}

struct HilemuProcess::State {
  pid_t pid = -1;
  std::string command_line;
  std::chrono::milliseconds stop_timeout{0};
  std::optional<HilemuExit> exit;

  Fd stdout_fd;
  Fd stderr_fd;
  Fd stdin_fd;  // the bench's end of the control channel's input, when there is one
  bool keep_stdout = false;
  std::thread drain;

  mutable std::mutex mutex;
  std::condition_variable changed;
  std::optional<std::string> device;  // the first stdout line, once complete
  std::string first_line_so_far;
  bool stdout_closed = false;
  std::string stderr_text;  // bounded to twice the tail, cut when shown
  bool stderr_trimmed = false;  // its start was dropped, so its first line is partial
  std::string stdout_rest;  // control records not yet taken; the bench takes them every tick

  ~State() {
    if (drain.joinable()) drain.join();
  }

  void take_stdout(const char* bytes, std::size_t size) {
    std::size_t i = 0;
    for (; i < size && !device; ++i) {
      if (bytes[i] == '\n') {
        device = std::move(first_line_so_far);
      } else {
        first_line_so_far.push_back(bytes[i]);
      }
    }
    // Without a control channel hilemu prints nothing else; anything more is not ours to keep.
    if (keep_stdout) stdout_rest.append(bytes + i, size - i);
  }

  transport::Status write_stdin(std::string_view text) {
    if (stdin_fd.get() < 0) {
      return Error{ErrorCode::kIo, "hilemu was started without a control channel: " + command_line};
    }
    const auto deadline = Clock::now() + std::chrono::milliseconds(200);
    while (!text.empty()) {
      // A socket, not a pipe, so a hilemu that is gone is an error here instead of a SIGPIPE.
      const ssize_t n = ::send(stdin_fd.get(), text.data(), text.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
      if (n > 0) {
        text.remove_prefix(static_cast<std::size_t>(n));
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK) && Clock::now() < deadline) {
        pollfd writable{stdin_fd.get(), POLLOUT, 0};
        ::poll(&writable, 1, 10);
        continue;
      }
      const bool stuck = n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK);
      return Error{stuck ? ErrorCode::kTimeout : ErrorCode::kPeerClosed,
                   std::string("cannot write to the control channel of ") + command_line + ": " +
                       (stuck ? "hilemu has not read its input for 200 ms" : std::strerror(errno)) +
                       failure_detail()};
    }
    return transport::Done{};
  }

  void take_stderr(const char* bytes, std::size_t size) {
    stderr_text.append(bytes, size);
    if (stderr_text.size() > 2 * kStderrTailBytes) {
      stderr_text.erase(0, stderr_text.size() - kStderrTailBytes);
      stderr_trimmed = true;
    }
  }

  // Runs on `drain` until both pipes reach end of file, i.e. until hilemu has exited.
  void drain_pipes() {
    std::array<pollfd, 2> watched{pollfd{stdout_fd.get(), POLLIN, 0},
                                  pollfd{stderr_fd.get(), POLLIN, 0}};
    std::array<char, 1024> buffer{};
    while (watched[0].fd >= 0 || watched[1].fd >= 0) {
      if (::poll(watched.data(), watched.size(), -1) < 0) {
        if (errno == EINTR) continue;
        break;
      }
      for (std::size_t i = 0; i < watched.size(); ++i) {
        if (watched[i].fd < 0 || watched[i].revents == 0) continue;
        const ssize_t n = ::read(watched[i].fd, buffer.data(), buffer.size());
        if (n < 0 && errno == EINTR) continue;
        const std::lock_guard lock(mutex);
        if (n <= 0) {
          watched[i].fd = -1;
          stdout_closed |= i == 0;
        } else if (i == 0) {
          take_stdout(buffer.data(), static_cast<std::size_t>(n));
        } else {
          take_stderr(buffer.data(), static_cast<std::size_t>(n));
        }
        changed.notify_all();
      }
    }
    const std::lock_guard lock(mutex);
    stdout_closed = true;
    changed.notify_all();
  }

  std::optional<HilemuExit> reap(int options, bool killed) {
    if (exit) return exit;
    int status = 0;
    pid_t waited = 0;
    do {
      waited = ::waitpid(pid, &status, options);
    } while (waited < 0 && errno == EINTR);
    if (waited != pid) return std::nullopt;
    exit = exit_from_status(status, killed);
    if (drain.joinable()) drain.join();  // its pipes are at end of file now
    return exit;
  }

  HilemuExit stop() {
    if (auto done = reap(WNOHANG, false)) return *done;
    ::kill(pid, SIGTERM);
    const auto deadline = Clock::now() + stop_timeout;
    while (Clock::now() < deadline) {
      if (auto done = reap(WNOHANG, false)) return *done;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ::kill(pid, SIGKILL);
    return *reap(0, true);
  }

  std::string tail() const {
    const std::lock_guard lock(mutex);
    if (stderr_text.size() <= kStderrTailBytes && !stderr_trimmed) return stderr_text;
    std::string cut = stderr_text.substr(stderr_text.size() - std::min(stderr_text.size(),
                                                                       kStderrTailBytes));
    const auto newline = cut.find('\n');
    return newline == std::string::npos ? cut : cut.substr(newline + 1);
  }

  // Ready (the first line arrived), or the error saying why not.
  transport::Status wait_ready(std::chrono::milliseconds timeout) {
    const auto deadline = Clock::now() + timeout;
    std::unique_lock lock(mutex);
    changed.wait_until(lock, deadline, [this] { return device.has_value() || stdout_closed; });
    if (device) return transport::Done{};
    const bool closed = stdout_closed;
    lock.unlock();
    if (!closed) {
      const HilemuExit ended = stop();
      return Error{ErrorCode::kTimeout,
                   "hilemu did not print the device it serves within " +
                       std::to_string(timeout.count()) + " ms (stopped it: " + ended.describe() +
                       "): " + command_line + failure_detail()};
    }
    const HilemuExit ended = stop();
    return Error{ErrorCode::kPeerClosed, "hilemu ended before it was ready (" + ended.describe() +
                                             "): " + command_line + failure_detail()};
  }

  std::string failure_detail() const {
    const std::string text = tail();
    if (text.empty()) return "\n(hilemu wrote nothing to its standard error)";
    return "\nhilemu's standard error:\n" + text;
  }
};

transport::Result<HilemuProcess> HilemuProcess::start(const HilemuOptions& options) {
  std::filesystem::path executable = options.executable;
  if (executable.empty()) {
    auto found = find_hilemu();
    if (!found) return found.error();
    executable = std::move(found).value();
  } else if (!is_executable(executable)) {
    return Error{ErrorCode::kDeviceMissing,
                 "hilemu: " + executable.string() +
                     " is not an executable file; build the hilemu target or give its path"};
  }
  auto out = make_pipe();
  auto err = make_pipe();
  auto exec_status = make_pipe();
  Fd stdin_child;
  Fd stdin_bench;
  if (options.control_channel) {
    int pair[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, pair) != 0) {
      return Error{ErrorCode::kIo, std::string("cannot create hilemu's control channel: ") +
                                       std::strerror(errno)};
    }
    stdin_child = Fd(pair[0]);
    stdin_bench = Fd(pair[1]);
  }
  if (!out) return out.error();
  if (!err) return err.error();
  if (!exec_status) return exec_status.error();

  std::vector<std::string> argv_storage{executable.string()};
  argv_storage.insert(argv_storage.end(), options.arguments.begin(), options.arguments.end());
  std::vector<char*> argv;
  for (std::string& argument : argv_storage) argv.push_back(argument.data());
  argv.push_back(nullptr);

  auto state = std::make_unique<State>();
  state->command_line = quoted_command_line(executable, options.arguments);
  state->stop_timeout = options.stop_timeout;
  const pid_t parent = ::getpid();
  state->pid = ::fork();
  if (state->pid < 0) {
    return Error{ErrorCode::kIo, "cannot start " + state->command_line + ": fork: " +
                                     std::strerror(errno)};
  }
  if (state->pid == 0) {
    exec_child(parent, stdin_child.get(), out->write.get(), err->write.get(),
               exec_status->write.get(), argv.data());
  }
  stdin_child.reset();
  out->write.reset();
  err->write.reset();
  exec_status->write.reset();

  int exec_errno = 0;
  ssize_t got = 0;
  do {
    got = ::read(exec_status->read.get(), &exec_errno, sizeof exec_errno);
  } while (got < 0 && errno == EINTR);
  if (got == static_cast<ssize_t>(sizeof exec_errno)) {
    state->reap(0, false);
    return Error{ErrorCode::kIo,
                 "cannot execute " + state->command_line + ": " + std::strerror(exec_errno)};
  }

  state->stdout_fd = std::move(out->read);
  state->stderr_fd = std::move(err->read);
  state->stdin_fd = std::move(stdin_bench);
  state->keep_stdout = options.control_channel;
  State* raw = state.get();
  state->drain = std::thread([raw] { raw->drain_pipes(); });
  if (auto ready = state->wait_ready(options.ready_timeout); !ready) return ready.error();
  return HilemuProcess(std::move(state));
}

HilemuProcess::HilemuProcess(std::unique_ptr<State> state) : state_(std::move(state)) {}
HilemuProcess::HilemuProcess(HilemuProcess&&) noexcept = default;
HilemuProcess& HilemuProcess::operator=(HilemuProcess&& other) noexcept {
  if (this != &other) {
    if (state_) state_->stop();
    state_ = std::move(other.state_);
  }
  return *this;
}

HilemuProcess::~HilemuProcess() {
  if (state_) state_->stop();
}

const std::string& HilemuProcess::device() const { return *state_->device; }
pid_t HilemuProcess::pid() const { return state_->pid; }
const std::string& HilemuProcess::command_line() const { return state_->command_line; }
std::optional<HilemuExit> HilemuProcess::poll_exit() { return state_->reap(WNOHANG, false); }
HilemuExit HilemuProcess::stop() { return state_->stop(); }
std::string HilemuProcess::stderr_tail() const { return state_->tail(); }

std::string HilemuProcess::take_stdout() {
  const std::lock_guard lock(state_->mutex);
  return std::exchange(state_->stdout_rest, std::string());
}

transport::Status HilemuProcess::write_stdin(std::string_view text) { return state_->write_stdin(text); }

}  // namespace hil::bench::hilemu_client
