#include "hil/transport/can_endpoint.hpp"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>

#include <boost/asio/generic/raw_protocol.hpp>
#include <boost/asio/io_context.hpp>
#include <cerrno>
#include <cstring>
#include <thread>

#include "fd_wait.hpp"

namespace hil::transport {
namespace {

namespace asio = boost::asio;
using RawCan = asio::generic::raw_protocol;

constexpr std::string_view kCanHelp =
    "run the command under ci/vcan-uml, which provides vcan0 inside User-Mode Linux when the host "
    "kernel has no CAN";

class CanEndpoint final : public Endpoint {
 public:
  explicit CanEndpoint(std::string interface)
      : interface_(std::move(interface)), description_("can:" + interface_), socket_(io_) {}

  Status open();

  [[nodiscard]] Medium medium() const noexcept override { return Medium::kCanFrames; }
  [[nodiscard]] const std::string& description() const noexcept override { return description_; }
  Result<bool> wait_readable(std::chrono::microseconds timeout) override;
  Result<std::optional<protocol::CanFrame>> read_frame() override;
  Status write_frame(const protocol::CanFrame& frame, std::chrono::milliseconds timeout) override;

 private:
  Error failure(const char* call, const boost::system::error_code& ec) const;

  std::string interface_;
  std::string description_;
  asio::io_context io_;
  RawCan::socket socket_;
};

Status CanEndpoint::open() {
  boost::system::error_code ec;
  socket_.open(RawCan(AF_CAN, CAN_RAW), ec);
  if (ec == asio::error::address_family_not_supported) {
    return Error{ErrorCode::kNoCanSupport, description_ +
                                               ": this kernel has no SocketCAN (socket(AF_CAN) "
                                               "fails with EAFNOSUPPORT); " +
                                               std::string(kCanHelp)};
  }
  if (ec) return failure("socket", ec);
  const unsigned index = ::if_nametoindex(interface_.c_str());
  if (index == 0) {
    return Error{ErrorCode::kNoSuchInterface, description_ + ": no network interface '" +
                                                  interface_ +
                                                  "'; create a virtual one with `ip link add dev " +
                                                  interface_ + " type vcan && ip link set up " +
                                                  interface_ + "`, or " + std::string(kCanHelp)};
  }
  // Only 11-bit data frames: the kernel drops extended and remote frames (flags set in the mask
  // must be clear) and error frames (not subscribed), so a shared bus cannot confuse the codec.
  const can_filter standard_data{0, CAN_EFF_FLAG | CAN_RTR_FLAG};
  if (::setsockopt(socket_.native_handle(), SOL_CAN_RAW, CAN_RAW_FILTER, &standard_data,
                   sizeof standard_data) != 0) {
    return failure("setsockopt CAN_RAW_FILTER", {errno, boost::system::system_category()});
  }
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = static_cast<int>(index);
  socket_.bind(RawCan::endpoint(&address, sizeof address), ec);
  if (ec == asio::error::no_such_device) {
    return Error{ErrorCode::kNoSuchInterface, description_ + ": '" + interface_ +
                                                  "' is not a CAN interface; list those with "
                                                  "`ip -br link show type can` and "
                                                  "`ip -br link show type vcan`"};
  }
  if (ec) return failure("bind", ec);
  socket_.non_blocking(true, ec);
  if (ec) return failure("non-blocking mode", ec);
  return Done{};
}

Error CanEndpoint::failure(const char* call, const boost::system::error_code& ec) const {
  if (ec == asio::error::network_down) {
    return Error{ErrorCode::kInterfaceDown,
                 description_ + ": the interface is down; bring it up with `ip link set up " +
                     interface_ + "`"};
  }
  return Error{ErrorCode::kIo, description_ + ": " + call + ": " + ec.message()};
}

Result<bool> CanEndpoint::wait_readable(std::chrono::microseconds timeout) {
  return detail::wait_fd(socket_.native_handle(), POLLIN, timeout, description_);
}

Result<std::optional<protocol::CanFrame>> CanEndpoint::read_frame() {
  can_frame raw{};
  boost::system::error_code ec;
  const std::size_t got = socket_.receive(asio::buffer(&raw, sizeof raw), 0, ec);
  if (ec == asio::error::would_block) return std::optional<protocol::CanFrame>{};
  if (ec) return failure("receive", ec);
  if (got != sizeof raw) {
    return Error{ErrorCode::kIo, description_ + ": short CAN frame of " + std::to_string(got) +
                                     " bytes (is the interface CAN FD only?)"};
  }
  protocol::CanFrame frame;
  frame.id = static_cast<std::uint16_t>(raw.can_id & CAN_SFF_MASK);
  frame.len = std::min<std::uint8_t>(raw.len, protocol::kCanMaxDataBytes);
  std::memcpy(frame.data, raw.data, frame.len);
  return std::optional<protocol::CanFrame>{frame};
}

Status CanEndpoint::write_frame(const protocol::CanFrame& frame,
                                std::chrono::milliseconds timeout) {
  if (frame.id > protocol::kCanMaxStandardId || frame.len > protocol::kCanMaxDataBytes) {
    return Error{ErrorCode::kInvalidFrame, description_ + ": frame id " + std::to_string(frame.id) +
                                               " len " + std::to_string(frame.len) +
                                               " is not an 11-bit data frame of at most 8 bytes"};
  }
  can_frame raw{};
  raw.can_id = frame.id;
  raw.len = frame.len;
  std::memcpy(raw.data, frame.data, frame.len);
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    boost::system::error_code ec;
    socket_.send(asio::buffer(&raw, sizeof raw), 0, ec);
    if (!ec) return Done{};
    // A full transmit queue shows as ENOBUFS on CAN, not only EAGAIN.
    if (ec != asio::error::would_block && ec != asio::error::no_buffer_space) {
      return failure("send", ec);
    }
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) {
      return Error{ErrorCode::kTimeout, description_ + ": transmit queue still full after " +
                                            std::to_string(timeout.count()) +
                                            " ms; is the bus off or nobody acknowledging?"};
    }
    if (ec == asio::error::would_block) {
      auto writable = detail::wait_fd(socket_.native_handle(), POLLOUT, left, description_);
      if (!writable) return writable.error();
    } else {
      // ENOBUFS comes while poll already says writable, so polling would spin: back off.
      std::this_thread::sleep_for(std::min(left, std::chrono::milliseconds{1}));
    }
  }
}

}  // namespace

Result<std::unique_ptr<Endpoint>> open_can(const std::string& interface) {
  auto endpoint = std::make_unique<CanEndpoint>(interface);
  if (auto opened = endpoint->open(); !opened) return opened.error();
  return std::unique_ptr<Endpoint>(std::move(endpoint));
}

}  // namespace hil::transport
