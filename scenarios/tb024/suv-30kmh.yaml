# Euro NCAP TB024 load case: generic vehicle SUV at 30 km/h against the AM50 pedestrian, mid-stance walking
# posture, struck on the right (tb024-and-pedestrian-data.md §2.1-2.3). Generic-vehicle numbers are
# placeholders until the official TB024 data are dropped into data/vehicles/suv.yaml.
name: tb024-suv-30kmh
body:
  model: am50
  posture: tb024_midstance
  struck_side: right
  # The rigid body for now: with the soft leg muscles (the bullet default) an element of the struck leg inverts
  # within 45 ms of the bumper contact (the vehicle loads the rigid leg shapes, not the soft nodes; issue 6 note).
  # Try them with --set body.soft_muscles=true.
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
