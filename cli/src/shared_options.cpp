#include "hil/cli/shared_options.hpp"

#include "hil/cli/whole_number.hpp"

namespace hil::cli {
namespace {

constexpr const char* kSeedHelp =
    "Seed of the emulated robot's sensor noise and motor spread (in a bench run also of the "
    "seeded faults)";

}  // namespace

CLI::Option* add_seed_option(CLI::App& app, std::optional<std::uint64_t>& seed,
                             const std::string& when_absent) {
  return app.add_option("--seed", seed, std::string(kSeedHelp) + "; " + when_absent)
      ->transform(whole_number(0));
}

CLI::Option* add_seed_option(CLI::App& app, std::uint64_t& seed) {
  return app.add_option("--seed", seed, kSeedHelp)->transform(whole_number(0))->capture_default_str();
}

CLI::Option* add_plant_option(CLI::App& app, std::string& plant_file, const std::string& use) {
  return app
      .add_option("--plant", plant_file,
                  "Plant file, the emulator's robot (docs/plant-file.md), e.g. "
                  "fixtures/plants/mecanum.yaml: " + use)
      ->check(CLI::ExistingFile);
}

CLI::Option* add_hilemu_option(CLI::App& app, std::string& executable) {
  return app
      .add_option("--hilemu", executable,
                  "The hilemu executable to start (default: the one next to hilbench)")
      ->check(CLI::ExistingFile);
}

CLI::Option* add_jobs_option(CLI::App& app, unsigned& jobs, const std::string& what) {
  return app.add_option("-j", jobs, what)->transform(whole_number(1, kMaxJobs))->capture_default_str();
}

}  // namespace hil::cli
