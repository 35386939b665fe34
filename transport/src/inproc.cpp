#include "hil/transport/inproc.hpp"

#include <algorithm>
#include <deque>
#include <variant>

namespace hil::transport {
namespace {

// What one direction of the pair holds: bytes in order, or whole frames in order.
using Queue = std::variant<std::deque<std::uint8_t>, std::deque<protocol::CanFrame>>;

struct Wire {
  Queue to_a;
  Queue to_b;
  bool a_open = true;
  bool b_open = true;
};

class InprocEndpoint final : public Endpoint {
 public:
  InprocEndpoint(std::shared_ptr<Wire> wire, bool is_a, Medium medium)
      : wire_(std::move(wire)),
        is_a_(is_a),
        medium_(medium),
        description_(std::string("inproc ") + (is_a ? "end a" : "end b")) {}
  ~InprocEndpoint() override { (is_a_ ? wire_->a_open : wire_->b_open) = false; }
  InprocEndpoint(const InprocEndpoint&) = delete;
  InprocEndpoint& operator=(const InprocEndpoint&) = delete;

  [[nodiscard]] Medium medium() const noexcept override { return medium_; }
  [[nodiscard]] const std::string& description() const noexcept override { return description_; }

  Result<bool> wait_readable(std::chrono::microseconds) override {
    const bool has_input = std::visit([](const auto& queue) { return !queue.empty(); }, incoming());
    return has_input || !peer_open();
  }

  Result<std::size_t> read_bytes(std::span<std::uint8_t> out) override {
    if (medium_ != Medium::kByteStream) return Endpoint::read_bytes(out);
    auto& queue = std::get<std::deque<std::uint8_t>>(incoming());
    if (queue.empty() && !peer_open() && !out.empty()) return peer_closed();
    const std::size_t count = std::min(out.size(), queue.size());
    std::copy_n(queue.begin(), count, out.begin());
    queue.erase(queue.begin(), queue.begin() + static_cast<std::ptrdiff_t>(count));
    return count;
  }

  Status write_bytes(std::span<const std::uint8_t> bytes,
                     std::chrono::milliseconds timeout) override {
    if (medium_ != Medium::kByteStream) return Endpoint::write_bytes(bytes, timeout);
    if (!peer_open()) return peer_closed();
    auto& queue = std::get<std::deque<std::uint8_t>>(outgoing());
    queue.insert(queue.end(), bytes.begin(), bytes.end());
    return Done{};
  }

  Result<std::optional<protocol::CanFrame>> read_frame() override {
    if (medium_ != Medium::kCanFrames) return Endpoint::read_frame();
    auto& queue = std::get<std::deque<protocol::CanFrame>>(incoming());
    if (queue.empty()) {
      if (!peer_open()) return peer_closed();
      return std::optional<protocol::CanFrame>{};
    }
    const protocol::CanFrame frame = queue.front();
    queue.pop_front();
    return std::optional<protocol::CanFrame>{frame};
  }

  Status write_frame(const protocol::CanFrame& frame, std::chrono::milliseconds timeout) override {
    if (medium_ != Medium::kCanFrames) return Endpoint::write_frame(frame, timeout);
    if (!peer_open()) return peer_closed();
    std::get<std::deque<protocol::CanFrame>>(outgoing()).push_back(frame);
    return Done{};
  }

 private:
  Queue& incoming() { return is_a_ ? wire_->to_a : wire_->to_b; }
  Queue& outgoing() { return is_a_ ? wire_->to_b : wire_->to_a; }
  [[nodiscard]] bool peer_open() const { return is_a_ ? wire_->b_open : wire_->a_open; }
  Error peer_closed() const {
    return Error{ErrorCode::kPeerClosed, description_ + ": the other end was closed"};
  }

  std::shared_ptr<Wire> wire_;
  bool is_a_;
  Medium medium_;
  std::string description_;
};

Queue empty_queue(Medium medium) {
  if (medium == Medium::kByteStream) return std::deque<std::uint8_t>{};
  return std::deque<protocol::CanFrame>{};
}

}  // namespace

InprocPair make_inproc_pair(Medium medium) {
  auto wire = std::make_shared<Wire>(Wire{empty_queue(medium), empty_queue(medium)});
  return InprocPair{std::make_unique<InprocEndpoint>(wire, true, medium),
                    std::make_unique<InprocEndpoint>(wire, false, medium)};
}

}  // namespace hil::transport
