# The paper's pedestrian case: the TB024 generic family car (FCR) at 20 km/h against the AM50 pedestrian in the
# TB024 mid-stance posture, struck on the right, 300 ms (paper 26-0163, "Simulations with the Ansys Hans
# pedestrian HBM" and Figures 12-14). Passive muscles; change the speed with --set vehicle.speed_kmh=40.
name: paper-fcr-20kmh
body:
  model: am50
  posture: tb024_midstance
  struck_side: right
  # The rigid body (about 1 s per run); --set body.soft_muscles=true adds the soft leg-muscle volumes (the bullet
  # default; about a minute per run).
  soft_muscles: false
muscles:
  representation: passive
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
