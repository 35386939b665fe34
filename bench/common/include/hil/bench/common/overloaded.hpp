#pragma once
// Builds one visitor out of lambdas, one per alternative, so std::visit over a variant (a fault
// kind, a decoded protocol message) lists every case in place.

namespace hil::bench::common {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

}  // namespace hil::bench::common
