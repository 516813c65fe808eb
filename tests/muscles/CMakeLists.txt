# Tests of ped::muscles. Unit: one file per source file. Validation: Günther et al. 2007 piglet experiments
# and the observed order of forward Euler. Regression: the measured CVODE/Euler errors.
foreach(t IN ITEMS activation controller curve ehtm ehtm_modified mat_s15 mat_156 muscle parameter_sets rig roots)
  ped_add_test(NAME muscles_${t}_test SOURCES ${t}_test.cpp LIBS ped::muscles LABELS unit)
endforeach()
ped_add_test(NAME muscles_guenther2007_validation_test SOURCES guenther2007_validation_test.cpp
             LIBS ped::muscles LABELS validation)
ped_add_test(NAME muscles_integrator_convergence_test SOURCES integrator_convergence_test.cpp
             LIBS ped::muscles LABELS validation)
ped_add_test(NAME muscles_integrator_accuracy_regression_test SOURCES integrator_accuracy_regression_test.cpp
             LIBS ped::muscles LABELS regression)
