# The pedimpact command line. Each subcommand lives in cmd_<name>.cpp.
add_executable(pedimpact main.cpp signals.cpp cmd_run.cpp cmd_compare.cpp cmd_injury.cpp cmd_muscle.cpp cmd_reproduce.cpp cmd_reserved.cpp)
target_link_libraries(pedimpact PRIVATE ped::scenarios ped::reproduce ped::soft_rig ped::injury ped::muscles ped::core CLI11::CLI11 spdlog::spdlog
                                        yaml-cpp ped_warnings)
target_include_directories(pedimpact PRIVATE ${PED_SOURCE_ROOT})
target_compile_definitions(pedimpact PRIVATE PED_VERSION="${PROJECT_VERSION}")
