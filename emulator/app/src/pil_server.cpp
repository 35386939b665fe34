#include "pil_server.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <iostream>
#include <thread>

#include "pil_plant.hpp"

namespace hil::emulator::app {
namespace {

namespace ex = firmware::exchange;
using Clock = std::chrono::steady_clock;

// Closer than this to its time, an advance is held inside the exchange (QEMU frozen) rather
// than answered "wait": a sleep in the guest costs more than that in wake-up latency.
constexpr std::uint64_t kHoldInExchangeUs = 200;
// Simulated time may trail the wall clock by this much before hilemu gives real time up, as
// hilemu's own loop does: ten telemetry periods.
constexpr std::uint64_t kMaxLagUs = 50'000;
// Bound of one wait for a request, so a stop and the control channel are noticed.
constexpr int kPollMs = 10;
// How long hilemu waits awake for the image's next request before it sleeps on the FIFO.
constexpr std::int64_t kSpinUs = 300;

class Fifos {
 public:
  explicit Fifos(std::string directory) : directory_(std::move(directory)) {}
  Fifos(const Fifos&) = delete;
  Fifos& operator=(const Fifos&) = delete;
  ~Fifos() {
    if (to_plant_ >= 0) ::close(to_plant_);
    if (to_firmware_ >= 0) ::close(to_firmware_);
    ::unlink(path("to_plant").c_str());
    ::unlink(path("to_firmware").c_str());
  }

