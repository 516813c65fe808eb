# Gait start posture of the paper (Paper 26-0163, "Simulations with the Ansys Hans pedestrian HBM", Fig 8 left):
# upper body and left leg as in the TB024 mid-stance posture (tb024_midstance.yaml), the right leg set at an
# angle ready to initiate the swing phase with the included knee angle phi_K = 122 deg and the included hip
# angle phi_H = 161 deg (180 deg = straight): knee flexion 180 - 122 = 58 deg, hip extension 180 - 161 = 19 deg
# (the thigh behind the trunk line, as at toe-off: gait2392 subject01 toe-off hip -9.3 deg, knee 49.6 deg
# flexion, anatomy-am50.md §5.1). Ankle: 10 deg plantarflexion as near toe-off (gait2392 -4.3..-7.5 deg,
# rounded; engineering choice).
name: gait_start
description: right leg ready to swing (phi_K 122 deg, phi_H 161 deg), upper body and left leg as TB024
struck_side: right
root: {x_m: 0.0, y_m: 0.0, heading_deg: 0.0}
coordinates:
  hip_r_flexion_deg: -19.0
  knee_r_flexion_deg: 58.0
  # The patella turned with the knee (its hinge is on the femoral condyle axis through the knee joint centre), so
  # the patellar ligament starts at its rest length; left at 0 it would start stretched by the knee flexion and
  # hold about 340 J (measured in gait-swing: 132 J of work on the leg and 212 J dissipated in its damper).
  patellofemoral_r_flexion_deg: 58.0
  ankle_r_dorsiflexion_deg: -10.0
  hip_l_flexion_deg: 15.0
  knee_l_flexion_deg: 15.0
  patellofemoral_l_flexion_deg: 15.0   # as the right patella: the ligament at rest length
  ankle_l_dorsiflexion_deg: 0.0
  shoulder_r_flexion_deg: 10.0
  shoulder_l_flexion_deg: -10.0
  elbow_r_flexion_deg: 15.0
  elbow_l_flexion_deg: 15.0
