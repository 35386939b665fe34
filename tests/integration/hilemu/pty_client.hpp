#pragma once
// A host on a pty or serial device: frames messages out with the protocol codec and logs every
// record that arrives, with its arrival time (the Client of link_session.hpp).
#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <string>

#include "hil/protocol/serial.hpp"
#include "link_session.hpp"

namespace hil::test {

namespace proto = hil::protocol;
using std::chrono::milliseconds;

class PtyClient {
 public:
  // Talks over an already open descriptor (e.g. a pty master), taking ownership.
  explicit PtyClient(int fd) : fd_(fd) {}
  explicit PtyClient(const std::string& device) {
    fd_ = ::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    termios tio{};
    if (fd_ >= 0 && ::tcgetattr(fd_, &tio) == 0) {
      ::cfmakeraw(&tio);
      ::tcsetattr(fd_, TCSANOW, &tio);
    }
  }
  ~PtyClient() { ::close(fd_); }
  bool open() const { return fd_ >= 0; }

  template <class Message>
  void send(const Message& message) {
    ASSERT_EQ(encoder_.add(message), proto::Error::Ok);
    std::uint8_t wire[proto::kMaxWireFrameBytes];
    const auto framed = encoder_.finish(wire);
    ASSERT_EQ(framed.error, proto::Error::Ok);
    ASSERT_EQ(::write(fd_, wire, framed.size), static_cast<ssize_t>(framed.size));
  }

  // Reads and deframes for the given time; every record gets its arrival time.
  void pump(milliseconds duration) {
    const auto deadline = Clock::now() + duration;
    while (Clock::now() < deadline) {
      pollfd watched{fd_, POLLIN, 0};
      if (::poll(&watched, 1, 5) <= 0) {
        continue;
      }
      std::uint8_t buffer[4096];
      const ssize_t n = ::read(fd_, buffer, sizeof buffer);
      const auto now = Clock::now();
      for (ssize_t i = 0; i < n; ++i) {
        const auto result = deframer_.push(buffer[i]);
        if (result.status == proto::RxStatus::Frame) {
          for (const auto record : deframer_.frame().records) {
            log.add(record.id, record.payload, now);
          }
        }
      }
    }
  }

  std::uint32_t rejected() const { return deframer_.counters().rejected(); }
  std::uint32_t frames_lost() const { return deframer_.counters().frames_lost; }

  ReceivedLog log;

 private:
  int fd_ = -1;
  proto::FrameEncoder encoder_;
  proto::Deframer deframer_;
};

}  // namespace hil::test
