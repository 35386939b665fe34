#pragma once
// The Wireshark dissector of the wire protocol (Lua), generated from the message table like the
// SPEC tables and the golden vectors: protocol/wireshark/hilbench.lua, installed under
// share/hilbench/wireshark/. A test compares the checked-in file with what the table renders.
#include <string>
#include <string_view>

#include "hil/protocol/descriptor.hpp"

namespace hil::protocol::text {

inline constexpr std::string_view kDissectorPath = "protocol/wireshark/hilbench.lua";

// Display-filter name of a field's logical value: "hilbench.motor_pwm.duty_counts".
std::string wireshark_field_name(const MessageDescriptor& message, const FieldDescriptor& field);
// Display-filter name of a message (present on every record of it): "hilbench.motor_pwm".
std::string wireshark_message_name(const MessageDescriptor& message);

std::string render_wireshark_dissector();

}  // namespace hil::protocol::text
