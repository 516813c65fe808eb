# Euro NCAP TB024 load case: generic vehicle RDS at 40 km/h against the AM50 pedestrian, mid-stance walking
# posture, struck on the right (tb024-and-pedestrian-data.md §2.1-2.3). Generic-vehicle numbers are
# placeholders until the official TB024 data are dropped into data/vehicles/rds.yaml.
name: tb024-rds-40kmh
body:
  model: am50
  posture: tb024_midstance
  struck_side: right
  # The rigid body (about 1 s per run); --set body.soft_muscles=true adds the soft leg-muscle volumes (the bullet
  # default) with the impact mesh below: 8 elements per length, 2 x 2 cross-section cells, about 13 s per run (the
  # paper case's mesh study, paper-fcr-20kmh.yaml). All 12 TB024 cases and the FCR at 60 km/h end in normal
  # termination with it (bench/scenarios/soft_impact_matrix.sh, docs/soft-muscles.md "At impact"); the library's
  # 12/3 mesh does not hold every case yet.
  soft_muscles: false
  muscle_mesh:
    elements_per_length: 8
    cross_section_cells: 2
vehicle:
  type: rds
  speed_kmh: 40
simulation:
  backend: bullet
  dt_s: 1.0e-4
  duration_s: 0.25
ground:
  friction: 0.3
output:
  sample_rate_hz: 10000
