#include "hil/stack/condition.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace hil::stack {
namespace {

// Conditions are built while a mission is being put together, so a bad argument is a
// configuration error and fails there, not mid-run.
void require_non_negative(double value, const char* what) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    std::ostringstream out;
    out << what << ": expected a finite value >= 0, got " << value;
    throw std::invalid_argument(out.str());
  }
}

std::string format(const char* function, double value) {
  std::ostringstream out;
  out << function << '(' << value << ')';
  return out.str();
}

// Thresholds compare sums of many small odometry steps: allow for their rounding, far below
// anything a robot can resolve.
constexpr double kRoundingSlack = 1e-9;

template <typename Derived>
class Cloneable : public ConditionNode {
 public:
  [[nodiscard]] std::unique_ptr<ConditionNode> clone() const override {
    return std::make_unique<Derived>(static_cast<const Derived&>(*this));
  }
};

class AfterSeconds final : public Cloneable<AfterSeconds> {
 public:
  explicit AfterSeconds(double seconds) : seconds_(seconds) {}
  [[nodiscard]] std::string describe() const override { return format("after_seconds", seconds_); }
  void start(const StepContext& c) override { start_s_ = c.feedback().now_s; }
  [[nodiscard]] bool update(const StepContext& c) override {
    return c.feedback().now_s - start_s_ >= seconds_ - kRoundingSlack;
  }

 private:
  double seconds_;
  double start_s_ = 0.0;
};

class AfterDistance final : public Cloneable<AfterDistance> {
 public:
  explicit AfterDistance(double cm) : cm_(cm) {}
  [[nodiscard]] std::string describe() const override { return format("after_cm", cm_); }
  void start(const StepContext& c) override { start_m_ = c.feedback().path_length_m; }
  [[nodiscard]] bool update(const StepContext& c) override {
    return (c.feedback().path_length_m - start_m_) * 100.0 >= cm_ - kRoundingSlack;
  }
  [[nodiscard]] bool needs_wheel_feedback() const override { return true; }

 private:
  double cm_;
  double start_m_ = 0.0;
};

class AfterRotation final : public Cloneable<AfterRotation> {
 public:
  explicit AfterRotation(double degrees) : degrees_(degrees) {}
  [[nodiscard]] std::string describe() const override { return format("after_degrees", degrees_); }
  void start(const StepContext& c) override { start_rad_ = c.feedback().rotation_rad; }
  [[nodiscard]] bool update(const StepContext& c) override {
    return rad_to_deg(c.feedback().rotation_rad - start_rad_) >= degrees_ - kRoundingSlack;
  }

 private:
  double degrees_;
  double start_rad_ = 0.0;
};

class WheelStall final : public Cloneable<WheelStall> {
 public:
  WheelStall(MotorPort port, double threshold_rad_s, double duration_s)
      : port_(port), threshold_rad_s_(threshold_rad_s), duration_s_(duration_s) {}
  [[nodiscard]] std::string describe() const override {
    std::ostringstream out;
    out << "stall_detected(port " << int{port_} << ", " << threshold_rad_s_ << " rad/s, "
        << duration_s_ << " s)";
    return out.str();
  }
  void start(const StepContext&) override { stalled_s_ = 0.0; }
  [[nodiscard]] bool update(const StepContext& c) override {
    const TickFeedback& fb = c.feedback();
    bool stalled = false;
    for_each_wheel(fb.wheels, [&](auto, const WheelSnapshot& w) {
      if (w.port != port_) return;
      stalled = std::abs(w.target_rad_s) > threshold_rad_s_ &&
                std::abs(w.measured_rad_s) < threshold_rad_s_;
    });
    stalled_s_ = stalled ? stalled_s_ + fb.motion.dt_s : 0.0;
    return stalled && stalled_s_ >= duration_s_;
  }
  // Without BEMF every wheel reads as stopped: the condition would fire falsely, not never.
  [[nodiscard]] bool needs_wheel_feedback() const override { return true; }

 private:
  MotorPort port_;
  double threshold_rad_s_;
  double duration_s_;
  double stalled_s_ = 0.0;
};

class DigitalIs final : public Cloneable<DigitalIs> {
 public:
  DigitalIs(std::uint8_t port, bool level) : port_(port), level_(level) {}
  [[nodiscard]] std::string describe() const override {
    return "digital_is(port " + std::to_string(port_) + ", " + (level_ ? "high)" : "low)");
  }
  void start(const StepContext&) override {}
  [[nodiscard]] bool update(const StepContext& c) override {
    return c.digital_input(port_) == level_;
  }

 private:
  std::uint8_t port_;
  bool level_;
};

