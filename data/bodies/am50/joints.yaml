# AM50 pedestrian body: joints, coordinate axes and ranges, passive moment-angle and damping laws,
# posture-holding gains.
#
# A joint with `sides: [r, l]` is written for the right side ({s} -> r, {S} -> R); the left joint is its
# mirror image across the sagittal plane (positions y -> -y, rotation axes (x, y, z) -> (-x, y, -z),
# translation axes (x, y, z) -> (x, -y, z)), so a coordinate has the same anatomical meaning on both sides.
# Coordinate names: <joint>_<side>_<name> (e.g. hip_r_flexion) or <joint>_<name> for midline joints.
# Axes in the joint frame = segment axes in the reference configuration (x anterior, y left, z up).
# Rotations compose intrinsically in the order listed; translations (knee) act before the rotations.
# `at`: a named anatomical point of bodies/anthropometry.h. `parent`/`child` may name a flexible bone
# (femur_r, tibia_r): a bone as child means its proximal piece, as parent its distal piece.
#
# Laws (bodies/passive.h): double_exponential (Anderson & Pandy 1999, gait2392 sign, q_ap = sign * q),
# power (linear + odd power), stops (one-sided C1 limit springs), progressive_stops (compliant stops stiffening
# up to an impact range of motion, with their own damping), damping. Hard limits (range_*) are
# enforced by the engine's joint limits. Units in the keys; angles in degrees unless the key says _rad.
#
# Sources: [F]/[S] tags as in anatomy-am50.md. A&P coefficients: antoinefalisse/3dpredictsim
# PassiveMomentsData.m [S] (anatomy-am50.md §1.7a), damping 0.1 N·m·s/rad as used there.
# Ranges: Rajagopal 2016 (clamped) [F] and clinical norms [S] (anatomy-am50.md §1.6).

