// Whole-run benchmark of the impact scenario (issue "vehicles and the impact scenario"): wall and CPU time of the
// paper's case (FCR 20 km/h, 300 ms simulated) and of FCR 40 km/h, passive, on each engine, one core: the rigid
// body, and on bullet the body with the soft leg-muscle volumes (`bullet-soft`: the scenario's 8/2 muscle mesh;
// `soft-12x3`: the muscle library's default mesh, 20 km/h at 1 kHz output only).
// Targets: rigid-only <= 0.3 s per run (real time or faster); soft leg muscles <= 30 s per run. Prints steps,
// bodies, soft nodes and time per step.
// Output sampling is measured separately (10 kHz, as shipped, and 1 kHz) because writing the CSVs is part of a run.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "scenarios/run.h"
#include "scenarios/scenario.h"

int main(int argc, char** argv) {
  const std::string root = argc > 1 ? argv[1] : PED_DATA_DIR "/..";
  const std::string file = root + "/scenarios/paper-fcr-20kmh.yaml";
  std::printf("pedimpact whole-run benchmark (targets per 300 ms run, one core: rigid-only <= 0.3 s, soft <= 30 s)\n");
  std::printf("%-11s %-6s %-8s %8s %8s %7s %10s %10s %12s\n", "body", "km/h", "output", "steps", "bodies", "nodes",
              "wall [s]", "CPU [s]", "us/step");
  for (const char* backend : {"ode", "bullet", "bullet-soft", "soft-12x3"})
    for (const char* speed : {"20", "40"})
      for (const char* rate : {"10000", "1000"}) {
        const bool fine = std::string(backend) == "soft-12x3";
        const bool soft = fine || std::string(backend) == "bullet-soft";
        if (fine && (std::string(speed) != "20" || std::string(rate) != "1000")) continue;
        std::vector<std::string> set{std::string("simulation.backend=") + (soft ? "bullet" : backend),
                                     std::string("body.soft_muscles=") + (soft ? "true" : "false"),
                                     std::string("vehicle.speed_kmh=") + speed,
                                     std::string("output.sample_rate_hz=") + rate};
        if (fine) {
          set.push_back("body.muscle_mesh.elements_per_length=12");
          set.push_back("body.muscle_mesh.cross_section_cells=3");
        }
        const auto s = ped::scenarios::load_scenario(file, set);
        const auto dir = std::filesystem::temp_directory_path() / "ped_bench_run";
        std::filesystem::remove_all(dir);
        ped::output::RunDirectory out(dir.string(), "run");
        ped::scenarios::RunOptions opt;
        opt.report = false;
        const auto w0 = std::chrono::steady_clock::now();
        const std::clock_t c0 = std::clock();
        const auto result = ped::scenarios::run_scenario(s, &out, opt);
    const bool ok = result.ok();
    if (ok) out.finish_normal(); else out.finish_error(result.reason);
        const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
        const auto steps = out.summary()["steps"].get<long>();
        std::printf("%-11s %-6s %-8s %8ld %8d %7ld %10.3f %10.3f %12.1f%s\n", backend, speed, rate, steps,
                    out.summary()["body_count"].get<int>(), out.summary().value("soft_nodes", 0L), wall, cpu,
                    1e6 * cpu / double(steps), ok ? "" : "  (error termination)");
        std::fflush(stdout);
      }
  return 0;
}
