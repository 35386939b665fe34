#include "hil/bench/faults/inproc_link_faults.hpp"

#include <variant>

namespace hil::bench::faults {

bool has_link_faults(const faults::FaultTimeline& timeline) {
  for (const faults::FaultEntry& entry : timeline) {
    if (std::holds_alternative<faults::LinkFault>(entry.spec)) return true;
  }
  return false;
}

void RunTimeChannel::activate(std::size_t fault_index, const faults::LinkFaultKind& kind,
                              faults::FaultRng rng, std::uint64_t at_us) {
  channel_.activate(fault_index, kind, rng, origin_us_ + at_us);
}

void RunTimeChannel::deactivate(std::size_t fault_index, std::uint64_t at_us) {
  channel_.deactivate(fault_index, origin_us_ + at_us);
}

EngineLinks::EngineLinks(faults::FaultyEndpoint* channels, std::uint64_t origin_us) {
  if (channels == nullptr) return;
  // On the bench's end of the link outgoing is host to firmware.
  host_to_fw_.emplace(channels->outgoing(), origin_us);
  fw_to_host_.emplace(channels->incoming(), origin_us);
}

faults::FaultLinks EngineLinks::links() {
  return {host_to_fw_ ? &*host_to_fw_ : nullptr, fw_to_host_ ? &*fw_to_host_ : nullptr};
}

}  // namespace hil::bench::faults