joints:
  neck_lower:
    # C7/T1. The two neck joints are in series: both carry the head-neck moment, each takes half of the head's
    # angle relative to the torso, so each joint's law is the whole-neck moment-angle curve at twice its angle.
    # Whole-neck points (head relative to torso):
    #  - voluntary range [S] (anatomy-am50.md §1.6): flexion 60, extension 70, lateral flexion 45, rotation 75 deg;
    #  - flexion: 108 N·m at 78 deg, extension: 69 N·m at 106 deg: the upper ends of the moment and head-rotation
    #    corridors of the Hybrid III neck pendulum test (49 CFR 572.33(b)(1), flexion moment 88-108 N·m, rotation
    #    64-78 deg; extension moment 52-69 N·m, rotation 81-106 deg), corridors derived from the volunteer and PMHS
    #    head-neck responses of Mertz & Patrick 1971 (SAE 710855). UNCONFIRMED as a moment-angle point: the
    #    regulation's moment and rotation peaks are 5-10 ms apart in a dynamic test; here they are paired as one
    #    point of a quasi-static curve; the numbers are quoted from memory of the regulation text, not read from a
    #    copy in /work/shared;
    #  - below the voluntary range the relaxed neck carries little: Bishop et al. 1994 (Clin Biomech 9:193-198,
    #    volunteers, slow loading) found tolerable moments below 10 N·m on average in flexion, extension and lateral
    #    bending, a lower bound for the impact neck (their abstract).
    # Law per joint: the linear spring below (UNCONFIRMED, as before) plus progressive stops (bodies/passive.h):
    # onset at half the voluntary range, moment x^3 up to the impact range of motion (rom_deg, half the whole-neck
    # angle of the points above), linear beyond with the slope there; m_rom_Nm is the whole-neck moment minus the
    # linear spring's part at rom (flexion 108 - 10 * 0.681 = 101.2; extension 69 - 10 * 0.925 = 59.7 N·m).
    # Lateral bending and axial rotation: no moment-angle data in /work/shared (anatomy-am50.md §6 item 4):
    # UNCONFIRMED: lateral impact range 70 deg whole-neck (35 per joint; the voluntary 45 deg plus the margin that
    # flexion has, 78 against 60 deg) at the extension moment 69 N·m (69 - 10 * 0.611 = 62.9 N·m in the stop);
    # rotation 90 deg whole-neck (45 per joint, the voluntary 75 deg plus 15) at 30 N·m (30 - 5 * 0.785 = 26.1).
    # Exponent 3 UNCONFIRMED (a shape between the toe region and the linear stop). Stop damping 3 N·m·s/rad
    # UNCONFIRMED (no dynamic neck damping data at hand; a probe with the neck damping x4 removed the limit-hit
    # spikes, issue 15); it is engaged with the stop, so it absorbs energy where the neck is loaded.
    # range_deg: the engine's rigid backstop, 25 deg (lateral 20 deg: the middle Euler axis must stay below 90 deg)
    # beyond the impact range of motion, the same on bullet and ode; the TB024 matrix does not reach it
    # (docs/bodies.md, "Neck").
    type: ball
    parent: upper_torso
    child: neck
    at: CERV
    coordinates:
      - {name: flexion, rotation_axis: [0, 1, 0], range_deg: [-78, 64],
         law: {power: {k_lin_Nm_per_rad: 10.0}, damping_Nms_per_rad: 0.5,
               progressive_stops: {onset_deg: [-17.5, 15], rom_deg: [-53, 39], m_rom_Nm: [59.7, 101.2], exponent: 3, damping_Nms_per_rad: 3.0}}}
      - {name: lateral, rotation_axis: [1, 0, 0], range_deg: [-55, 55],
         law: {power: {k_lin_Nm_per_rad: 10.0}, damping_Nms_per_rad: 0.5,
               progressive_stops: {onset_deg: [-11.25, 11.25], rom_deg: [-35, 35], m_rom_Nm: [62.9, 62.9], exponent: 3, damping_Nms_per_rad: 3.0}}}
      - {name: rotation, rotation_axis: [0, 0, 1], range_deg: [-70, 70],
         law: {power: {k_lin_Nm_per_rad: 5.0}, damping_Nms_per_rad: 0.5,
               progressive_stops: {onset_deg: [-18.75, 18.75], rom_deg: [-45, 45], m_rom_Nm: [26.1, 26.1], exponent: 3, damping_Nms_per_rad: 3.0}}}
  neck_upper:
    # C0/C1 (head-neck joint at the mid-gonion level, the lower end of de Leva's head segment). As neck_lower.
    type: ball
    parent: neck
    child: head
    at: MIDG
    coordinates:
      - {name: flexion, rotation_axis: [0, 1, 0], range_deg: [-78, 64],
         law: {power: {k_lin_Nm_per_rad: 10.0}, damping_Nms_per_rad: 0.5,
               progressive_stops: {onset_deg: [-17.5, 15], rom_deg: [-53, 39], m_rom_Nm: [59.7, 101.2], exponent: 3, damping_Nms_per_rad: 3.0}}}
      - {name: lateral, rotation_axis: [1, 0, 0], range_deg: [-55, 55],
         law: {power: {k_lin_Nm_per_rad: 10.0}, damping_Nms_per_rad: 0.5,
               progressive_stops: {onset_deg: [-11.25, 11.25], rom_deg: [-35, 35], m_rom_Nm: [62.9, 62.9], exponent: 3, damping_Nms_per_rad: 3.0}}}
      - {name: rotation, rotation_axis: [0, 0, 1], range_deg: [-70, 70],
         law: {power: {k_lin_Nm_per_rad: 5.0}, damping_Nms_per_rad: 0.5,
               progressive_stops: {onset_deg: [-18.75, 18.75], rom_deg: [-45, 45], m_rom_Nm: [26.1, 26.1], exponent: 3, damping_Nms_per_rad: 3.0}}}
  thoracic:
    # Thoracolumbar joint at the xiphoid level between the de Leva upper and middle trunk. Range and stiffness
    # UNCONFIRMED (rib cage stiffens the thoracic spine; half of the lumbar range, stops as the ToyLanding lumbar
    # CoordinateLimitForce k 20 N·m/deg, transition 10 deg [F], anatomy-am50.md §1.7c).
    type: ball
    parent: lower_torso
    child: upper_torso
    at: XYPH
    coordinates:
      - {name: flexion, rotation_axis: [0, 1, 0], range_deg: [-15, 30],
         law: {power: {k_lin_Nm_per_rad: 50.0}, stops: {lo_deg: -5, hi_deg: 20, k_lo_Nm_per_deg: 20.0, k_hi_Nm_per_deg: 20.0, transition_deg: 10}, damping_Nms_per_rad: 1.0}}
      - {name: bending, rotation_axis: [1, 0, 0], range_deg: [-15, 15],
         law: {power: {k_lin_Nm_per_rad: 50.0}, stops: {lo_deg: -5, hi_deg: 5, k_lo_Nm_per_deg: 20.0, k_hi_Nm_per_deg: 20.0, transition_deg: 10}, damping_Nms_per_rad: 1.0}}
      - {name: rotation, rotation_axis: [0, 0, 1], range_deg: [-20, 20],
         law: {power: {k_lin_Nm_per_rad: 50.0}, stops: {lo_deg: -10, hi_deg: 10, k_lo_Nm_per_deg: 20.0, k_hi_Nm_per_deg: 20.0, transition_deg: 10}, damping_Nms_per_rad: 1.0}}
  lumbar:
    # At the omphalion level (about L3/L4) between the de Leva middle and lower trunk (pelvis).
    # Laws: Anderson & Pandy lumbar extension / bending / rotation [S] (gait2392 'back' signs: + extension).
    # Range: lumbar flexion 60, extension 25, lateral flexion 25, rotation 30 deg [S, unattributed table]
    # (anatomy-am50.md §1.6).
    type: ball
    parent: pelvis
    child: lower_torso
    at: OMPH
    coordinates:
      - {name: extension, rotation_axis: [0, -1, 0], range_deg: [-60, 25],
         law: {double_exponential: {k1_Nm: -0.35, k2_per_rad: 30.72, k3_Nm: 0.25, k4_per_rad: -20.36, theta1_rad: -0.5236, theta2_rad: 0.17, sign: 1}, damping_Nms_per_rad: 0.1}}
      - {name: bending, rotation_axis: [1, 0, 0], range_deg: [-25, 25],
         law: {double_exponential: {k1_Nm: -0.25, k2_per_rad: 20.36, k3_Nm: 0.25, k4_per_rad: -20.36, theta1_rad: -0.3491, theta2_rad: 0.3491, sign: 1}, damping_Nms_per_rad: 0.1}}
      - {name: rotation, rotation_axis: [0, 0, 1], range_deg: [-30, 30],
         law: {double_exponential: {k1_Nm: -0.25, k2_per_rad: 20.36, k3_Nm: 0.25, k4_per_rad: -20.36, theta1_rad: -0.3491, theta2_rad: 0.3491, sign: 1}, damping_Nms_per_rad: 0.1}}
  shoulder:
    # Glenohumeral + shoulder girdle as one ball joint. Range: clinical flexion 180 / extension 60, IR 70 / ER 90
    # [S]; abduction capped at 85 deg (the flexion-adduction-rotation sequence is singular at 90 deg; the
    # clinical 180 deg needs scapular motion that is not modelled); adduction 30 [S]. Stiffness UNCONFIRMED
    # (limit stops only, ToyLanding-style k, 10 deg inside the range).
    sides: [r, l]
    type: ball
    parent: upper_torso
    child: upper_arm_{s}
    at: SJC_{S}
    coordinates:
      - {name: flexion, rotation_axis: [0, -1, 0], range_deg: [-60, 180],
         law: {stops: {lo_deg: -50, hi_deg: 170, k_lo_Nm_per_deg: 1.0, k_hi_Nm_per_deg: 1.0, transition_deg: 10}, damping_Nms_per_rad: 0.1}}
      - {name: adduction, rotation_axis: [1, 0, 0], range_deg: [-85, 30],
         law: {stops: {lo_deg: -75, hi_deg: 20, k_lo_Nm_per_deg: 1.0, k_hi_Nm_per_deg: 1.0, transition_deg: 10}, damping_Nms_per_rad: 0.1}}
      - {name: rotation, rotation_axis: [0, 0, 1], range_deg: [-90, 70],
         law: {stops: {lo_deg: -80, hi_deg: 60, k_lo_Nm_per_deg: 0.5, k_hi_Nm_per_deg: 0.5, transition_deg: 10}, damping_Nms_per_rad: 0.1}}
  elbow:
    # Range 0-150 deg [F] (Rajagopal 2016 elbow_flex). Stops UNCONFIRMED.
    sides: [r, l]
    type: hinge
    parent: upper_arm_{s}
    child: forearm_hand_{s}
    at: EJC_{S}
    coordinates:
      - {name: flexion, rotation_axis: [0, -1, 0], range_deg: [0, 150],
         law: {stops: {lo_deg: 5, hi_deg: 140, k_lo_Nm_per_deg: 1.0, k_hi_Nm_per_deg: 1.0, transition_deg: 5}, damping_Nms_per_rad: 0.1}}
  hip:
    # Laws: Anderson & Pandy hip flexion / adduction / rotation [S]; range Rajagopal 2016 [F].
    sides: [r, l]
    type: ball
    parent: pelvis
    child: femur_{s}
    at: HJC_{S}
    coordinates:
      - {name: flexion, rotation_axis: [0, -1, 0], range_deg: [-30, 120],
         law: {double_exponential: {k1_Nm: -2.44, k2_per_rad: 5.05, k3_Nm: 1.51, k4_per_rad: -21.88, theta1_rad: -0.6981, theta2_rad: 1.81, sign: 1}, damping_Nms_per_rad: 0.1}}
      - {name: adduction, rotation_axis: [1, 0, 0], range_deg: [-50, 30],
         law: {double_exponential: {k1_Nm: -0.03, k2_per_rad: 14.94, k3_Nm: 0.03, k4_per_rad: -14.94, theta1_rad: -0.5, theta2_rad: 0.5, sign: 1}, damping_Nms_per_rad: 0.1}}
      - {name: rotation, rotation_axis: [0, 0, 1], range_deg: [-40, 40],
         law: {double_exponential: {k1_Nm: -0.03, k2_per_rad: 14.94, k3_Nm: 0.03, k4_per_rad: -14.94, theta1_rad: -0.92, theta2_rad: 0.92, sign: 1}, damping_Nms_per_rad: 0.1}}
  knee:
    # Flexion (+) with Anderson & Pandy's knee law [S] (gait2392 knee negative in flexion: sign -1); range:
    # hyperextension 5 deg, flexion 140 deg [S clinical; F RLU2023 0-140].
    # Compliant varus/valgus: power law through Kerrigan et al. 2003 knee lateral failure moment 134 N·m [C]
    # at the LLMS ligament-failure bending angle 16 deg [C] (tb024-and-pedestrian-data.md §4), exponent 2 (toe
    # region) plus a small linear part (UNCONFIRMED calibration).
    # Axial rotation: KU Leuven stop -30 (q / 7.5 deg)^5 N·m [S] (anatomy-am50.md §1.7a); hard range +-15 deg
    # (UNCONFIRMED; the stop then reaches 960 N·m, and its slope stays explicit-stable at dt = 1e-4 s).
    # Shear: LLMS ligament failure at about 15 mm shear [C]; the force level (3 kN at 15 mm) and the linear
    # part are UNCONFIRMED. Axial: stiff tibiofemoral contact, 2e6 N/m UNCONFIRMED (0.2 mm under body weight).
    # The translations need a backend with compliant six_dof translations (bullet); on ode they are locked.
    sides: [r, l]
    type: free6
    parent: femur_{s}
    child: tibia_{s}
    at: KJC_{S}
    coordinates:
      - {name: flexion, rotation_axis: [0, 1, 0], range_deg: [-5, 140],
         law: {double_exponential: {k1_Nm: -6.09, k2_per_rad: 33.94, k3_Nm: 11.03, k4_per_rad: -11.33, theta1_rad: -2.4, theta2_rad: 0.13, sign: -1}, damping_Nms_per_rad: 0.1}}
      - {name: varus, rotation_axis: [1, 0, 0], range_deg: [-20, 20],
         law: {power: {k_lin_Nm_per_rad: 100.0, m_ref_Nm: 134.0, q_ref_deg: 16.0, exponent: 2.0}, damping_Nms_per_rad: 1.0}}
      - {name: rotation, rotation_axis: [0, 0, 1], range_deg: [-15, 15],
         law: {power: {k_lin_Nm_per_rad: 10.0, m_ref_Nm: 30.0, q_ref_deg: 7.5, exponent: 5.0}, damping_Nms_per_rad: 0.5}}
      - {name: shear_ap, translation_axis: [1, 0, 0], range_mm: [-20, 20],
         law: {power: {k_lin_N_per_m: 5.0e4, m_ref_N: 3000.0, q_ref_mm: 15.0, exponent: 3.0}, damping_Ns_per_m: 100.0}}
      - {name: shear_ml, translation_axis: [0, 1, 0], range_mm: [-20, 20],
         law: {power: {k_lin_N_per_m: 5.0e4, m_ref_N: 3000.0, q_ref_mm: 15.0, exponent: 3.0}, damping_Ns_per_m: 100.0}}
      - {name: axial, translation_axis: [0, 0, 1], range_mm: [-5, 5],
         law: {power: {k_lin_N_per_m: 2.0e6}, damping_Ns_per_m: 500.0}}
  ankle:
    # Dorsiflexion (+) and inversion (+, subtalar about the foot's long axis). Laws: Anderson & Pandy ankle and
    # subtalar [S]; range Rajagopal 2016 ankle -40..30, subtalar -20..20 [F].
    sides: [r, l]
    type: universal
    parent: tibia_{s}
    child: foot_{s}
    at: AJC_{S}
    coordinates:
      - {name: dorsiflexion, rotation_axis: [0, -1, 0], range_deg: [-40, 30],
         law: {double_exponential: {k1_Nm: -2.03, k2_per_rad: 38.11, k3_Nm: 0.18, k4_per_rad: -12.12, theta1_rad: -0.74, theta2_rad: 0.52, sign: 1}, damping_Nms_per_rad: 0.1}}
      - {name: inversion, rotation_axis: [1, 0, 0], range_deg: [-20, 20],
         law: {double_exponential: {k1_Nm: -60.21, k2_per_rad: 16.32, k3_Nm: 60.21, k4_per_rad: -16.32, theta1_rad: -0.65, theta2_rad: 0.65, sign: 1}, damping_Nms_per_rad: 0.1}}
  patellofemoral:
    # Patella guided over the femur: hinge on the femoral condyle (knee flexion) axis through the knee joint
    # centre; the patellar ligament (body.yaml) ties it to the tibia. Range UNCONFIRMED (Rajagopal patella
    # tilt 0 to -102 deg over 0-120 deg knee flexion [F], anatomy-am50.md §1.5).
    sides: [r, l]
    type: hinge
    parent: femur_{s}
    child: patella_{s}
    at: KJC_{S}
    coordinates:
      - {name: flexion, rotation_axis: [0, 1, 0], range_deg: [-10, 130],
         law: {damping_Nms_per_rad: 0.001}}

