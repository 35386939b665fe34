#pragma once
// A run over a real link: the protocol platform over a transport endpoint (pty, serial device,
// SocketCAN), the steady clock, the stack ticked once per control period (sleeping until the
// next period; a tick that comes late is not made up for, the next one is a period after it).
// With a spawned hilemu the session also owns the process and reads ground truth from its
// control channel; over a link it did not spawn there is no truth and no way to the plant.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hil/bench/session/clock.hpp"
#include "hil/bench/hilemu_client/hilemu_control.hpp"
#include "hil/bench/hilemu_client/hilemu_process.hpp"
#include "hil/bench/session/message_link.hpp"
#include "hil/bench/session/run_session.hpp"
#include "hil/bench/session/tick_lateness.hpp"
#include "hil/bench/session/wire_tap.hpp"
#include "hil/stack/robot_config.hpp"

namespace hil::bench::session {

struct RealtimeSessionConfig {
  stack::RobotConfig robot;
  PlatformOptions platform;
  transport::LinkSpec link_spec;  // what the run was asked for, for traces and messages
  // hilemu answers Hello within a few milliseconds once it runs; two seconds cover a loaded
  // machine and a User-Mode Linux guest, where a pass of its loop can take tens of ms.
  std::uint64_t connect_timeout_us = 2'000'000;
  // Link fault channels between the wire and the platform, on the steady clock (the CAN bus
  // model when the link carries CAN frames). Without, nothing is added to the run.
  std::optional<faults::CanBusConfig> link_faults;
  // The session's clock over its link; empty: the steady clock (SteadyLinkClock). A seam for
  // tests that make ticks late without loading the machine.
  std::function<std::unique_ptr<LinkClock>(transport::Endpoint&)> clock;
};

class RealtimeSession final : public RunSession {
 public:
  // `hilemu`: the process serving the other end, when the bench spawned it (the session then
  // owns it and stops it last, after closing its own end of the link).
  // Throws std::invalid_argument (from the stack) when the robot cannot be driven.
  RealtimeSession(std::unique_ptr<transport::Endpoint> endpoint, const RealtimeSessionConfig& config,
                  std::optional<hilemu_client::HilemuProcess> hilemu = std::nullopt);
  ~RealtimeSession() override;

  ConnectResult connect() override;
  void start(const stack::Step& mission) override;
  stack::RunState tick() override;
  void abort(std::string message) override { runner_->abort(std::move(message)); }

  [[nodiscard]] std::uint64_t now_us() const override { return clock_->now_us(); }
  [[nodiscard]] const stack::Runner& runner() const override { return *runner_; }
  [[nodiscard]] const ProtocolPlatform& platform() override { return *platform_; }
  [[nodiscard]] const WireLog& wire_log() const override { return tap_->wire_log(); }
  [[nodiscard]] transport::Medium medium() const override { return tap_->medium(); }
  [[nodiscard]] const transport::LinkSpec& link_spec() const override { return link_spec_; }
  [[nodiscard]] std::optional<hilemu_client::TruthSample> truth() const override;
  [[nodiscard]] std::unique_ptr<faults::FaultApplier> fault_applier(double noise_scale) override;
  [[nodiscard]] faults::FaultyEndpoint* link_faults() override { return faulty_; }
  // The firmware runs in another process or on a board: nothing to audit here.
  [[nodiscard]] const CommandAudit* command_audit() const override { return nullptr; }
  [[nodiscard]] std::string failure() const override;
  // Ticks that started too late since start() (TickLateness): the machine could not keep up.
  [[nodiscard]] std::string inconclusive() const override { return lateness_.verdict(); }

  // Wall time between the starts of consecutive ticks since start(), for jitter figures.
  [[nodiscard]] const std::vector<std::uint32_t>& tick_periods_us() const { return periods_us_; }
  [[nodiscard]] std::uint64_t control_period_us() const { return period_us_; }

 private:
  // Sleeps on the link until deadline_us, reading what arrives on the way.
  void serve_until(std::uint64_t deadline_us);

  // First member: stopped after everything else closed.
  std::optional<hilemu_client::HilemuProcess> hilemu_;
  std::optional<hilemu_client::HilemuControl> control_;
  WireTap* tap_;  // the wire itself: owned by link_endpoint_, or link_endpoint_ itself
  faults::FaultyEndpoint* faulty_ = nullptr;
  std::unique_ptr<transport::Endpoint> link_endpoint_;  // the tap, or the fault channels over it
  std::unique_ptr<MessageLink> link_;
  std::unique_ptr<LinkClock> clock_;
  std::unique_ptr<ProtocolPlatform> platform_;
  std::unique_ptr<stack::Runner> runner_;
  transport::LinkSpec link_spec_;
  std::uint64_t period_us_;
  std::uint64_t connect_timeout_us_;
  std::optional<std::uint64_t> last_tick_us_;
  std::vector<std::uint32_t> periods_us_;
  TickLateness lateness_;
};

}  // namespace hil::bench::session
