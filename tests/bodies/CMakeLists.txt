# Tests of ped::bodies (the AM50 pedestrian body). Unit tests: one file per source file of bodies/.
# Validation: analytic beam theory on the flexible femur, quiet standing, Bullet vs ODE agreement.
ped_add_test(NAME bodies_kinematics_test SOURCES kinematics_test.cpp LIBS ped::bodies LABELS unit)
ped_add_test(NAME bodies_passive_test SOURCES passive_test.cpp LIBS ped::bodies yaml-cpp LABELS unit)
ped_add_test(NAME bodies_anthropometry_test SOURCES anthropometry_test.cpp LIBS ped::bodies LABELS unit)
ped_add_test(NAME bodies_model_test SOURCES model_test.cpp LIBS ped::bodies LABELS unit)
ped_add_test(NAME bodies_load_test SOURCES load_test.cpp LIBS ped::bodies yaml-cpp LABELS unit)
ped_add_test(NAME bodies_posture_test SOURCES posture_test.cpp LIBS ped::bodies LABELS unit)
ped_add_test(NAME bodies_measure_test SOURCES measure_test.cpp LIBS ped::bodies LABELS unit)
ped_add_test(NAME bodies_assemble_test SOURCES assemble_test.cpp LIBS ped::bodies ped::engine LABELS unit)
ped_add_test(NAME bodies_validation_test SOURCES validation_test.cpp LIBS ped::bodies ped::engine LABELS validation)
# The neck's moment-angle law against its source points (Hybrid III corridors from Mertz & Patrick 1971; Bishop 1994).
ped_add_test(NAME bodies_neck_validation_test SOURCES neck_validation_test.cpp LIBS ped::bodies LABELS validation)
ped_add_test(NAME bodies_passive_joints_test SOURCES passive_joints_test.cpp LIBS ped::bodies ped::engine LABELS unit)
