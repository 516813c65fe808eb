# The paper's active impact (Paper 26-0163 §"Simulations with the Ansys Hans pedestrian HBM", Figures 11-14): the
# pedestrian in the swing phase of gait, struck on the swing leg's side by the FCR at 20 km/h. Started from a
# checkpoint of scenarios/gait-swing.yaml taken when the swing leg reaches its peak knee and hip angles (the paper's
# impact times: hybrid 150 ms, 1D 223 ms; ours: the swing's first peak, summary.json swing_peak_time_s, 81 ms hybrid
# and 64 ms 1d measured, docs/reproduce.md), with the hip released (the swing holds the pelvis, here it is free) and the
# muscles continuing with their states and the Table 2 activations. `pedimpact reproduce paper` runs the whole chain
# (the swing, the swing again to its peak with the checkpoint, the impact; passive from the hybrid swing's state).
# By hand; the body, mesh, muscles and their activation must be the swing's (the checkpoint's identity):
#   pedimpact run scenarios/gait-swing.yaml -o results/swing-hybrid --set muscles.representation=hybrid \
#     --set body.soft_muscles=true --set 'body.muscle_mesh={elements_per_length: 8, cross_section_cells: 2}' \
#     --set simulation.duration_s=0.081 --set 'output.checkpoint_times_s=[0.081]'
#   pedimpact run scenarios/paper-impact-from-swing.yaml --set muscles.representation=hybrid \
#     --set initial_state=results/swing-hybrid/checkpoint_0.081000.json
name: paper-impact-from-swing
body:
  model: am50
  posture: gait_start
  struck_side: right
  hip_fixed: false
  soft_muscles: true
  muscle_mesh:
    elements_per_length: 8
    cross_section_cells: 2
muscles:
  representation: hybrid
  activation_dynamics: hatze
  activation:
    file: paper_table2_swing
  active: [semitendinosus_r, biceps_femoris_long_head_r, rectus_femoris_r, vastus_medialis_r,
           gastrocnemius_medialis_r, gastrocnemius_lateralis_r, tibialis_anterior_r, soleus_r]
vehicle:
  type: fcr
  speed_kmh: 20
  first_contact_time_s: 0.005
simulation:
  backend: bullet
  dt_s: 1.0e-4
  duration_s: 0.3
ground:
  friction: 0.3
output:
  sample_rate_hz: 10000
