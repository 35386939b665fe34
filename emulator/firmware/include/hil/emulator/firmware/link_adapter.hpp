#pragma once
// One physical link of the firmware core: it turns received bytes or frames into protocol
// records for the command handlers and sends the core's records. Serial (COBS frames with
// sequence and CRC) and CAN (one record per frame with a rolling counter) are the two
// implementations; the command handlers above them are the same.
#include <cstdint>
#include <span>

#include "hil/emulator/firmware/hardware.hpp"
#include "hil/protocol/link_counters.hpp"

namespace hil::emulator::firmware {

class RecordReceiver {
 public:
  // sequence: the serial frame's sequence number or the CAN rolling counter, echoed in Acks.
  virtual void on_record(std::uint8_t id, std::uint8_t sequence,
                         std::span<const std::uint8_t> payload) = 0;
  // A record the link layer rejected although its message id is known (a CAN frame of the
  // wrong length, an undefined message id): the command handlers refuse it like an invalid command.
  virtual void on_rejected(std::uint8_t id, std::uint8_t sequence, hil::protocol::Error error) = 0;

 protected:
  ~RecordReceiver() = default;
};

class LinkAdapter {
 public:
  virtual ~LinkAdapter() = default;
  virtual void reset() = 0;
  // Reads what the peripheral has now and hands every valid record to the receiver.
  virtual void poll(Hardware& hardware, RecordReceiver& receiver) = 0;
  // Sending is a typed send(hardware, message) on each adapter (the codec is typed), returning
  // false when the peripheral cannot take it now. flush() pushes out what is still queued
  // (serial packs several records per frame).
  virtual bool flush(Hardware& hardware) = 0;  // false: the peripheral refused a frame
  virtual hil::protocol::LinkCounters& counters() = 0;
};

}  // namespace hil::emulator::firmware
