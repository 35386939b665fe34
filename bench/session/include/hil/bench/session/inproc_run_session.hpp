#pragma once
// The in-process InprocSession as a RunSession: lockstep, ground truth straight from the plant,
// faults applied to the emulator's knobs. Adds nothing to the run, so traces stay bit-identical
// to driving the InprocSession directly.
#include "hil/bench/session/inproc_session.hpp"
#include "hil/bench/session/run_session.hpp"

namespace hil::bench::session {

class InprocRunSession final : public RunSession {
 public:
  // Throws std::invalid_argument (from the stack) when the robot cannot be driven.
  explicit InprocRunSession(const InprocSessionConfig& config) : session_(config) {}

  ConnectResult connect() override { return session_.connect(); }
  void start(const stack::Step& mission) override { session_.start(mission); }
  stack::RunState tick() override { return session_.tick(); }
  void abort(std::string message) override { session_.abort(std::move(message)); }

  [[nodiscard]] std::uint64_t now_us() const override { return session_.emulator().now_us(); }
  [[nodiscard]] const stack::Runner& runner() const override { return session_.runner(); }
  [[nodiscard]] const ProtocolPlatform& platform() override { return session_.platform(); }
  [[nodiscard]] const WireLog& wire_log() const override { return session_.endpoint().wire_log(); }
  [[nodiscard]] transport::Medium medium() const override { return session_.endpoint().medium(); }
  [[nodiscard]] const transport::LinkSpec& link_spec() const override { return link_spec_; }
  [[nodiscard]] std::optional<hilemu_client::TruthSample> truth() const override;
  [[nodiscard]] std::unique_ptr<faults::FaultApplier> fault_applier(double noise_scale) override;
  [[nodiscard]] faults::FaultyEndpoint* link_faults() override { return session_.link_faults(); }
  [[nodiscard]] const CommandAudit* command_audit() const override {
    return session_.command_audit();
  }
  [[nodiscard]] std::string failure() const override { return {}; }
  // Lockstep: the simulated clock waits for the bench, so no machine is too slow for it.
  [[nodiscard]] std::string inconclusive() const override { return {}; }

  [[nodiscard]] InprocSession& session() { return session_; }

 private:
  InprocSession session_;
  transport::LinkSpec link_spec_ = transport::InprocLink{};
};

// The plant's ground truth in the form sessions hand out.
[[nodiscard]] hilemu_client::TruthSample truth_sample(const emulator::GroundTruth& truth,
                                                      std::uint64_t time_us);

}  // namespace hil::bench::session