  std::string create() {
    for (const char* name : {"to_plant", "to_firmware"}) {
      if (::mkfifo(path(name).c_str(), 0600) != 0) {
        return "cannot create the FIFO " + path(name) + ": " + std::strerror(errno) +
               "; --pil-channel must name an existing directory without such files";
      }
    }
    // Non-blocking for reading: no writer yet is no error. Read-write for the replies: the open
    // never waits for the image, which opens its end when it boots.
    to_plant_ = ::open(path("to_plant").c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    to_firmware_ = ::open(path("to_firmware").c_str(), O_RDWR | O_CLOEXEC);
    if (to_plant_ < 0 || to_firmware_ < 0) {
      return "cannot open the FIFOs in " + directory_ + ": " + std::strerror(errno);
    }
    return {};
  }

  enum class Read { kRequest, kNothing, kClosed };
  Read read(ex::RequestBytes& bytes) {
    pollfd waiting{to_plant_, POLLIN, 0};
    // The image asks again within microseconds unless it sleeps: waiting for it awake saves a
    // wake-up per exchange, which QEMU spends frozen, unable to receive on USART1.
    const auto spin_until = Clock::now() + std::chrono::microseconds(kSpinUs);
    while (::poll(&waiting, 1, 0) == 0 && Clock::now() < spin_until) {
      std::this_thread::yield();
    }
    if (waiting.revents == 0 && ::poll(&waiting, 1, kPollMs) <= 0) {
      return Read::kNothing;
    }
    if ((waiting.revents & POLLIN) == 0) {
      return (waiting.revents & POLLHUP) != 0 ? Read::kClosed : Read::kNothing;
    }
    std::size_t got = 0;
    while (got < bytes.size()) {
      const ssize_t n = ::read(to_plant_, bytes.data() + got, bytes.size() - got);
      if (n > 0) {
        got += static_cast<std::size_t>(n);
      } else if (n == 0) {
        return Read::kClosed;
      } else if (errno == EAGAIN) {
        ::poll(&waiting, 1, kPollMs);
      } else if (errno != EINTR) {
        return Read::kClosed;
      }
    }
    return Read::kRequest;
  }

  bool write(const ex::ReplyBytes& bytes) {
    // Far below PIPE_BUF: the pipe takes the reply whole.
    return ::write(to_firmware_, bytes.data(), bytes.size()) == static_cast<ssize_t>(bytes.size());
  }

 private:
  std::string path(const char* name) const { return directory_ + "/" + name; }
  std::string directory_;
  int to_plant_ = -1;
  int to_firmware_ = -1;
};

void report_cost(const FirmwareCost& cost) {
  if (cost.events == 0) return;
  std::cerr << "hilemu: firmware cost on the chip: " << cost.events << " events, "
            << cost.instructions / cost.events << " instructions per event on average (worst "
            << cost.max_per_event << "), "
            << (cost.milliseconds > 0 ? cost.instructions / cost.milliseconds : 0)
            << " per simulated ms (worst " << cost.max_per_ms << ")\n";
}

}  // namespace

int serve_pil(const PilOptions& options, const PlantConfig& plant_config, ControlChannel* control,
              const volatile int& stop_requested) {
  Fifos fifos(options.directory);
  if (const std::string error = fifos.create(); !error.empty()) {
    std::cerr << "hilemu: " << error << '\n';
    return 2;
  }
  PilPlant plant(plant_config, options.seed, options.firmware);
  std::cout << options.directory << std::endl;  // the first line: QEMU may start now

  Clock::time_point start{};
  bool started = false;
  std::uint64_t slipped_us = 0;
  std::uint64_t next_cost_us = 1'000'000;
  int status = 0;
  while (stop_requested == 0) {
    ex::RequestBytes bytes{};
    const Fifos::Read got = fifos.read(bytes);
    if (got == Fifos::Read::kClosed) {
      std::cerr << "hilemu: the firmware image closed the plant channel; stopping\n";
      break;
    }
    if (got == Fifos::Read::kNothing) {
      if (control != nullptr && !control->receive(plant)) {
        std::cerr << "hilemu: the controller closed the control channel; stopping\n";
        break;
      }
      continue;
    }
    ex::Request request;
    if (!ex::decode(bytes, request) ||
        (request.op == ex::Op::kHello && request.magic != ex::kMagic)) {
      std::cerr << "hilemu: the firmware image sent a record that is not a plant-channel request "
                   "of this build; rebuild the image and hilemu together\n";
      status = 1;
      break;
    }
    if (request.op != ex::Op::kAdvance) {
      if (request.op == ex::Op::kHello) {
        if (started) {
          // One image per channel: a second hello is another QEMU on the same FIFOs, or an
          // image that restarted, and either would take the other's replies.
          std::cerr << "hilemu: a second hello on the plant channel (another QEMU on " << options.directory
                    << ", or the image restarted); stopping\n";
          status = 1;
          break;
        }
        start = Clock::now();
        started = true;
      }
      if (!fifos.write(ex::encode(plant.answer(request)))) break;
      continue;
    }
    if (!started) {
      std::cerr << "hilemu: the firmware image advanced before its hello\n";
      status = 1;
      break;
    }
    const std::uint64_t target_us = plant.begin_advance(request);
    const auto wall_us = static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - start).count());
    const std::uint64_t present_us = wall_us - slipped_us;
    if (target_us > present_us + kHoldInExchangeUs) {
      ex::Reply wait;
      wait.status = ex::Status::kWait;
      wait.time_us = static_cast<std::uint32_t>(target_us - present_us);
      if (!fifos.write(ex::encode(wait))) break;
      continue;
    }
    if (target_us > present_us) {
      std::this_thread::sleep_until(start + std::chrono::microseconds(target_us + slipped_us));
    } else if (present_us > target_us + kMaxLagUs) {
      if (slipped_us == 0) {
        std::cerr << "hilemu: this machine cannot run the firmware image in real time now (too "
                     "loaded, or QEMU too slow); it slips behind real time, so rates and timeouts "
                     "a host measures will be off\n";
      }
      slipped_us += present_us - target_us - kMaxLagUs;
    }
    if (control != nullptr &&
        !control->run_to(target_us, plant, [&](std::uint64_t t_us) { plant.advance_to(t_us); })) {
      std::cerr << "hilemu: the controller closed the control channel; stopping\n";
      break;
    }
    plant.advance_to(target_us);
    if (control != nullptr && plant.now_us() >= next_cost_us) {
      control->send_firmware_cost(plant.cost());
      next_cost_us += 1'000'000;
    }
    if (!fifos.write(ex::encode(plant.reached()))) break;
  }
  std::cerr << "hilemu: stopped after " << plant.now_us() / 1000U << " ms of the firmware image; "
            << "slipped " << slipped_us / 1000U << " ms behind real time\n";
  report_cost(plant.cost());
  return status;
}

}  // namespace hil::emulator::app
