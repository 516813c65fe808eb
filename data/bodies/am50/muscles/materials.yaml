# Tissue materials of the soft leg-muscle volumes (bodies/soft/material.h): isotropic Neo-Hookean, small-strain
# Lame parameters mu = E / (2 (1 + nu)), lambda = E nu / ((1 + nu) (1 - 2 nu)).
# Tags as in anatomy-am50.md: [F] read from a public file, [S] secondary source, UNCONFIRMED = estimate.
#
# Poisson's ratio. Muscle is nearly incompressible (nu -> 0.5; bulk modulus of soft tissue about 2 GPa against a
# shear modulus of kPa); the open VIVA+ HBM uses PR = 0.49 for its leg muscle Ogden card [F] (anatomy-am50.md §3).
# The belly uses nu = 0.499: K = lambda + 2/3 mu = 3.75 MPa = 500 mu (nu = 0.49 gave 0.37 MPa = 50 mu, of the order
# of the bumper's contact pressure on the calf, and elements of the far leg's tibialis anterior and the struck
# leg's gastrocnemius inverted under it at 50-60 km/h; issue 13, measured in docs/soft-muscles.md "At impact").
# The p-wave speed grows as 1 / sqrt(1 - 2 nu) (19 m/s at 0.49, 59.5 m/s at 0.499): the stable sub-step is chosen
# automatically (bodies/soft/stability.h); at the library's 12/3 mesh it is 6.2e-5 s in the TB024 posture, i.e. the
# 2 sub-steps per 1e-4 s the bone springs need anyway, at the impact mesh 8/2 7.0e-5 s (with the carriers capped for 5e-5 s, soft_body below). nu = 0.4995 (K = 1000 mu)
# needs 3 sub-steps at 12/3 and did not hold more TB024 cases there (measured).

tissues:
  # Passive muscle tissue (belly). Thigh muscles in vivo, Neo-Hookean C10 = 1.75-3.75 kPa (Affagard et al.,
  # in Dao & Ho Ba Tho 2018, Appl Bionics Biomech 2018:7631818, Table 1) [S]; mu = 2 C10 with the upper value
  # C10 = 3.75 kPa (impact loading stiffens passive muscle compared with the quasi-static identification; the
  # rate dependence itself is not modelled). Of the order of the calf values 9.4-12.9 kPa (Avril et al., same
  # table) [S] and above the VIVA+ Ogden card's G = 3.2 kPa (Zhai et al. 2019, 0.01 1/s) [F].
  # Density 1060 kg/m^3 (kraken::pcsa default citing Biewener 2003) [S] (anatomy-am50.md §2.4).
  belly:
    shear_modulus_kPa: 7.5
    poisson_ratio: 0.499
    density_kg_per_m3: 1060
  # Transition zone (muscle-tendon junction, "similar to an aponeurosis", paper Fig. 3). No aponeurosis modulus
  # in the references: UNCONFIRMED estimate of one tenth of the free-tendon modulus (aponeuroses are more
  # compliant than free tendon in vivo). Density of muscle (above). nu as the tendon.
  transition:
    youngs_modulus_MPa: 120
    poisson_ratio: 0.45
    density_kg_per_m3: 1060
  # Tendon. Human tibialis anterior tendon in vivo E = 1.2 GPa at maximal isometric load (Maganaris & Paul
  # 1999, J Physiol 521:307); gastrocnemius tendon 1.16 +- 0.15 GPa (Maganaris & Paul 2002, J Biomech
  # 35:1639) [S] (anatomy-am50.md §2.4). Density 1220 kg/m^3 (Ker 1981, as used by Payne et al. 2005, J Anat
  # 206:557, Table 6) [S]. nu = 0.45: isotropic stand-in for a strongly anisotropic tissue, UNCONFIRMED.
  tendon:
    youngs_modulus_MPa: 1200
    poisson_ratio: 0.45
    density_kg_per_m3: 1220

