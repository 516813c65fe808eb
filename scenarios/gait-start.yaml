# The paper's gait start posture (right leg ready to swing: knee 122 deg, hip 161 deg included angles) with the
# hip fixed in space, as the paper's BOUNDARY_SPC on the pelvis; passive muscles (the active swing with the paper's
# Table 2 activations is gait-swing.yaml). 500 ms as the paper's swing simulations.
name: gait-start
body:
  model: am50
  posture: gait_start
  hip_fixed: true
simulation:
  backend: bullet
  dt_s: 1.0e-4
  duration_s: 0.5
output:
  sample_rate_hz: 1000
