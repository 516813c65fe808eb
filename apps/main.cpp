// pedimpact: the command line. Subcommands register in apps/cmd_<name>.cpp (see command.h).
//
// Exit codes: 0 normal termination; 1 error termination (numerical failure or internal error; the run
// directory keeps what was written and summary.json says why); 2 bad input (one clear message).
#include <cstdio>
#include <exception>

#include "apps/command.h"
#include "engine/core/error.h"

#ifndef PED_VERSION
#define PED_VERSION "unknown"
#endif

int main(int argc, char** argv) {
  CLI::App app{"pedimpact " PED_VERSION
               ": pedestrian-vehicle impact scenarios with active human body models (Bullet, ODE, EHTM muscles)",
               "pedimpact"};
  app.set_version_flag("--version", "pedimpact " PED_VERSION);
  app.require_subcommand(1, 1);
  app.fallthrough(false);

  ped::app::Registry reg;
  ped::app::add_run_command(app, reg);
  ped::app::add_compare_command(app, reg);
  ped::app::add_injury_command(app, reg);
  ped::app::add_muscle_command(app, reg);
  ped::app::add_reproduce_command(app, reg);
  ped::app::add_reserved_commands(app, reg);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "pedimpact: error: %s (see pedimpact --help)\n", e.what());
    return 2;
  }

  for (const auto& entry : reg.entries) {
    if (!entry.sub->parsed()) continue;
    try {
      return entry.action();
    } catch (const ped::InputError& e) {
      std::fprintf(stderr, "pedimpact %s: error: %s\n", entry.sub->get_name().c_str(), e.what());
      return 2;
    } catch (const ped::NumericalError& e) {
      std::fprintf(stderr, "pedimpact %s: error termination: %s\n", entry.sub->get_name().c_str(), e.what());
      return 1;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "pedimpact %s: error termination: internal error: %s\n", entry.sub->get_name().c_str(),
                   e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "pedimpact: error: no command given (see pedimpact --help)\n");
  return 2;
}
