# The paper's gait-cycle swing phase (Paper 26-0163 §"Gait cycle", Figures 8-10): the gait start posture (right leg
# ready to swing, knee 122 deg and hip 161 deg included angles), the hip fixed in space as the paper's BOUNDARY_SPC
# on the pelvis, the right leg's muscles driven as 1D EHTM lines (the paper's traditional model) with the Table 2
# swing activations, 500 ms. The left (stance) leg's muscles are there but passive. Summary keys:
# swing_time_to_177_s, swing_knee_included_max_deg, swing_hip_included_max_deg.
# The rigid body (the paper's traditional 1D model), so it runs the same on both engines; run it on ode with
# --set simulation.backend=ode. With the soft leg volumes (--set body.soft_muscles=true, bullet) it ends in error
# termination today: the knee snaps to full extension within 50 ms and a tetrahedron of vastus_medialis_r inverts at
# 52 ms (measured); the soft volumes at such motion are the next issue's work.
name: gait-swing
body:
  model: am50
  posture: gait_start
  hip_fixed: true
  soft_muscles: false
muscles:
  representation: 1d
  activation_dynamics: hatze
  activation:
    file: paper_table2_swing
  active: [semitendinosus_r, biceps_femoris_long_head_r, rectus_femoris_r, vastus_medialis_r,
           gastrocnemius_medialis_r, gastrocnemius_lateralis_r, tibialis_anterior_r, soleus_r]
simulation:
  backend: bullet
  dt_s: 1.0e-4
  duration_s: 0.5
output:
  sample_rate_hz: 1000