class AnalogThreshold final : public Cloneable<AnalogThreshold> {
 public:
  AnalogThreshold(std::uint8_t port, std::int32_t threshold_counts, bool above)
      : port_(port), threshold_counts_(threshold_counts), above_(above) {}
  [[nodiscard]] std::string describe() const override {
    return std::string(above_ ? "analog_above" : "analog_below") + "(port " +
           std::to_string(port_) + ", " + std::to_string(threshold_counts_) + " counts)";
  }
  void start(const StepContext&) override {}
  [[nodiscard]] bool update(const StepContext& c) override {
    const std::int32_t value = c.analog_input_counts(port_);
    return above_ ? value > threshold_counts_ : value < threshold_counts_;
  }

 private:
  std::uint8_t port_;
  std::int32_t threshold_counts_;
  bool above_;
};

class Custom final : public Cloneable<Custom> {
 public:
  Custom(std::string name, Predicate predicate)
      : name_(std::move(name)), predicate_(std::move(predicate)) {}
  [[nodiscard]] std::string describe() const override { return name_; }
  void start(const StepContext&) override {}
  [[nodiscard]] bool update(const StepContext& c) override { return predicate_(c); }

 private:
  std::string name_;
  Predicate predicate_;
};

class Combination final : public Cloneable<Combination> {
 public:
  Combination(std::vector<Condition> children, bool need_all)
      : children_(std::move(children)), need_all_(need_all) {}
  [[nodiscard]] std::string describe() const override {
    std::string text = need_all_ ? "all(" : "any(";
    for (std::size_t i = 0; i < children_.size(); ++i) {
      text += (i ? ", " : "") + children_[i].describe();
    }
    return text + ")";
  }
  void start(const StepContext& c) override {
    for (Condition& child : children_) child.start(c);
  }
  [[nodiscard]] bool update(const StepContext& c) override {
    std::size_t met = 0;
    for (Condition& child : children_) met += child.update(c) ? 1U : 0U;
    return need_all_ ? met == children_.size() : met > 0;
  }
  // all() is blind when any child is; any() only when every child is.
  [[nodiscard]] bool needs_wheel_feedback() const override {
    std::size_t blind = 0;
    for (const Condition& child : children_) blind += child.needs_wheel_feedback() ? 1U : 0U;
    return need_all_ ? blind > 0 : blind == children_.size();
  }

 private:
  std::vector<Condition> children_;
  bool need_all_;
};

class Then final : public Cloneable<Then> {
 public:
  Then(Condition first, Condition second) : first_(std::move(first)), second_(std::move(second)) {}
  [[nodiscard]] std::string describe() const override {
    return "then(" + first_.describe() + ", " + second_.describe() + ")";
  }
  void start(const StepContext& c) override {
    first_met_ = false;
    first_.start(c);
  }
  [[nodiscard]] bool update(const StepContext& c) override {
    if (!first_met_) {
      if (!first_.update(c)) return false;
      first_met_ = true;
      second_.start(c);
    }
    return second_.update(c);
  }
  [[nodiscard]] bool needs_wheel_feedback() const override {
    return first_.needs_wheel_feedback() || second_.needs_wheel_feedback();
  }

 private:
  Condition first_;
  Condition second_;
  bool first_met_ = false;
};

template <typename Node, typename... Args>
Condition make(Args&&... args) {
  return Condition(std::make_unique<Node>(std::forward<Args>(args)...));
}

}  // namespace

namespace dsl {

Condition after_seconds(double seconds) {
  require_non_negative(seconds, "after_seconds");
  return make<AfterSeconds>(seconds);
}

Condition after_cm(double cm) {
  require_non_negative(cm, "after_cm");
  return make<AfterDistance>(cm);
}

Condition after_degrees(double degrees) {
  require_non_negative(degrees, "after_degrees");
  return make<AfterRotation>(degrees);
}

Condition stall_detected(MotorPort port, double threshold_rad_s, double duration_s) {
  require_non_negative(threshold_rad_s, "stall_detected threshold");
  require_non_negative(duration_s, "stall_detected duration");
  return make<WheelStall>(port, threshold_rad_s, duration_s);
}

Condition digital_is(std::uint8_t port, bool level) { return make<DigitalIs>(port, level); }

Condition analog_above(std::uint8_t port, std::int32_t threshold_counts) {
  return make<AnalogThreshold>(port, threshold_counts, true);
}

Condition analog_below(std::uint8_t port, std::int32_t threshold_counts) {
  return make<AnalogThreshold>(port, threshold_counts, false);
}

Condition custom(std::string name, Predicate predicate) {
  if (!predicate) throw std::invalid_argument("custom condition '" + name + "': empty predicate");
  return make<Custom>(std::move(name), std::move(predicate));
}

Condition any(std::vector<Condition> conditions) {
  if (conditions.empty()) throw std::invalid_argument("any(): needs at least one condition");
  return make<Combination>(std::move(conditions), false);
}

Condition all(std::vector<Condition> conditions) {
  if (conditions.empty()) throw std::invalid_argument("all(): needs at least one condition");
  return make<Combination>(std::move(conditions), true);
}

Condition then(Condition first, Condition second) {
  return make<Then>(std::move(first), std::move(second));
}

}  // namespace dsl
}  // namespace hil::stack
