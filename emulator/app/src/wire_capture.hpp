#pragma once
// hilemu --pcap FILE: everything that crosses the served link, both directions, as a pcapng
// capture (docs/trace-format.md, "Packet captures") taken at the firmware's end. Timestamps are
// microseconds of the steady clock since hilemu began serving, the clock its emulator follows.
#include <chrono>
#include <fstream>
#include <memory>
#include <span>
#include <string>

#include "hil/protocol/can_frame.hpp"
#include "hil/protocol/messages.hpp"
#include "hil/transport/pcapng_writer.hpp"
#include "hil/transport/result.hpp"

namespace hil::emulator::app {

class WireCapture {
 public:
  // Creates (or truncates) the file; an error names it and why it cannot be written.
  static transport::Result<std::unique_ptr<WireCapture>> open(const std::string& path);

  void serial(protocol::Direction direction, std::span<const std::uint8_t> bytes);
  void can(protocol::Direction direction, const protocol::CanFrame& frame);
  // Writes what a frame cut off at the end left; false when any write to the file failed.
  bool finish();

  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  explicit WireCapture(std::string path);
  std::chrono::microseconds since_start() const;

  std::string path_;
  std::ofstream out_;
  transport::PcapngWriter writer_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace hil::emulator::app
