# ped::scenarios: the scenario file, the run loop and its outputs (CSV, summary.json, report.html, VTK series).
ped_module(NAME scenarios
  SOURCES scenario.cpp scenario_muscles.cpp placement.cpp checkpoint.cpp sim.cpp sim_muscles.cpp recorder.cpp recorders_body.cpp recorders_head.cpp recorders_loads.cpp recorders_muscles.cpp
          recorders_vtk.cpp energy_audit.cpp summary.cpp run_report.cpp run.cpp compare.cpp compare_page.cpp report.cpp vtk.cpp
  PUBLIC_DEPS ped::core ped::engine ped::bodies ped::soft_muscles ped::muscle_lines ped::muscles ped::vehicles ped::injury nlohmann_json::nlohmann_json
  PRIVATE_DEPS spdlog::spdlog Threads::Threads)
add_subdirectory(reproduce)
