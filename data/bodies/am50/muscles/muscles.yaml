# Soft 3D leg-muscle volumes of the AM50 body (bodies/soft/muscle_volume.h; docs/soft-muscles.md).
# The muscles of the paper's leg study (semitendinosus, biceps femoris long head, vastus medialis, gastrocnemius
# medialis and lateralis, tibialis anterior, soleus; rectus femoris as in the brief) plus vastus lateralis and
# intermedius as passive bulk. Paths and Hill parameters: Rajagopal 2016 (osim_map.yaml model_file), both sides.
# Tags as in anatomy-am50.md: [F] read from a public file, [S] secondary source, UNCONFIRMED = estimate.

shape:
  # PCSA = F_max / specific tension; Rajagopal 2016 derived F_max from MRI muscle volumes with 60 N/cm^2 (value
  # given in anatomy-am50.md §2.2 as UNCONFIRMED, paper not read). Belly volume = PCSA * l_opt, e.g. soleus
  # 103.2 cm^2 * 4.40 cm = 454 cm^3 (496 cm^3 with the AM50 length scale 1.092).
  specific_tension_N_per_cm2: 60
  # Tendon area A_t = F_max / sigma_t with sigma_t = 25 MPa, the tibialis anterior tendon stress at maximal
  # isometric load in vivo (Maganaris & Paul 1999, J Physiol 521:307) [S] (anatomy-am50.md §2.4).
  tendon_stress_MPa: 25
  # Floors of the tendon section (engineering choices, docs/soft-muscles.md "Tendon"): an anatomical tendon
  # (20-250 mm^2) swept with a handful of element layers would give aspect ratios of 20-100 and sub-millimetre
  # altitudes. The tendon zone is a carrier whose axial stiffness comes from the fibre strands, so its section is
  # floored: at least 15 % of the mean belly area, and a radius of at least 11 mm, the smallest radius with which
  # every tetrahedron of every muscle, carrying the belly material (one material per soft body in the engine),
  # is stable at dt = 1e-4 s with safety 0.9 at the default resolution (element-eigenvalue bound, measured;
  # 10 mm leaves gastrocnemius lateralis at 0.98e-4 s).
  min_tendon_area_fraction: 0.15
  min_tendon_radius_mm: 11
  # Spindle belly: section area at the belly ends / at mid-belly (UNCONFIRMED shape choice).
  belly_end_area_fraction: 0.5

# Mesh resolution defaults; a scenario overrides them with body.muscle_mesh.elements_per_length and
# body.muscle_mesh.cross_section_cells. 12 layers x 3x3 cells = 13 x 16 = 208 nodes per muscle, 20 muscles
# = 4160 nodes: the full-body budget (<= 10 s wall per simulated 100 ms at ~1.4 ms per step per 2048 nodes,
# dependencies.md §4.1) allows about 4000.
mesh:
  elements_per_length: 12
  cross_section_cells: 3
  wrap: true              # wrap the paths over Rajagopal's wrap cylinders (bodies/paths/wrap.h)

# The active model of these muscles (the 1D lines of bodies/lines and, later, the hybrid fibres): the EHTM of
# Haeufle et al. 2014 with the Haeufle group's standard parameter set (data/muscles/sets/standard.yaml) for every
# constant not scaled per muscle, and per muscle the AM50-scaled F_max, l_CE,opt, l_SEE,0 and PCSA of its path
# (bodies/paths/muscle_path.h) with the standard set's rule dF_SEE,0 = 0.4 F_max.
# Activation constants (muscles/activation.h): Hatze as Kistemaker et al. 2006 (J Neurophysiol 95:2898, p.2908;
# ehtm-spec.md §2.1): q0 0.005, m 11.3 1/s, c 1.37e-4 mol/l, eta 5.27e4 l/mol, k 2.9, nu 3 [S]; Zajac
# tau_q 0.025 s, beta_q 0.5 as Kleinbach et al. 2017's piglet (ehtm-spec.md §2.3; generic human values are
# UNCONFIRMED, OpenSim uses 10/40 ms).
active_model:
  parameter_set: standard
  df_see0_per_f_max: 0.4
  activation:
    q0: 0.005
    m_per_s: 11.3
    c_mol_per_l: 1.37e-4
    eta_l_per_mol: 5.27e4
    k: 2.9
    nu: 3
    tau_q_s: 0.025
    beta_q: 0.5

