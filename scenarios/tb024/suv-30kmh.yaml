# Euro NCAP TB024 load case: generic vehicle SUV at 30 km/h against the AM50 pedestrian, mid-stance walking
# posture, struck on the right (tb024-and-pedestrian-data.md §2.1-2.3). Generic-vehicle numbers are
# placeholders until the official TB024 data are dropped into data/vehicles/suv.yaml.
name: tb024-suv-30kmh
body:
  model: am50
  posture: tb024_midstance
  struck_side: right
  # The rigid body (about 1 s per run); --set body.soft_muscles=true adds the soft leg-muscle volumes (the bullet
  # default; about 50 s per run with the library's 12/3 mesh, about 20 s with --set body.muscle_mesh.
  # elements_per_length=8 --set body.muscle_mesh.cross_section_cells=2, see paper-fcr-20kmh.yaml).
  soft_muscles: false
vehicle:
  type: suv
  speed_kmh: 30
simulation:
  backend: bullet
  dt_s: 1.0e-4
  duration_s: 0.25
ground:
  friction: 0.3
output:
  sample_rate_hz: 10000
