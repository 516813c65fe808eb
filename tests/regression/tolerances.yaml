# Tolerances of the regression tier (tests/regression/scenarios_regression_test.cpp): one per quantity stored in
# tests/regression/references/*.json, with its unit and why.
#
# The runs are deterministic on one machine (the same build gives bit-identical numbers run after run); these
# tolerances are only for what a different compiler, optimiser, CPU or library version (Bullet, ODE, SUNDIALS,
# libm) may change in the last digits, amplified by contact and the HIC's windowing. They are kept tight enough to
# catch a model change: A MODEL CHANGE (data, laws, solver settings, the run layer's physics) MUST REGENERATE THE
# REFERENCES (bash tests/regression/regenerate.sh BUILD_DIR) and the diff of references/ is reviewed and committed
# with it. Never widen a tolerance to make a model change pass.
#
# kind:  relative  |value - reference| <= max(value * |reference|, floor)   (floor in `unit`, for values near 0)
#        absolute  |value - reference| <= value                             (in `unit`)
#        exact     equal (strings, booleans, integers, null)
# A quantity in a reference without an entry here is a test failure, as is a quantity the run gives that its
# reference lacks (regenerate).
quantities:
  # --- every run
  status:
    kind: exact
    unit: "-"
    why: "normal termination / error termination: a run that starts failing is a failure whatever its numbers"
  steps:
    kind: exact
    unit: "-"
    why: "duration / dt: an integer fixed by the scenario"
  energy_error_max:
    kind: absolute
    value: 0.002
    unit: "-"
    why: >-
      0.2 percentage points of the energy-audit residual (a fraction of max(kinetic energy, any element's work));
      measured 0.1-6.3 % (TB024 bullet 0.3-1.6 %, ode 1.6-5.6 %, paper case 0.5 %, gait-start 6.3 %): a different
      accounting or a change of the contact dissipation moves it by more

  # --- impacts: head
  hic15:
    kind: relative
    value: 0.005
    floor: 0.5
    unit: "-"
    why: "0.5 %: the HIC integral over the CFC 1000-filtered head acceleration; a model change moves it by more"
  hic15_t1_s:
    kind: absolute
    value: 1.0e-4
    unit: s
    why: "0.1 ms: one step (dt = 0.1 ms); a window that moves by more is a different head impact"
  hic15_t2_s:
    kind: absolute
    value: 1.0e-4
    unit: s
    why: "0.1 ms: one step (dt = 0.1 ms)"
  hic36:
    kind: relative
    value: 0.005
    floor: 0.5
    unit: "-"
    why: "0.5 %, as HIC15"
  head_acc_peak_g:
    kind: relative
    value: 0.005
    floor: 0.05
    unit: g
    why: "0.5 %: the peak of the filtered resultant head acceleration"
  hic15_head_contact_share:
    kind: absolute
    value: 0.01
    unit: "-"
    why: "one hundredth of the HIC15 window (0.15 ms of a 15 ms window) with the head on the vehicle"
  hic15_spike_warning:
    kind: exact
    unit: "-"
    why: >-
      summary.json has hic15_warning for a spike or a run without head contact (RunResult HeadFacts::warning_kind
      "spike" or "no_head_contact"): the HIC15 window is an impulsive spike (shorter than 1 ms or without head
      contact), not a head-impact pulse (a boolean; a warning only for a joint at an engine limit inside the window
      does not count)
  head_impact_time_s:
    kind: absolute
    value: 1.0e-4
    unit: s
    why: "0.1 ms: one step; the first head-vehicle contact after first contact"
  head_impact_zone:
    kind: exact
    unit: "-"
    why: "the vehicle zone the head first touches (a string)"
  wad_head_m:
    kind: absolute
    value: 1.0e-3
    unit: m
    why: "1 mm of wrap-around distance (the trajectory's tolerance)"
  head_impact_speed_mps:
    kind: relative
    value: 0.005
    floor: 0.01
    unit: m/s
    why: "0.5 %: the head's speed relative to the vehicle at head impact"

  # --- impacts: vehicle contact
  first_contact_time_s:
    kind: absolute
    value: 1.0e-4
    unit: s
    why: "0.1 ms: one step; the placement's bisection puts it at vehicle.first_contact_time_s"
  first_contact_zone:
    kind: exact
    unit: "-"
    why: "the vehicle zone touched first (a string)"

  # --- impacts: legs
  femur_force_peak_N:
    kind: relative
    value: 0.01
    floor: 1.0
    unit: N
    why: "1 %: peak resultant shear of the struck femur's headline section"
  femur_moment_peak_Nm:
    kind: relative
    value: 0.01
    floor: 0.1
    unit: N m
    why: "1 %: peak resultant bending moment of the struck femur's headline section"
  tibia_force_peak_N:
    kind: relative
    value: 0.01
    floor: 1.0
    unit: N
    why: "1 %, as the femur"
  tibia_moment_peak_Nm:
    kind: relative
    value: 0.01
    floor: 0.1
    unit: N m
    why: "1 %, as the femur"
  knee_bending_max_deg:
    kind: relative
    value: 0.01
    floor: 0.05
    unit: deg
    why: "1 % (at least 0.05 deg): the struck knee's largest |varus|"
  knee_shear_max_m:
    kind: relative
    value: 0.01
    floor: 1.0e-5
    unit: m
    why: "1 % (at least 0.01 mm): the struck knee's largest shear translation"
  bone_fracture:
    kind: exact
    unit: "-"
    why: "any bone section over its fracture strain (a boolean)"

  # --- soft muscles (paper case, standing, gait-start)
  soft_min_volume_ratio:
    kind: absolute
    value: 0.005
    unit: "-"
    why: "0.005 of the smallest tetrahedron volume ratio J over the run (measured 0.44-0.99)"

  # --- no vehicle (standing, gait-start; 0.1 s): the body's settling
  com_z_start_m:
    kind: absolute
    value: 1.0e-4
    unit: m
    why: "0.1 mm: the whole-body COM height (soft nodes included) as assembled in the posture"
  com_z_change_m:
    kind: absolute
    value: 1.0e-4
    unit: m
    why: "0.1 mm: COM height at the end minus at the start; the shortened runs move it by millimetres only"
  com_z_drop_max_m:
    kind: absolute
    value: 1.0e-4
    unit: m
    why: "0.1 mm: the largest fall of the COM below its start, at the output samples"
  head_z_change_m:
    kind: absolute
    value: 1.0e-4
    unit: m
    why: "0.1 mm: head COG height at the end minus at the start"

  # --- decimated head-COG trajectory (every 10 ms; vehicle frame with a vehicle: x rearward, z up; ground y-z
  #     without one)
  trajectory.t_s:
    kind: absolute
    value: 1.0e-9
    unit: s
    why: "the sample times themselves: fixed by dt and the 10 ms decimation"
  trajectory.HC_x_m:
    kind: absolute
    value: 1.0e-3
    unit: m
    why: "1 mm at every point"
  trajectory.HC_z_m:
    kind: absolute
    value: 1.0e-3
    unit: m
    why: "1 mm at every point"

  # --- muscle rigs (data/muscles/rigs/*.yaml, muscles::run_rig): smooth ODE integrations (CVODE rtol 1e-6 or
  #     fixed-step Euler), so tighter than the impacts
  f_mtc_peak_N:
    kind: relative
    value: 0.002
    floor: 1.0e-4
    unit: N
    why: "0.2 %: peak MTC force; CVODE's adaptive steps move with the SUNDIALS version by ~1e-5 relative"
  f_mtc_final_N:
    kind: relative
    value: 0.002
    floor: 1.0e-4
    unit: N
    why: "0.2 %: MTC force at the last output row (the end of the rig: every shipped duration is a multiple of output_dt)"
  v_ce_min_mps:
    kind: relative
    value: 0.005
    floor: 1.0e-5
    unit: m/s
    why: "0.5 %: peak CE shortening velocity (a derivative: more sensitive to the step sequence than forces)"
  v_mtc_min_mps:
    kind: relative
    value: 0.005
    floor: 1.0e-5
    unit: m/s
    why: "0.5 %: peak MTC shortening velocity of the load"
  q_peak:
    kind: absolute
    value: 1.0e-4
    unit: "-"
    why: "1e-4 of the activation (0..1)"
  l_mtc_final_m:
    kind: absolute
    value: 1.0e-6
    unit: m
    why: "1 micrometre of the final MTC length (the piglet MTC is 60 mm; the load rigs move it by millimetres)"
  points:
    kind: exact
    unit: "-"
    why: "force_length: number of sweep points, fixed by the rig file"
  f_active_rel_peak:
    kind: relative
    value: 0.002
    floor: 1.0e-5
    unit: "-"
    why: "0.2 %: force_length: peak active CE force / F_max"
  l_ce_rel_at_active_peak:
    kind: absolute
    value: 1.0e-9
    unit: "-"
    why: "force_length: the sweep point of the active peak (a grid point of l_ce_rel_step)"
  f_passive_rel_at_max_length:
    kind: relative
    value: 0.002
    floor: 1.0e-5
    unit: "-"
    why: "0.2 %: force_length: passive (PEE) force / F_max at l_ce_rel_max"
