# ped::reproduce: `pedimpact reproduce paper` (the seed paper's experiments as stages, measured against
# data/papers/<paper>.yaml, written as paper.json and paper.html).
ped_module(NAME reproduce
  SOURCES paper_items.cpp measure.cpp reproduce.cpp paper_page.cpp
  PUBLIC_DEPS ped::scenarios ped::soft_rig nlohmann_json::nlohmann_json
  PRIVATE_DEPS yaml-cpp Threads::Threads)
target_compile_definitions(ped_reproduce PUBLIC PED_SCENARIO_DIR="${PED_SOURCE_ROOT}/scenarios")