# Posture holding: a STAND-IN FOR MUSCLE TONE, not physiology. PD on the rotational coordinates towards the
# initial posture, tau = -kp (q - q0) - kd qdot, applied only when the scenario asks for it (quiet standing).
# Gains are engineering choices (UNCONFIRMED): ankles above the inverted-pendulum critical stiffness
# m g h / 2 = 77 * 9.81 * 0.98 / 2 = 370 N·m/rad per ankle. The loads are applied explicitly (once per
# step), so bodies/assemble checks (kp + k_law) dt^2 / I + 2 (kd + d_law) dt / I <= 2 with I the reduced
# inertia of the two adjacent pieces about the axis: the short end pieces of the tibia (I about 1e-3 kg·m²)
# limit the knee and ankle kd to a few N·m·s/rad at dt = 1e-4 s.
posture_hold:
  neck_lower:     {kp_Nm_per_rad: 200.0,  kd_Nms_per_rad: 4.0}
  neck_upper:     {kp_Nm_per_rad: 200.0,  kd_Nms_per_rad: 4.0}
  thoracic:       {kp_Nm_per_rad: 1500.0, kd_Nms_per_rad: 30.0}
  lumbar:         {kp_Nm_per_rad: 1500.0, kd_Nms_per_rad: 30.0}
  shoulder:       {kp_Nm_per_rad: 100.0,  kd_Nms_per_rad: 2.0}
  elbow:          {kp_Nm_per_rad: 50.0,   kd_Nms_per_rad: 1.0}
  hip:            {kp_Nm_per_rad: 1500.0, kd_Nms_per_rad: 30.0}
  knee:           {kp_Nm_per_rad: 1500.0, kd_Nms_per_rad: 4.0}
  ankle:          {kp_Nm_per_rad: 1500.0, kd_Nms_per_rad: 3.0}
