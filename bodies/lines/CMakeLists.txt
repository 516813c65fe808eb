# ped::muscle_lines: the 1D active muscles (issue 12): EHTM muscle-tendon complexes routed over the rigid bones of
# the assembled body along the shared paths of bodies/paths, as a force element; both engines.
ped_module(NAME muscle_lines
  SOURCES line_path.cpp muscle_lines.cpp
  PUBLIC_DEPS ped::core ped::engine_api ped::bodies ped::muscle_paths ped::soft_muscles ped::muscles Eigen3::Eigen fmt::fmt)
