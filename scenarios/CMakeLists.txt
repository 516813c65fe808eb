# ped::scenarios: the scenario file, the run loop and its outputs (CSV, summary.json, report.html, VTK series).
ped_module(NAME scenarios
  SOURCES scenario.cpp run.cpp report.cpp vtk.cpp
  PUBLIC_DEPS ped::core ped::engine
  PRIVATE_DEPS ped::bodies ped::soft_muscles ped::vehicles ped::injury nlohmann_json::nlohmann_json spdlog::spdlog)
