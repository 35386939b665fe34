#pragma once
// Logical protocol messages over a transport endpoint: serial framing for byte streams (all
// messages queued between two flushes share frames), the CAN mapping for CAN links (one frame
// per message). Received records are decoded, range-checked and handed on as typed messages;
// everything rejected on the way is counted in the protocol's LinkCounters.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <variant>
#include <vector>

#include "hil/bench/session/command_audit.hpp"
#include "hil/protocol/can.hpp"
#include "hil/protocol/serial.hpp"
#include "hil/transport/endpoint.hpp"

namespace hil::bench::session {

using FirmwareMessage =
    std::variant<protocol::HelloReply, protocol::SpeedModeAck, protocol::Ack,
                 protocol::FirmwareStatus, protocol::MotorTelemetry, protocol::ImuAttitude,
                 protocol::ImuAccel, protocol::Battery, protocol::DigitalInputs,
                 protocol::AnalogInputs, protocol::LinkStatistics>;

struct Inbound {
  FirmwareMessage message;
  std::uint8_t sequence = 0;  // serial frame sequence or CAN rolling counter it arrived with
};

// The sequence (serial) or rolling counter (CAN) a queued message travels with, which the
// firmware echoes in an Ack refusing it.
struct Queued {
  protocol::Error error = protocol::Error::Ok;
  std::uint8_t sequence = 0;
};

struct SendStatistics {
  std::uint32_t messages_queued = 0;
  std::uint32_t frames_sent = 0;     // serial frames or CAN frames written
  std::uint32_t write_failures = 0;  // frames the endpoint did not take
};

class MessageLink {
 public:
  // CAN links address the board `node`; serial links ignore it.
  explicit MessageLink(transport::Endpoint& endpoint, std::uint8_t node = protocol::kDefaultNodeId);

  template <class Message>
  Queued queue(const Message& message) {
    std::uint8_t payload[protocol::kMaxPayloadBytes] = {};
    if (const protocol::Error e = protocol::encode_payload(message, payload);
        e != protocol::Error::Ok) {
      return Queued{e, 0};
    }
    return queue_record(static_cast<std::uint8_t>(Message::kId),
                        std::span<const std::uint8_t>(payload, protocol::kPayloadBytes<Message>));
  }
  // A pre-encoded record, not checked against the message table (the conformance suite sends
  // what a strict firmware must refuse).
  Queued queue_record(std::uint8_t id, std::span<const std::uint8_t> payload);

  // Writes everything queued; each write may take up to `timeout`.
  transport::Status flush(std::chrono::milliseconds timeout);
  // Bytes (byte streams) or one raw frame (CAN), bypassing the encoder: corrupted input.
  transport::Status write_raw_bytes(std::span<const std::uint8_t> bytes,
                                    std::chrono::milliseconds timeout);
  transport::Status write_raw_frame(const protocol::CanFrame& frame,
                                    std::chrono::milliseconds timeout);

  // Reads everything that has arrived (never waits) and hands each valid firmware message to
  // `sink` in arrival order; returns how many were handed on.
  transport::Result<std::size_t> receive(const std::function<void(const Inbound&)>& sink);

  [[nodiscard]] transport::Medium medium() const { return endpoint_.medium(); }
  [[nodiscard]] const std::string& description() const { return endpoint_.description(); }
  // Receive-side counters of this end (frames ok, lost, every rejection by kind).
  [[nodiscard]] const protocol::LinkCounters& counters() const;
  [[nodiscard]] const SendStatistics& send_statistics() const { return sent_; }
  // Tells `audit` every record queued from now on (nullptr: none); raw writes bypass it.
  void set_audit(CommandAudit* audit) { audit_ = audit; }

 private:
  Queued queue_serial(std::uint8_t id, std::span<const std::uint8_t> payload);
  Queued queue_can(std::uint8_t id, std::span<const std::uint8_t> payload);
  void finish_serial_frame();
  void deliver(std::uint8_t id, std::span<const std::uint8_t> payload, std::uint8_t sequence,
               const std::function<void(const Inbound&)>& sink, std::size_t& delivered);
  transport::Result<std::size_t> receive_bytes(const std::function<void(const Inbound&)>& sink);
  transport::Result<std::size_t> receive_frames(const std::function<void(const Inbound&)>& sink);

  transport::Endpoint& endpoint_;
  std::uint8_t node_;
  protocol::FrameEncoder encoder_;
  protocol::Deframer deframer_;
  protocol::CanReceiver can_receiver_;
  std::uint8_t can_counters_[protocol::kMaxMessageId + 1] = {};
  std::vector<std::uint8_t> pending_bytes_;
  std::vector<protocol::CanFrame> pending_frames_;
  SendStatistics sent_;
  CommandAudit* audit_ = nullptr;
};

}  // namespace hil::bench::session
