// pedimpact reproduce paper [-o DIR] [--quick] [-j N] [--set key.path=value ...]
// The seed paper's experiments (scenarios/reproduce/reproduce.h): the single-volume rigs, the gait swings, the
// impacts from the swings' peaks; paper.json and paper.html in DIR, each run in DIR/<run>/.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "apps/command.h"
#include "apps/signals.h"
#include "engine/core/error.h"
#include "engine/core/output.h"
#include "scenarios/reproduce/paper_page.h"
#include "scenarios/reproduce/reproduce.h"

namespace ped::app {

namespace {

struct ReproduceArgs {
  std::string what;
  std::string out_dir;
  bool quick = false;
  int jobs = 0;
  std::vector<std::string> overrides;
};

int reproduce(const ReproduceArgs& a) {
  if (a.what != "paper")
    throw InputError("reproduce: unknown experiment '" + a.what + "' (expected: paper, the seed paper 26-0163)");
  reproduce::ReproduceOptions opt;
  opt.quick = a.quick;
  opt.out_dir = a.out_dir.empty() ? std::string(a.quick ? "results/reproduce-paper-quick" : "results/reproduce-paper")
                                  : a.out_dir;
  opt.jobs = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  opt.overrides = a.overrides;
  opt.on_run = [](const std::string& line) {
    std::printf("  %s\n", line.c_str());
    std::fflush(stdout);
  };
  opt.on_sample = [](double) { return !interrupted(); };
  opt.keep_going = [] { return !interrupted(); };
  catch_signals();
  std::printf("pedimpact reproduce paper (%s): %d run%s at a time, into %s\n", a.quick ? "quick" : "full", opt.jobs,
              opt.jobs == 1 ? "" : "s", opt.out_dir.c_str());
  std::fflush(stdout);
  const reproduce::Reproduction r = reproduce::reproduce_paper(opt);
  const std::filesystem::path dir(opt.out_dir);
  const nlohmann::json j = reproduce::paper_json(r);
  output::write_json_atomic((dir / "paper.json").string(), j);
  reproduce::write_paper_html(r, (dir / "paper.html").string());
  const auto& s = j["summary"];
  std::printf("pedimpact reproduce paper: %d of %d items agree with the paper, %d disagree (with the reason), %d not "
              "measured; checks failed: %d; %s; %s/paper.html\n",
              s["agree"].get<int>(), s["items"].get<int>(), s["disagree"].get<int>(), s["not_measured"].get<int>(),
              s["checks_failed"].get<int>(), r.runs_ok() ? "every run in normal termination" : "runs in error termination",
              opt.out_dir.c_str());
  return r.runs_ok() && r.checks_ok() ? 0 : 1;
}

}  // namespace

void add_reproduce_command(CLI::App& app, Registry& reg) {
  auto args = std::make_shared<ReproduceArgs>();
  CLI::App* sub = app.add_subcommand(
      "reproduce", "Reproduce the seed paper's experiments and set ours beside its results: pedimpact reproduce paper");
  sub->add_option("what", args->what, "What to reproduce: paper (the seed paper 26-0163)")->required();
  sub->add_option("-o,--output", args->out_dir,
                  "Output directory [results/reproduce-paper, --quick: results/reproduce-paper-quick]");
  sub->add_flag("--quick", args->quick,
                "Coarser rig mesh (8/2), shorter settles, fewer force-length points, swings to 150 ms (a few minutes)");
  sub->add_option("-j,--jobs", args->jobs, "Runs at the same time [all cores]")->check(CLI::Range(1, 1024));
  sub->add_option("--set", args->overrides,
                  "Override a key of every swing and impact run: --set simulation.dt_s=5e-5 (repeatable)")
      ->type_name("KEY.PATH=VALUE")
      ->allow_extra_args(false);
  sub->footer(
      "Outputs: DIR/paper.json, DIR/paper.html, DIR/<run>/ per run (rigs-*, swing-*, to-peak-*, impact-*).\n"
      "Exit codes: 0 every run in normal termination and every check passed (disagreements with the paper are\n"
      "results, reported with their reasons), 1 a run in error termination or a check failed, 2 bad input.");
  reg.add(sub, [args]() -> int { return reproduce(*args); });
}

}  // namespace ped::app
