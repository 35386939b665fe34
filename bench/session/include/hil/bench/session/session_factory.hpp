#pragma once
// The real-time session a link spec names (`inproc` is the InprocSession's, which its owner
// builds with its own endpoint decorators, seen through InprocRunSession):
//   pty                hilemu spawned on a fresh pty, with its control channel (ground truth,
//                      plant faults)
//   can:IFACE          hilemu spawned on that SocketCAN interface (board node 1, SPEC.md), with
//                      its control channel
//   pty:PATH, serial:PATH@BAUD
//                      a firmware the bench did not start (a hilemu already running, a real
//                      board): real time, no ground truth, no plant faults
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hil/bench/session/inproc_session.hpp"
#include "hil/bench/session/realtime_session.hpp"
#include "hil/transport/link_spec.hpp"
#include "hil/transport/result.hpp"

namespace hil::bench::session {

struct SessionRequest {
  transport::LinkSpec link = transport::InprocLink{};
  // The emulator and the robot: run in process, or given to a spawned hilemu (firmware.link is
  // then the link's medium, whatever it says).
  InprocSessionConfig emulator;
  // For a spawned hilemu: the plant file, and the map file replacing its map (empty: the plant
  // file's own); the wiring it gets is emulator.plant.wiring, in full.
  std::string plant_file;
  std::string map_file;
  std::filesystem::path hilemu;  // empty: hilemu_client::find_hilemu()
};

// hilemu's command line for a request, serving `served` (a PtySpawnLink or a CanLink).
[[nodiscard]] std::vector<std::string> hilemu_arguments(const SessionRequest& request,
                                                        const transport::LinkSpec& served);

// The session, or what failed (the link is `inproc`, a device would not open, hilemu would not
// start) and what to do. Throws std::invalid_argument (from the stack) when the robot cannot be
// driven.
[[nodiscard]] transport::Result<std::unique_ptr<RealtimeSession>> open_realtime_session(
    const SessionRequest& request);

}  // namespace hil::bench::session
