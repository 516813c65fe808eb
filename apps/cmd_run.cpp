// pedimpact run SCENARIO.yaml [-o DIR] [--set key.path=value ...] [--data DIR]
#include <cstdio>
#include <filesystem>

#include <spdlog/spdlog.h>

#include "apps/command.h"
#include "apps/signals.h"
#include "engine/core/error.h"
#include "engine/core/output.h"
#include "scenarios/run.h"
#include "scenarios/scenario.h"

namespace ped::app {

namespace {

struct RunArgs {
  std::vector<std::string> scenarios;
  std::string out_dir;
  std::vector<std::string> overrides;
  std::string data_dir;
  bool no_report = false;
};

}  // namespace

void add_run_command(CLI::App& app, Registry& reg) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* sub = app.add_subcommand("run", "Run impact scenarios (YAML) and write one results directory each");
  sub->add_option("scenario", args->scenarios,
                  "Scenario file(s) (YAML), e.g. scenarios/paper-fcr-20kmh.yaml or scenarios/tb024/*.yaml")
      ->required();
  sub->add_option("-o,--output", args->out_dir,
                  "Output directory [results/<scenario name>]; with several scenarios, the parent of one folder each");
  sub->add_option("--set", args->overrides, "Override a key: --set vehicle.speed_kmh=40 (repeatable)")
      ->type_name("KEY.PATH=VALUE");
  sub->add_flag("--no-report", args->no_report, "Do not write report.html");
  sub->add_option("--data", args->data_dir,
                  "Data directory with bodies/, vehicles/ and injury/ (e.g. a copy with changed materials) [the "
                  "source tree's data/]")
      ->check(CLI::ExistingDirectory);
  sub->footer(
      "Outputs: summary.json (status, injury metrics, resolved scenario), trajectories.csv, joints.csv, "
      "timeseries.csv, run.log, report.html.\nExit codes: 0 normal termination, 1 error termination, 2 bad input.");
  reg.add(sub, [args]() -> int {
    // Every scenario is loaded and validated before any output directory is touched: bad input writes nothing.
    std::vector<scenarios::Scenario> list;
    const std::string data = args->data_dir.empty() ? scenarios::RunOptions{}.data_dir : args->data_dir;
    for (const auto& f : args->scenarios) list.push_back(scenarios::load_scenario(f, args->overrides, data));
    const bool many = list.size() > 1;
    catch_signals();
    int failed = 0;
    for (const auto& s : list) {
      const std::filesystem::path base = std::filesystem::path(args->out_dir.empty() ? "results" : args->out_dir);
      const std::string dir = (many || args->out_dir.empty()) ? (base / s.name).string() : args->out_dir;
      output::Progress progress(s.simulation.duration_s, "pedimpact run " + s.name);
      const std::string reason = output::run_in_directory(dir, "run", [&](output::RunDirectory& out) {
        out.summary()["scenario_file"] = s.source;
        out.summary()["scenario"] = s.resolved_yaml;
        out.log().info("scenario {} ({}), overrides: {}", s.name, s.source, fmt::join(args->overrides, " "));
        scenarios::RunOptions opt;
        opt.report = !args->no_report;
        opt.data_dir = data;
        opt.on_sample = [&progress](double t) {
          progress.update(t);
          return !interrupted();
        };
        return scenarios::run_scenario(s, &out, opt).reason;
      });
      const bool ok = reason.empty();
      progress.done();
      failed += ok ? 0 : 1;
      std::printf("pedimpact run %s: %s; results in %s\n", s.name.c_str(), ok ? "normal termination" : "error termination",
                  dir.c_str());
      if (interrupted()) break;
    }
    return failed == 0 ? 0 : 1;
  });
}

}  // namespace ped::app
