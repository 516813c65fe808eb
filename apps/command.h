// The pedimpact command line: each subcommand registers itself here and runs after parsing.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace ped::app {

/// What a subcommand does once the command line is parsed; returns the process exit code.
/// Throw ped::InputError for bad input (exit 2); return 1 for a run that ended in error termination.
using Action = std::function<int()>;

struct Registry {
  struct Entry {
    CLI::App* sub;
    Action action;
  };
  std::vector<Entry> entries;
  void add(CLI::App* sub, Action action) { entries.push_back({sub, std::move(action)}); }
};

// One function per subcommand, each in apps/cmd_<name>.cpp.
void add_compare_command(CLI::App& app, Registry& reg);
void add_injury_command(CLI::App& app, Registry& reg);
void add_muscle_command(CLI::App& app, Registry& reg);
void add_reproduce_command(CLI::App& app, Registry& reg);
void add_run_command(CLI::App& app, Registry& reg);
/// Names reserved for later issues (sweep, validate): they say so and exit 2.
void add_reserved_commands(CLI::App& app, Registry& reg);

}  // namespace ped::app