# Per muscle (right side; the left side uses the model's *_l muscle and mirrors major_axis):
#   osim: OpenSim muscle name without _r/_l
#   active: false = passive bulk (strands generated, not driven)
#   proximal_tendon_share: share of the tendon length (l_SEE,0 part of the centre line) at the origin end
#   transition_share: share of each end's tendon length that is transition zone (next to the belly)
#   belly_length_factor: belly length / (s l_opt cos alpha), >= 1 (1 = Hill rule; > 1 for pennate muscles
#     whose fleshy part is much longer than their fibres, the belly volume staying PCSA * l_opt)
#   aspect: cross-section semi-axis ratio; major_axis: its direction at mid-belly in the origin body's frame
#   end_body: the path ends at the first point on this body (the quadriceps tendons insert on the patella's
#     base; the path over the patella and the patellar ligament belong to the body model's patella and
#     ligament spring, body.yaml); l_SEE,0 is shortened by the cut part (in the reference posture)
# Tendon shares, belly lengths and section shapes are UNCONFIRMED estimates from the usual anatomical
# descriptions (origins/insertions: fleshy or tendinous; long distal tendons of semitendinosus, tibialis
# anterior, gastrocnemii and soleus).
muscles:
  semitendinosus:
    osim: semiten
    proximal_tendon_share: 0.15     # short common hamstring tendon at the ischial tuberosity, long distal tendon
    transition_share: 0.25
    belly_length_factor: 1.0        # long parallel fibres: belly ~ fibre length
    aspect: 1.2
    major_axis: [0, 1, 0]
  biceps_femoris_long_head:
    osim: bflh
    proximal_tendon_share: 0.45     # long proximal tendon/aponeurosis and distal tendon to the fibular head
    transition_share: 0.25
    belly_length_factor: 2.2
    aspect: 1.3
    major_axis: [0, 1, 0]
  rectus_femoris:
    osim: recfem
    proximal_tendon_share: 0.4      # straight head from the AIIS with a long proximal aponeurosis
    transition_share: 0.25
    belly_length_factor: 3.0
    aspect: 1.3
    major_axis: [0, 1, 0]
    end_body: patella
  vastus_medialis:
    osim: vasmed
    proximal_tendon_share: 0.15     # fleshy origin along the linea aspera
    transition_share: 0.25
    belly_length_factor: 1.5
    aspect: 1.5
    major_axis: [1, 0, 0]
    end_body: patella
  gastrocnemius_medialis:
    osim: gasmed
    proximal_tendon_share: 0.1      # short tendon at the medial femoral condyle, Achilles tendon distally
    transition_share: 0.25
    belly_length_factor: 3.5
    aspect: 2.0
    major_axis: [0, 1, 0]
  gastrocnemius_lateralis:
    osim: gaslat
    proximal_tendon_share: 0.1
    transition_share: 0.25
    belly_length_factor: 3.0
    aspect: 2.0
    major_axis: [0, 1, 0]
  tibialis_anterior:
    osim: tibant
    proximal_tendon_share: 0.05     # fleshy origin on the lateral tibia, long distal tendon
    transition_share: 0.25
    belly_length_factor: 2.5
    aspect: 1.3
    major_axis: [1, 0, 0]
  soleus:
    osim: soleus
    proximal_tendon_share: 0.05     # fleshy origin on tibia and fibula, Achilles tendon distally
    transition_share: 0.25
    belly_length_factor: 4.5
    aspect: 2.0                     # 2.5 would make the calf 13 cm wide with the gastrocnemii
    major_axis: [0, 1, 0]
  vastus_lateralis:
    osim: vaslat
    active: false                   # passive bulk (brief)
    proximal_tendon_share: 0.3
    transition_share: 0.25
    belly_length_factor: 1.5
    aspect: 1.8
    major_axis: [1, 0, 0]
    end_body: patella
  vastus_intermedius:
    osim: vasint
    active: false                   # passive bulk (brief)
    proximal_tendon_share: 0.1
    transition_share: 0.25
    belly_length_factor: 1.5
    aspect: 2.0
    major_axis: [0, 1, 0]
    end_body: patella
