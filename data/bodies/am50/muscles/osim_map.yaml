# Mapping of the OpenSim generic model's body frames onto the AM50 frames (bodies/paths/am50_map.h).
#
# model_file: Rajagopal2016.osim in this directory is an unmodified copy of
#   opensim-org/opensim-models @ 20a888b9655e73fb84963d6e03eee3752cf6074b, Models/Rajagopal/Rajagopal2016.osim
#   (Rajagopal, Dembia, DeMers, Delp, Hicks & Delp 2016, IEEE Trans Biomed Eng 63:2068; Apache-2.0 license of
#   opensim-models) [F] (anatomy-am50.md "Primary files used").
#
# Each OpenSim body lands in one AM50 frame (data/bodies/am50/joints.yaml names: pelvis, femur_{s}, patella_{s},
# tibia_{s}, foot_{s}; a flexible bone's pieces share its frame orientation). The AM50 frame origin is a joint
# centre of the OpenSim model at its default pose:
#   origin_joint: J      -> the child-frame origin of joint J (the joint centre)
#   origin_midpoint: [A, B] -> the midpoint of two joint centres (pelvis: mid hip-joint centre MIDH)
#   origin_body: true    -> the OpenSim body origin (patella: its origin is the patella centre, matching the
#                           AM50 patella placed at the Rajagopal patellofemoral translation, body.yaml)
# Scale (uniform per segment, OpenSim Scale-tool style): the AM50 length named by am50_length divided by the
# distance of the two scale_joints centres in the OpenSim model; scale_same_as reuses another body's factor
# (patella with the femur, calcaneus with the tibia: no separate foot-length scaling, the foot muscles' insertion
# at the calcaneus lies within 5 cm of the ankle).
model_file: Rajagopal2016.osim

bodies:
  pelvis:    {frame: pelvis,    origin_midpoint: [hip_r, hip_l], scale_joints: [hip_r, hip_l], am50_length: hip_width}
  femur_r:   {frame: femur_r,   origin_joint: hip_r,         scale_joints: [hip_r, walker_knee_r], am50_length: thigh_length}
  patella_r: {frame: patella_r, origin_body: true,           scale_same_as: femur_r}
  tibia_r:   {frame: tibia_r,   origin_joint: walker_knee_r, scale_joints: [walker_knee_r, ankle_r], am50_length: shank_length}
  calcn_r:   {frame: foot_r,    origin_joint: ankle_r,       scale_same_as: tibia_r}
  femur_l:   {frame: femur_l,   origin_joint: hip_l,         scale_joints: [hip_l, walker_knee_l], am50_length: thigh_length}
  patella_l: {frame: patella_l, origin_body: true,           scale_same_as: femur_l}
  tibia_l:   {frame: tibia_l,   origin_joint: walker_knee_l, scale_joints: [walker_knee_l, ankle_l], am50_length: shank_length}
  calcn_l:   {frame: foot_l,    origin_joint: ankle_l,       scale_same_as: tibia_l}

# Stand-in AM50 reference for standalone use and tests, reproducing bodies/anthropometry.h step 1 with
# data/bodies/am50/body.yaml: length factor s_L = H (1 - f_A) / sum(L_ref) over the de Leva chain head+neck,
# upper, middle, lower trunk, thigh, shank (242.9 + 242.1 + 215.5 + 145.7 + 422.2 + 440.3 = 1708.7 mm) with
# H = 1.75 m, f_A = 0.039 -> s_L = 0.984255. The body assembly must pass the BodyModel's own values instead
# (Am50Reference: frame reference poses, segment lengths, bone axes); these are a copy for standalone runs.
am50_standin:
  hip_half_width_m: 0.07726          # body.yaml derivation.hip_half_width_m (Rajagopal 2016 hip_r z) [F]
  thigh_length_m: 0.415553           # s_L * 422.2 mm (de Leva 1996 HJC-KJC) [S]
  shank_length_m: 0.433368           # s_L * 440.3 mm (de Leva 1996 KJC-AJC) [S]
  ankle_height_m: 0.06825            # 0.039 * 1.75 m (Winter 2009 Fig 4.1) [S]
  patella_offset_m: [0.0524, 0.0, -0.0108]  # body.yaml derivation.patella.position_m (Rajagopal 2016) [F]
  heel_behind_ankle_m: 0.0738        # body.yaml derivation.heel_behind_ankle_m [F]
  foot_length_m: 0.254036            # s_L * 258.1 mm (de Leva 1996 HEEL-TTIP) [S]
