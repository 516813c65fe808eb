# Tests of ped::muscle_lines (bodies/lines): the 1D EHTM muscles routed over the rigid bones.
#  * line_path_test (unit): the path geometry on engine bodies against finite differences (moment = F x moment
#    arm, wrapped and unwrapped; rate = dL/dt), the forces' equilibrium, the input error of a short path;
#  * muscle_lines_test.cpp, built twice:
#      bodies_lines_muscle_lines_test (unit): the element's energy account, the AM50 plan, the stability refusal;
#      bodies_lines_muscle_lines_validation_test (validation, PED_MUSCLE_LINES_VALIDATION): one EHTM between two
#      fixed bodies against the `pedimpact muscle` isometric rigs (data/muscles/rigs) to 1 % of the peak force.
ped_add_test(NAME bodies_lines_line_path_test SOURCES line_path_test.cpp LIBS ped::muscle_lines ped::engine
             LABELS unit)
ped_add_test(NAME bodies_lines_muscle_lines_test SOURCES muscle_lines_test.cpp LIBS ped::muscle_lines ped::engine
             LABELS unit)
ped_add_test(NAME bodies_lines_muscle_lines_validation_test SOURCES muscle_lines_test.cpp
             LIBS ped::muscle_lines ped::engine LABELS validation)
target_compile_definitions(bodies_lines_muscle_lines_validation_test PRIVATE PED_MUSCLE_LINES_VALIDATION=1)
ped_add_test(NAME bodies_lines_moment_arm_validation_test SOURCES moment_arm_validation_test.cpp
             LIBS ped::muscle_lines ped::engine LABELS validation)
