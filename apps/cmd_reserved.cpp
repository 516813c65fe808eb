// Subcommand names reserved for the coming issues. Each has its --help text now and says plainly that it is
// not in this version yet (exit code 2), so scripts written against the final interface fail loudly.
#include <cstdio>
#include <string>

#include "apps/command.h"
#include "engine/core/error.h"

namespace ped::app {

namespace {

struct Reserved {
  const char* name;
  const char* description;
};

constexpr Reserved kReserved[] = {
    {"sweep", "Run a study (a sweep over scenario keys) on all cores or an MPI cluster, resumable"},
    {"validate", "Run the validation suite (analytic cases, second engine, published experiments) and report"},
};

}  // namespace

void add_reserved_commands(CLI::App& app, Registry& reg) {
  for (const auto& r : kReserved) {
    CLI::App* sub = app.add_subcommand(r.name, std::string(r.description) + " [not in this version yet]");
    sub->allow_extras();
    const std::string name = r.name;
    reg.add(sub, [name]() -> int {
      throw InputError("'" + name + "' is reserved for a later pedimpact version and is not available in this build");
    });
  }
}

}  // namespace ped::app
