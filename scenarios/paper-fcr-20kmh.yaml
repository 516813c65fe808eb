# The paper's pedestrian case: the TB024 generic family car (FCR) at 20 km/h against the AM50 pedestrian in the
# TB024 mid-stance posture, struck on the right, 300 ms (paper 26-0163, "Simulations with the Ansys Hans
# pedestrian HBM" and Figures 12-14). Passive muscles; change the speed with --set vehicle.speed_kmh=40.
name: paper-fcr-20kmh
body:
  model: am50
  posture: tb024_midstance
  struck_side: right
  # soft_muscles is left to its default: the soft leg-muscle volumes on bullet (the paper's passive 3D muscle
  # matrix; the vehicle touches their surface nodes), the rigid body on ode. --set body.soft_muscles=false runs the
  # rigid body on bullet (about 1 s per run).
  # Muscle mesh for the impact: 8 elements per length, 2 x 2 cross-section cells (1620 nodes, 3840 tetrahedra;
  # about 15 s per run). Mesh study of this case (measured, FCR 20 km/h, 1 kHz output, dt 9e-5 s, which the 16/4
  # mesh's tendon strands need; docs/soft-muscles.md "At impact"):
  #   mesh   nodes  HIC15  head impact  tibia My peak  femur My peak  wall
  #   8/2     1620  255.2   214.9 ms     257 N m        212 N m        18 s
  #   12/3    4160  255.4   217.5 ms     246 N m        214 N m        53 s   (the muscle library's default)
  #   16/4    8500  258.6   219.3 ms     241 N m        213 N m       173 s
  # 8/2 is within 1.3 % (HIC15), 2.0 % (head impact time) and 0.2 % (femur moment) of 16/4, but 6.6 % above it in
  # the tibia moment (12/3: within 2.3 %); set 12/3 or finer for bone moments
  # with --set body.muscle_mesh.elements_per_length=12 --set body.muscle_mesh.cross_section_cells=3.
  muscle_mesh:
    elements_per_length: 8
    cross_section_cells: 2
muscles:
  representation: passive
  # With --set muscles.representation=1d (or `pedimpact compare ... --models passive,1d`): the leg muscles of both
  # legs as 1D EHTM lines at the paper's Table 2 activation levels, as the paper's active impact runs are fed.
  activation:
    file: paper_table2_swing
vehicle:
  type: fcr
  speed_kmh: 20
  first_contact_time_s: 0.005
simulation:
  backend: bullet
  dt_s: 1.0e-4
  duration_s: 0.3
ground:
  friction: 0.3       # TB024 boundary conditions (tb024-and-pedestrian-data.md §2.3)
output:
  sample_rate_hz: 10000
