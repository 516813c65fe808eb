// Full-body soft-muscle benchmark (issue "soft 3D muscle volumes"): wall time per simulated 100 ms of quiet standing,
// AM50 with the 20 soft leg-muscle volumes on Bullet, at the default mesh resolution and two finer ones.
// Target (2-core machine class, one core): <= 10 s per simulated 100 ms at the default resolution.
// Prints node and tet counts, the time per node and step, and the share spent inside World::step() (Bullet's
// deformable solver, contact and anchors; the rest is our own code: passive joint loads, outputs).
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
  const double duration = argc > 2 ? std::stod(argv[2]) : 0.1;
  const std::string file = root + "/scenarios/standing.yaml";
  struct Res {
    const char* label;
    std::vector<std::string> set;
  };
  const std::vector<Res> cases{
      {"rigid", {"body.soft_muscles=false"}},
      {"default", {}},
      {"finer-1", {"body.muscle_mesh.elements_per_length=16", "body.muscle_mesh.cross_section_cells=4"}},
      {"finer-2", {"body.muscle_mesh.elements_per_length=20", "body.muscle_mesh.cross_section_cells=5"}},
  };
  std::printf("pedimpact full-body soft-muscle benchmark: quiet standing, %.0f ms simulated, dt 1e-4 s, bullet\n",
              duration * 1e3);
  std::printf("target: <= 10 s wall per simulated 100 ms at the default resolution (one core)\n");
  std::printf("%-8s %7s %7s %6s %8s %12s %12s %10s %14s\n", "mesh", "nodes", "tets", "sub", "steps", "wall/100ms",
              "CPU/100ms", "engine %", "us/(node*step)");
  for (const auto& c : cases) {
    auto set = c.set;
    set.push_back("simulation.duration_s=" + std::to_string(duration));
    set.push_back("output.sample_rate_hz=1000");
    const auto s = ped::scenarios::load_scenario(file, set);
    const auto dir = std::filesystem::temp_directory_path() / "ped_bench_soft_body";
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
    const auto& sm = out.summary();
    const long steps = sm["steps"].get<long>();
    const long nodes = sm.value("soft_nodes", 0L), tets = sm.value("soft_tets", 0L);
    const double per100 = 0.1 / sm["simulated_time_s"].get<double>();
    std::printf("%-8s %7ld %7ld %6d %8ld %10.2f s %10.2f s %9.1f%% %14.3f%s\n", c.label, nodes, tets,
                sm["substeps"].get<int>(), steps, wall * per100, cpu * per100,
                100.0 * sm["engine_step_wall_s"].get<double>() / wall,
                nodes > 0 ? 1e6 * cpu / (double(nodes) * double(steps)) : 0.0, ok ? "" : "  (error termination)");
    std::fflush(stdout);
  }
  return 0;
}
