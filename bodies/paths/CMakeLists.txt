# ped::muscle_paths: what the soft volumes and the 1D muscles share (issue 12): the OpenSim model reader, the
# mapping of its body frames onto the AM50 frames, cylinder wrapping, and the muscles' paths with their
# AM50-scaled Hill parameters (one source of truth for both representations). engine/api only.
ped_module(NAME muscle_paths
  SOURCES osim.cpp am50_map.cpp wrap.cpp muscle_path.cpp
  PUBLIC_DEPS ped::core Eigen3::Eigen fmt::fmt ped::engine_api
  PRIVATE_DEPS pugixml::pugixml)
