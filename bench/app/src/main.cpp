// hilbench: hardware-in-the-loop bench for the motion stack. Subcommands register themselves
// from their own files (see command.hpp).
#include <cstdio>

#include "command.hpp"
#include "perf_command.hpp"
#include "record_command.hpp"
#include "replay_command.hpp"
#include "run_command.hpp"

int main(int argc, char** argv) {
  namespace app = hil::bench::app;
  CLI::App cli{"hilbench: hardware-in-the-loop test bench and firmware emulator for the motion stack"};
  cli.require_subcommand(1);
  int exit_code = app::kExitOk;
  app::add_frame_command(cli, exit_code);
  app::add_conform_command(cli, exit_code);
  app::add_run_command(cli, exit_code);
  app::add_perf_command(cli, exit_code);
  app::add_record_command(cli, exit_code);
  app::add_replay_command(cli, exit_code);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "hilbench: %s\nRun with --help for usage.\n", e.what());
    return app::kExitBadInput;
  }
  return exit_code;
}
