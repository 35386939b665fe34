#include "hil/bench/session/realtime_session.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

namespace hil::bench::session {
namespace {

// Longest single sleep while connecting: the handshake is retried and the control channel
// read at least this often.
constexpr std::uint64_t kConnectSliceUs = 10'000;
// Shortest time between two passes over the link while a tick waits. A busy CAN link delivers
// a frame every ~0.7 ms; reading them in batches keeps the passes, and their system calls, at
// most one per 2 ms. Those calls are slow traps inside User-Mode Linux (the vcan runs), where
// one pass per frame took more CPU than the guest has. Link-fault delays stay accurate to it.
constexpr std::uint64_t kMinPassUs = 2'000;

std::uint64_t period_us_of(const stack::RobotConfig& robot) {
  return static_cast<std::uint64_t>(std::llround(robot.control_period_s * 1e6));
}

// The tap on the wire, and in front of it the fault channels when asked for.
std::unique_ptr<transport::Endpoint> link_endpoint(std::unique_ptr<transport::Endpoint> wire,
                                                   const RealtimeSessionConfig& config,
                                                   WireTap*& tap, faults::FaultyEndpoint*& faulty) {
  auto tapped = std::make_unique<WireTap>(std::move(wire));
  tap = tapped.get();
  if (!config.link_faults) return tapped;
  auto channels = std::make_unique<faults::FaultyEndpoint>(
      std::move(tapped), faults::FaultyEndpoint::monotonic_clock_from_now(), *config.link_faults);
  faulty = channels.get();
  return channels;
}

}  // namespace

RealtimeSession::RealtimeSession(std::unique_ptr<transport::Endpoint> endpoint,
                                 const RealtimeSessionConfig& config,
                                 std::optional<hilemu_client::HilemuProcess> hilemu)
    : hilemu_(std::move(hilemu)),
      link_endpoint_(link_endpoint(std::move(endpoint), config, tap_, faulty_)),
      link_(std::make_unique<MessageLink>(*link_endpoint_)),
      clock_(config.clock ? config.clock(*link_endpoint_)
                          : std::make_unique<SteadyLinkClock>(*link_endpoint_)),
      platform_(std::make_unique<ProtocolPlatform>(*link_, *clock_, config.platform)),
      runner_(std::make_unique<stack::Runner>(*platform_, config.robot)),
      link_spec_(config.link_spec),
      period_us_(period_us_of(config.robot)),
      connect_timeout_us_(config.connect_timeout_us),
      lateness_(period_us_) {
  if (hilemu_) control_.emplace(*hilemu_);
}

// Members go in reverse order: the stack, the platform, our end of the link, then hilemu.
RealtimeSession::~RealtimeSession() = default;

void RealtimeSession::serve_until(std::uint64_t deadline_us) {
  for (;;) {
    clock_->wait_until(deadline_us);
    platform_->pump();
    if (control_) control_->poll();
    const std::uint64_t now = clock_->now_us();
    if (now >= deadline_us) return;
    std::this_thread::sleep_for(std::chrono::microseconds(std::min(deadline_us - now, kMinPassUs)));
  }
}

ConnectResult RealtimeSession::connect() {
  const std::uint64_t deadline_us = clock_->now_us() + connect_timeout_us_;
  platform_->pump();
  while (clock_->now_us() < deadline_us) {
    if (platform_->handshake() == HandshakeState::refused) return {false, platform_->error()};
    if (std::string broken = failure(); !broken.empty()) return {false, broken};
    const bool truth_ready = !control_ || control_->truth().has_value();
    if (platform_->handshake() == HandshakeState::agreed &&
        platform_->reported_by_every(runner_->state().motors) && truth_ready) {
      return {true, {}};
    }
    serve_until(std::min(deadline_us, clock_->now_us() + kConnectSliceUs));
  }
  std::string state = platform_->handshake() == HandshakeState::agreed
                          ? "handshake agreed, but not every robot motor port reported telemetry"
                          : "no HelloReply";
  if (platform_->handshake() == HandshakeState::agreed && control_ && !control_->truth()) {
    state = "handshake agreed, but hilemu's control channel sent no ground truth";
  }
  return {false, "the firmware on " + transport::to_string(link_spec_) + " (" + tap_->description() +
                     ") did not complete the handshake within " +
                     std::to_string(connect_timeout_us_ / 1000U) + " ms of real time (" + state +
                     "); check that the board runs and the robot's motor ports are wired"};
}

void RealtimeSession::start(const stack::Step& mission) {
  last_tick_us_.reset();
  periods_us_.clear();
  lateness_ = TickLateness(period_us_);
  runner_->start(mission);
  platform_->pump();  // what start() commanded (calibration, first commands) goes out now
}

stack::RunState RealtimeSession::tick() {
  const std::uint64_t now = clock_->now_us();
  // A late tick is not caught up with a burst: the next one is a period after it.
  const std::uint64_t deadline = last_tick_us_ ? std::max(now, *last_tick_us_ + period_us_) : now;
  serve_until(deadline);
  const std::uint64_t started = clock_->now_us();
  if (last_tick_us_) {
    periods_us_.push_back(static_cast<std::uint32_t>(started - *last_tick_us_));
    lateness_.tick(*last_tick_us_ + period_us_, started);
  }
  last_tick_us_ = started;
  const stack::RunState state = runner_->tick();
  platform_->pump();  // the commands of this tick leave now, not a period later
  return state;
}

std::optional<hilemu_client::TruthSample> RealtimeSession::truth() const {
  if (!control_) return std::nullopt;
  return control_->truth();
}

std::unique_ptr<faults::FaultApplier> RealtimeSession::fault_applier(double noise_scale) {
  if (!control_) return nullptr;
  return std::make_unique<hilemu_client::HilemuFaultApplier>(*control_, noise_scale);
}

std::string RealtimeSession::failure() const { return control_ ? control_->failure() : std::string(); }

}  // namespace hil::bench::session
