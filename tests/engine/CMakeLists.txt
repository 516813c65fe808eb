# Engine tests: unit (one file per source file; the thread tests) and validation (analytic solutions, Bullet
# vs ODE). Every parameterised test runs on bullet (deformable world), bullet (discrete world) and ode.
ped_add_test(NAME engine_world_test SOURCES world_test.cpp LIBS ped::engine LABELS unit)
ped_add_test(NAME engine_kinematics_test SOURCES kinematics_test.cpp LIBS ped::engine_api LABELS unit)
ped_add_test(NAME engine_geometry_test SOURCES geometry_test.cpp LIBS ped::engine_api LABELS unit)
ped_add_test(NAME engine_validation_test SOURCES validation_test.cpp LIBS ped::engine LABELS validation)
ped_add_test(NAME engine_threads_test SOURCES threads_test.cpp LIBS ped::engine Threads::Threads LABELS unit)
# Soft bodies (issue 5, Bullet deformable world)
ped_add_test(NAME engine_soft_body_test SOURCES soft_body_test.cpp LIBS ped::engine LABELS unit)
ped_add_test(NAME engine_soft_bar_test SOURCES soft_bar_test.cpp LIBS ped::engine LABELS validation)
ped_add_test(NAME engine_soft_fibre_test SOURCES soft_fibre_test.cpp LIBS ped::engine LABELS validation)
ped_add_test(NAME engine_soft_contact_test SOURCES soft_contact_test.cpp LIBS ped::engine LABELS validation)
ped_add_test(NAME engine_soft_contact_filter_test SOURCES soft_contact_filter_test.cpp LIBS ped::engine LABELS unit)
ped_add_test(NAME engine_soft_thread_test SOURCES soft_thread_test.cpp LIBS ped::engine Threads::Threads
             LABELS unit)