# The 3D carriers in the explicit Bullet simulation. With the physiological tendon modulus, the tendon zone's
# stable step is ~1e-6 s (docs/soft-muscles.md, measured table) - two orders below the 1e-4 s the full-body budget
# allows. The carriers of the stiff zones are therefore softened so that their own elements are stable at dt_s
# (bodies/soft/stability.h capped_for_step: E scaled, nu and rho kept); the tendon's axial stiffness is carried
# by the 1D fibre strands that run through the tendon zones to the bone anchors (active-muscle issue).
# dt_s is the sub-step the world runs (dt = 1e-4 s in 2 sub-steps, which the bone springs need anyway): capping the
# carriers for 5e-5 s instead of the 1e-4 s step makes them 4 times stiffer at no extra cost. Measured (issue 13,
# 12/3 mesh): the TB024 matrix held J_min > 0.1 in 10 of 13 cases against 6 of 13 with the cap at 1e-4 s (the
# struck leg's lateral gastrocnemius and the far leg's tibialis anterior tendon carriers were crushed at the
# ankle); a cap at 3.3e-5 s (3 sub-steps) held the remaining 3 but with energy errors of 4.5-6.5 %.
soft_body:
  dt_s: 5.0e-5
  safety_factor: 0.9       # LS-DYNA default time-step scale factor TSSFAC (LS-DYNA Theory Manual)
  cap_stiff_tissues: true

# Confinement tether (STAND-IN, UNCONFIRMED engineering choice; bodies/soft/body_muscles.h): the volumes here float
# around their bones (no contact with their own bones or neighbours, which they overlap by construction), while
# real muscles are held by fascia, skin and the surrounding tissue. Without it the soft bellies (mu 7.5 kPa) lag
# the leg by centimetres under the bumper's ~100 g and their elements invert within 15-65 ms (soleus at 40 km/h,
# gastrocnemius at 20 km/h, measured). Every free node gets a spring-damper to its rest position in its nearest
# bone piece: natural frequency f with the node's own mass (k = m (2 pi f)^2; a node lags a / (2 pi f)^2 = 16 mm
# at 100 g and 40 Hz), damping ratio zeta. Explicit: (2 pi f dt)^2 = 6e-4 at 1e-4 s, stable.
# Chosen by the FCR 40 km/h run (measured): 80 and 150 Hz invert an element of the far leg's hamstrings at 104 /
# 97 ms (nodes near the hip are tied to a femur piece while the muscle's origin is anchored on the pelvis, so
# stiffer tethers shear them at large hip flexion); 40 Hz runs the 300 ms to normal termination.
tether:
  frequency_hz: 40
  damping_ratio: 0.5

# Node-bone contact inside the leg (bodies/soft/bone_contact.h): every free node of a volume meets the bones of its
# own leg (femur and tibia pieces as capsules of the periosteal radius of data/injury/bone.yaml, the patella sphere
# of body.yaml) through a frictionless penalty k = m (2 pi f)^2, c = 2 zeta m (2 pi f) with the node's mass m.
# Explicit: rho = (2 pi f dt)^2 + 4 zeta (2 pi f dt) = 1.42 at dt = 1e-4 s (<= 2 required). Engineering choice
# (UNCONFIRMED), measured: 500 Hz with critical damping kept the plate test's volume pressed at 1-3 m/s onto its
# bone uninverted (bodies_soft_bone_contact_plate_test) but let the roadster's bumper push one node of the struck
# leg 7.6 mm into the tibia (past half its radius) at 40 and 50 km/h (8/2 mesh); 700 Hz at zeta 0.7 holds it to
# 5.2 / 4.7 mm there; 700 Hz at zeta 0.5 and 1000 Hz at zeta 0.5 inverted the plate test's volume at 3 m/s.
# Nodes that lie inside their own bones in the posture of t = 0 (the volumes are swept along lines of action)
# are moved out to the bone surface plus carve_margin_mm before the run, so the rest state is contact-free.
bone_contact:
  frequency_hz: 700
  damping_ratio: 0.7
  carve_margin_mm: 1

# Vehicle contact with the soft legs (scenarios/run.cpp, docs/vehicles.md "Soft bodies"): the vehicle touches the
# muscle volumes node by node, and under them the femur and tibia pieces as capsules of the bone's periosteal radius
# (data/injury/bone.yaml, outer diameter 28 / 24 mm) plus this cover of skin and subcutaneous tissue, which the model
# has no volume for. Where no muscle lies (the anterior shin) the bumper meets the bone through the cover alone.
# UNCONFIRMED engineering estimate: 5 mm, of the order of the soft tissue over the anterior tibial crest.
vehicle_contact:
  bone_cover_mm: 5
