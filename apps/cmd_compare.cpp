// pedimpact compare SCENARIO.yaml [--models passive,1d,hybrid] [--variant NAME:key=value[,key=value...]]...
//                  [-o DIR] [-j N] [--set key.path=value ...] [--no-report]
// One scenario run once per muscle model or variant, in parallel, each into DIR/NAME/; then comparison.json and
// comparison.html in DIR (scenarios/compare.h).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "apps/command.h"
#include "apps/signals.h"
#include "engine/core/output.h"
#include "scenarios/compare.h"

namespace ped::app {

namespace {

struct CompareArgs {
  std::string scenario;
  std::vector<std::string> models, variants, overrides;
  std::string out_dir;
  int jobs = 0;
  bool no_report = false;
};

int compare(const CompareArgs& a) {
  // Everything is parsed and every variant's scenario loaded before any folder is made: bad input writes nothing.
  const std::vector<std::string> models = a.models.empty() && a.variants.empty() ? std::vector<std::string>{"passive"} : a.models;
  const auto variants = scenarios::parse_variants(models, a.variants);
  const auto list = scenarios::load_variants(a.scenario, variants, a.overrides);
  const std::string name = list.front().name;
  scenarios::CompareOptions opt;
  opt.out_dir = a.out_dir.empty() ? (std::filesystem::path("results") / ("compare-" + name)).string() : a.out_dir;
  opt.jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  opt.run.report = !a.no_report;
  opt.run.on_sample = [](double) { return !interrupted(); };
  catch_signals();
  // run_compare() never runs more at a time than there are runs.
  const int at_a_time = std::min(opt.jobs, static_cast<int>(variants.size()));
  std::printf("pedimpact compare %s: %zu run%s, %d at a time, into %s\n", name.c_str(), variants.size(),
              variants.size() == 1 ? "" : "s", at_a_time, opt.out_dir.c_str());
  std::fflush(stdout);
  const auto runs = scenarios::run_compare(list, variants, opt);
  std::filesystem::create_directories(opt.out_dir);
  output::write_json_atomic((std::filesystem::path(opt.out_dir) / "comparison.json").string(),
                            scenarios::comparison_json(name, runs));
  scenarios::write_comparison_html(name, runs, (std::filesystem::path(opt.out_dir) / "comparison.html").string());
  int failed = 0;
  for (const auto& r : runs) {
    const std::string status = r.summary.value("status", std::string(output::kError));
    const std::string reason = r.summary.value("reason", std::string());
    std::printf("  %-16s %s%s%s\n", r.variant.name.c_str(), status.c_str(), reason.empty() ? "" : ": ", reason.c_str());
    failed += status == output::kNormal ? 0 : 1;
  }
  std::printf("pedimpact compare %s: %d of %zu runs in normal termination; %s/comparison.html\n", name.c_str(),
              static_cast<int>(runs.size()) - failed, runs.size(), opt.out_dir.c_str());
  return failed == 0 ? 0 : 1;
}

}  // namespace

void add_compare_command(CLI::App& app, Registry& reg) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* sub = app.add_subcommand(
      "compare", "Run one scenario once per muscle model or variant, side by side (comparison.json, comparison.html)");
  sub->add_option("scenario", args->scenario, "Scenario file (YAML), e.g. scenarios/paper-fcr-20kmh.yaml")->required();
  sub->add_option("--models", args->models,
                  "Muscle models, comma-separated: passive, 1d (hybrid: not in this version) [passive when no "
                  "--variant is given]")
      ->type_name("LIST");
  sub->add_option("--variant", args->variants,
                  "A variant: NAME:key=value[,key=value...] (repeatable), e.g. rigid:body.soft_muscles=false")
      ->type_name("NAME:KEY=VALUE,...")
      ->allow_extra_args(false);
  sub->add_option("-o,--output", args->out_dir, "Output directory [results/compare-<scenario name>]: DIR/NAME per run");
  sub->add_option("-j,--jobs", args->jobs, "Runs at the same time [all cores]")->check(CLI::Range(1, 1024));
  sub->add_option("--set", args->overrides, "Override a key for every run: --set vehicle.speed_kmh=40 (repeatable)")
      ->type_name("KEY.PATH=VALUE")
      ->allow_extra_args(false);
  sub->add_flag("--no-report", args->no_report, "Do not write each run's report.html");
  sub->footer(
      "Outputs: DIR/NAME/ (a run directory each), DIR/comparison.json, DIR/comparison.html.\n"
      "Exit codes: 0 all runs in normal termination, 1 one or more in error termination, 2 bad input (nothing run).");
  reg.add(sub, [args]() -> int { return compare(*args); });
}

}  // namespace ped::app
