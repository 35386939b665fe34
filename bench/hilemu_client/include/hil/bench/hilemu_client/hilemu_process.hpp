#pragma once
// hilemu as a child process of the bench: found next to hilbench (or given), started with its
// arguments, ready once it prints the first line of stdout (the pty slave path, the serial
// device or the CAN interface it serves), stopped with SIGTERM and, after a bound, SIGKILL.
// Its standard error is collected all along (a thread drains the pipe, so hilemu never blocks
// on it) and its tail goes into every error message, because that is where hilemu says why.
//
// The child gets SIGTERM when the thread that started it exits, so a crashed bench leaves no
// emulator serving a pty or flooding a CAN bus.
#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hil/transport/link_spec.hpp"
#include "hil/transport/result.hpp"

namespace hil::bench::hilemu_client {

// Where hilemu is looked for when no path is given: next to the running executable (bin/ of an
// installed tree and of the build tree alike). The error names the place tried and --hilemu PATH.
[[nodiscard]] transport::Result<std::filesystem::path> find_hilemu();

// The start of every hilemu command line the bench writes: serve `link` with the robot of
// `plant_file` under `seed` (`--link`, `--plant`, `--seed`; docs/command-line.md). Callers
// append what else they need.
[[nodiscard]] std::vector<std::string> serve_arguments(const transport::LinkSpec& link,
                                                       const std::string& plant_file,
                                                       std::uint64_t seed);

struct HilemuOptions {
  // Empty: find_hilemu().
  std::filesystem::path executable;
  // hilemu's own command line, e.g. serve_arguments(...).
  std::vector<std::string> arguments;
  // Loading the plant and building the Box2D world takes well under a second natively, a few
  // inside User-Mode Linux on a loaded machine.
  std::chrono::milliseconds ready_timeout{10000};
  // hilemu stops within one of its 10 ms waits after SIGTERM; the bound covers a loaded machine.
  std::chrono::milliseconds stop_timeout{3000};
  // For `hilemu --control stdio`: its stdin becomes a socket the bench writes (write_stdin) and
  // what it prints after the first line is kept for take_stdout(). Without it hilemu's stdin is
  // the bench's and its further stdout is discarded.
  bool control_channel = false;
};

struct HilemuExit {
  std::optional<int> exit_code;   // when it exited
  std::optional<int> signal;      // when a signal ended it
  bool killed = false;            // SIGTERM was not enough within stop_timeout: SIGKILL was sent
  // hilemu's own contract: 0 after SIGTERM/SIGINT.
  [[nodiscard]] bool clean() const { return exit_code == 0 && !killed; }
  // "exit status 2", "killed by signal 9 (SIGKILL after 3000 ms)"...
  [[nodiscard]] std::string describe() const;
};

class HilemuProcess {
 public:
  // Spawns hilemu and waits until it is ready or has failed; the error says which, with the
  // command line and the tail of hilemu's standard error.
  [[nodiscard]] static transport::Result<HilemuProcess> start(const HilemuOptions& options);

  HilemuProcess(HilemuProcess&&) noexcept;
  HilemuProcess& operator=(HilemuProcess&&) noexcept;
  HilemuProcess(const HilemuProcess&) = delete;
  HilemuProcess& operator=(const HilemuProcess&) = delete;
  // Stops a process still running (SIGTERM, then SIGKILL after stop_timeout).
  ~HilemuProcess();

  // hilemu's first stdout line: what clients connect to.
  [[nodiscard]] const std::string& device() const;
  [[nodiscard]] pid_t pid() const;
  // The command line as a shell would show it, for messages.
  [[nodiscard]] const std::string& command_line() const;

  // Its exit, if it has exited (it is reaped); nothing while it runs.
  [[nodiscard]] std::optional<HilemuExit> poll_exit();
  // SIGTERM, wait up to stop_timeout, then SIGKILL; the exit it came to. Idempotent.
  HilemuExit stop();

  // With control_channel: what hilemu printed after its first line since the last call.
  [[nodiscard]] std::string take_stdout();
  // With control_channel: all of `text` to hilemu's stdin within 200 ms, or why not (hilemu
  // exited or stopped reading).
  transport::Status write_stdin(std::string_view text);

  // The last kStderrTailBytes of its standard error so far, whole lines only where it was cut.
  [[nodiscard]] std::string stderr_tail() const;
  static constexpr std::size_t kStderrTailBytes = 4096;

 private:
  struct State;
  explicit HilemuProcess(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace hil::bench::hilemu_client
