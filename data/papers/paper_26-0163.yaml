# The seed paper's results, for `pedimpact reproduce paper` (scenarios/reproduce/paper_items.h; docs/reproduce.md).
#
# Source: "Investigating the influence of the 3D muscle representation with hybrid active properties in the Ansys
# Hans human body model for vehicle safety applications", Paper Number 26-0163 (../shared/seed/000_fe4724e4734066e4.txt).
# Every number below is quoted from its text (section and sentence in `source`); the figures' curves are not in the
# text, so where the paper shows only a curve its item is the statement the text makes about it.
#
# Each item compares one of our measured values (`ours`: a key of paper.json's `measured`, made by
# scenarios/reproduce/measure.cpp) with the paper:
#   agree: {ratio_within: f}     ours within [paper / f, paper * f] (the issue asks for agreement "in direction and
#                                magnitude, not to the digit": f = 2 for magnitudes)
#   agree: {below: x}            ours < x            agree: {above: x}          ours > x
#   agree: {less_than: KEY}      ours < measured KEY agree: {greater_than: KEY} ours > measured KEY
#   agree: {equals: "text"}      ours == text
#   margin: m                    with less_than / greater_than: the difference must pass m |KEY| (relative). Every
#                                order below carries 0.05: on the paper's case the 8/2 impact mesh is within 1.3 %
#                                (HIC15), 2.0 % (head impact time) and 6.6 % (tibia moment) of the 16/4 mesh
#                                (scenarios/paper-fcr-20kmh.yaml), so an order of less than 5 % is within the model's
#                                resolution and is no order; the paper's orders are 12-35 % apart
#   check: true                  the item is one of issue 14's checks (not a paper number): reproduce exits 1 when
#                                it fails
# `why`: the known reason, shown when ours and the paper's disagree (each one measured, docs/soft-muscles.md and
# docs/muscle-rigs.md). No parameter of the model is tuned to any of these numbers.
name: paper_26-0163
title: "Investigating the influence of the 3D muscle representation with hybrid active properties in the Ansys Hans HBM (Paper 26-0163)"

sections:
  - {id: table1, title: "Table 1 and Figure 5: stress-strain of the hybrid rabbit tibialis anterior",
     text: "The rabbit TA volume between two bodies, fully activated (Hatze), stretched to 25 % belly strain at 1, 10 and 25 1/s (pedimpact muscle data/muscles/rigs/rabbit_ta_stress_strain.yaml). NRMSE of the normalised belly stress against the reference, mean over the rates. The paper's reference is Myers et al. 1998, whose curves were not found; ours is Siebert et al. 2015's isometric rabbit TA force-length (data/muscles/validation/siebert2015_rabbit_ta.yaml)."}
  - {id: figure6, title: "Figure 6: necking at the highest strain rate",
     text: "The belly's layers at the end of the stretch: largest over smallest layer stretch (1 + strain), the largest over the rates (the fastest, 25 1/s, in every run so far). 1 is a uniform stretch."}
  - {id: figure7, title: "Figure 7: isometric force-length at activation 0.3",
     text: "The modified EHTM's hybrid volume held at belly lengths around its rest length, active at q = 0.3 and passive; the active force normalised by q F_max against the EHTM's Hill curve (pedimpact muscle data/muscles/rigs/rabbit_ta_force_length.yaml)."}
  - {id: figure10, title: "Figure 10: the gait swing",
     text: "scenarios/gait-swing.yaml with the soft leg volumes (8/2 mesh), the Table 2 activations, the pelvis held: the swing leg's included knee and hip angles. The paper's impact time is the swing's peak (highest knee and hip angles)."}
  - {id: figure12, title: "Figure 12: landmark trajectories, FCR 20 km/h",
     text: "scenarios/paper-impact-from-swing.yaml: the FCR at 20 km/h from each model's swing peak, the hip released, the activations continuing; passive from the hybrid swing's state. Landmarks in the vehicle frame."}
  - {id: figure13, title: "Figure 13: head COG acceleration and HIC15",
     text: "Head centre-of-gravity acceleration magnitude; HIC15 over the whole run."}
  - {id: figure14, title: "Figure 14: femur and tibia section forces",
     text: "Resultant shear force at the struck leg's mid-femur and lower-leg sections; peak over the run."}
  - {id: bones, title: "Bone strain and the patella",
     text: "Largest principal strain of the cortical bone sections. The struck patella's largest displacement on the femur from its position at the impact's start: our patella is hinged on the femoral condyle axis, so this is its turn about the axis as the knee moves, never a dislocation. The patellar ligament's largest strain is in paper.json (impact.<model>.patellar_ligament_strain_max_pct): the 1D lines run over the patella to the tibia and leave the ligament slack, the hybrid quadriceps tendons end on the patella and stretch it."}
  - {id: checks, title: "Issue 14's checks",
     text: "Normal termination, energy balance and the smallest tetrahedron volume ratio of every body run; the rest-force check of the hybrid volume."}

items:
  # ---- Table 1 / Figure 5
  - id: table1.nrmse.ehtm_modified
    section: table1
    quantity: "NRMSE, modified EHTM"
    unit: "%"
    paper: 15
    source: "Table 1: Modified EHTM 15 %"
    ours: rig.stress_strain.ehtm_modified.nrmse_mean_pct
    agree: {ratio_within: 2}
    why: "Our reference is a substitute (Siebert et al. 2015, isometric): it has no eccentric force enhancement, which the Hill models have (1.35-1.49 F_iso while stretched at 1-25 1/s), so its error measures mostly that at 10 and 25 1/s; Myers et al. 1998's stimulated curves rise with strain and would not."
  - id: table1.nrmse.mat_s15
    section: table1
    quantity: "NRMSE, *MAT_S15"
    unit: "%"
    paper: 17
    source: "Table 1: MAT S15 17 %"
    ours: rig.stress_strain.mat_s15.nrmse_mean_pct
    agree: {ratio_within: 2}
    why: "As for the modified EHTM: the substitute reference is isometric. Our MAT_S15 set samples the modified EHTM's own force-length and force-velocity curves (data/muscles/sets), so it behaves as the modified EHTM does."
  - id: table1.order
    section: table1
    quantity: "modified EHTM's NRMSE below *MAT_S15's"
    unit: "%"
    paper: "15 < 17 ('the modified EHTM has the lowest NRMSE')"
    source: "Stress-Strain Response of a Hybrid Muscle: 'The results indicate that the modified EHTM has the lowest NRMSE.'"
    ours: rig.stress_strain.ehtm_modified.nrmse_mean_pct
    agree: {less_than: rig.stress_strain.mat_s15.nrmse_mean_pct}
    margin: 0.05
    why: "Our MAT_S15 curves are tables sampled from the modified EHTM, so the two are the same model to a fraction of a per cent; the paper's MAT_S15 had curves fitted to data."
  - id: figure5.ehtm_stiff
    section: table1
    quantity: "stress at 25 % strain, full EHTM above the modified EHTM (mean over rates)"
    unit: "kPa"
    paper: "'the default EHTM in a hybrid setting exhibited a very stiff response'"
    source: "Stress-Strain Response of a Hybrid Muscle"
    ours: rig.stress_strain.ehtm.stress_end_mean_kPa
    agree: {greater_than: rig.stress_strain.ehtm_modified.stress_end_mean_kPa}
    margin: 0.05
    why: "The whole-strand EHTM puts its SEE in series with the CE inside the fibre; if it is not stiffer here, the tendon carriers took the stretch."

  # ---- Figure 6
  - id: figure6.necking.mat_s15
    section: figure6
    quantity: "largest layer stretch ratio over the rates, *MAT_S15 (necking: above 1.05)"
    unit: "-"
    paper: "'MAT_S15 exhibits instability at higher strain rates, which leads to necking and uneven extension at high strains near the transition zone'"
    source: "Stress-Strain Response of a Hybrid Muscle, Figure 6"
    ours: rig.stress_strain.mat_s15.layer_stretch_ratio_max
    agree: {above: 1.05}
    why: "Our fibres are one state per muscle (the paper's PART_AVERAGED) with the same force in every strand, and our MAT_S15 samples the modified EHTM's curves: only the matrix and inertia decide where the belly stretches, and on the shipped 12/3 mesh (3 belly layers) it stretches uniformly. LS-DYNA's constant-curve MAT_S15 (rabbit_tibialis_anterior_s15_constant) on the 30/3 mesh does stretch unevenly next to the distal transition zone (layer stretch ratio 1.075, docs/muscle-rigs.md). 1.05 is the rigs' own test for 'without necking' (tests/bodies_soft_rig)."
  - id: figure6.uniform.ehtm_modified
    section: figure6
    quantity: "largest layer stretch ratio over the rates, modified EHTM (uniform: below 1.05)"
    unit: "-"
    paper: "Figure 6 (left): the modified EHTM's belly extends evenly"
    source: "Stress-Strain Response of a Hybrid Muscle, Figure 6"
    ours: rig.stress_strain.ehtm_modified.layer_stretch_ratio_max
    agree: {below: 1.05}
    why: "The belly necks where the paper's modified EHTM did not."

  # ---- Figure 7
  - id: figure7.deviation
    section: figure7
    quantity: "largest |f_norm - Hill curve| from the rest length up"
    unit: "-"
    paper: "'close correlation'"
    source: "Isometric Force-Length Relationship, Figure 7"
    ours: rig.force_length.ehtm_modified.deviation_max_from_rest
    agree: {below: 0.07}
    why: "Below 0.07 q F_max is the share the 3D matrix and the tendon carriers take at rest on the 8/2 mesh (0.058 measured) plus 0.01: more than that is a defect of the volume, not of the fibres (tests/bodies_soft_rig)."
  - id: figure7.deviation_rms
    section: figure7
    quantity: "rms of f_norm - Hill curve, every length"
    unit: "-"
    paper: "'close correlation'"
    source: "Isometric Force-Length Relationship, Figure 7"
    ours: rig.force_length.ehtm_modified.deviation_rms
    agree: {below: 0.07}
    why: "The bound is the one above (the matrix's share at rest, on the whole curve). Below the rest length the belly fibres shorten the nearly incompressible belly (nu 0.499), which resists: at 0.76 l_CE,opt the volume gives 0.70 against 0.85 (docs/muscle-rigs.md). The ascending limb depends on the matrix's compressibility and the mesh."

  # ---- Figure 10
  - id: figure10.time_to_177.hybrid
    section: figure10
    quantity: "time to 177 deg knee angle, hybrid"
    unit: "ms"
    paper: 150
    source: "Kinematic Study: 'For the hybrid model, the impact time was set to 150 ms ... the knee and hip angles are approximately 177°'"
    ours: swing.hybrid.time_to_177_ms
    agree: {ratio_within: 2}
    why: "With the soft volumes the swing leg does not reach 177 deg: the volumes' tethers, node-bone contact and matrix resist the knee's extension (they dissipate about 100 J over the swing); the 1D lines with the same volumes fall short too, the rigid 1D body reaches 177 deg in 50 ms."
  - id: figure10.time_to_177.1d
    section: figure10
    quantity: "time to 177 deg knee angle, 1D"
    unit: "ms"
    paper: 223
    source: "Kinematic Study: 'for the EHTM model, it was set to 223 ms'"
    ours: swing.1d.time_to_177_ms
    agree: {ratio_within: 2}
    why: "As for the hybrid swing: the soft volumes resist the knee's extension."
  - id: figure10.peak_time.hybrid
    section: figure10
    quantity: "swing peak (impact time), hybrid"
    unit: "ms"
    paper: 150
    source: "Kinematic Study: the impact time, the time to reach the highest hip and knee angles, hybrid 150 ms"
    ours: swing.hybrid.peak_time_ms
    agree: {ratio_within: 2}
    why: "Not traced. Our swing leg stops extending (its first peak) well before the paper's and below 177 deg; the rigid-body 1D swing (no soft volumes) reaches 177 deg at 50 ms, so our muscles extend the knee faster than the paper's and the soft volumes stop it short. The paper gives neither its muscles' parameters nor its leg's inertia to compare with."
  - id: figure10.peak_time.1d
    section: figure10
    quantity: "swing peak (impact time), 1D"
    unit: "ms"
    paper: 223
    source: "Kinematic Study: 1D 223 ms"
    ours: swing.1d.peak_time_ms
    agree: {ratio_within: 2}
    why: "Not traced. As for the hybrid swing: our leg extends faster than the paper's and the soft volumes stop it short of 177 deg."
  - id: figure10.hybrid_faster
    section: figure10
    quantity: "hybrid reaches its peak before 1D"
    unit: "ms"
    paper: "150 < 223 ('the hybrid model can achieve the final angles faster')"
    source: "Kinematic Study, Figure 10"
    ours: swing.hybrid.peak_time_ms
    agree: {less_than: swing.1d.peak_time_ms}
    margin: 0.05
    why: "Not traced. Our 1D lines and hybrid fibres have the same EHTM parameters and activations and differ in where the force acts: the lines along their routed paths onto the bones, the fibres through the volumes' nodes, which the matrix and tethers load too. The paper explains its slower 1D swing by stress concentrations where its beams meet the bones (nodal rigid bodies), which our rigid bones cannot show."
  - id: figure10.knee_at_peak.hybrid
    section: figure10
    quantity: "knee angle at the peak, hybrid"
    unit: "deg"
    paper: 177
    source: "Kinematic Study: 'At this time the knee and hip angles are approximately 177°'"
    ours: swing.hybrid.knee_at_peak_deg
    agree: {ratio_within: 1.05}
    why: "The soft volumes resist the knee's extension (see the time to 177 deg)."
  - id: figure10.knee_at_peak.1d
    section: figure10
    quantity: "knee angle at the peak, 1D"
    unit: "deg"
    paper: 177
    source: "Kinematic Study"
    ours: swing.1d.knee_at_peak_deg
    agree: {ratio_within: 1.05}
    why: "The soft volumes resist the knee's extension."

  # ---- Figure 12
  - id: figure12.head_zone.passive
    section: figure12
    quantity: "head impact zone, passive"
    unit: ""
    paper: "bonnet"
    source: "Kinematic response: 'the impact point on the HBM's head is on the bonnet across all modelling approaches'"
    ours: impact.passive.head_impact_zone
    agree: {equals: bonnet}
    why: "Not traced. The passive head lands behind the bonnet's rear edge of our generic FCR (data/vehicles/fcr.yaml, placeholder geometry), the active ones in front of it: the edge lies between the models' head contact points."
  - id: figure12.head_zone.1d
    section: figure12
    quantity: "head impact zone, 1D"
    unit: ""
    paper: "bonnet"
    source: "Kinematic response"
    ours: impact.1d.head_impact_zone
    agree: {equals: bonnet}
    why: "Not traced. The passive head lands behind the bonnet's rear edge of our generic FCR (data/vehicles/fcr.yaml, placeholder geometry), the active ones in front of it: the edge lies between the models' head contact points."
  - id: figure12.head_zone.hybrid
    section: figure12
    quantity: "head impact zone, hybrid"
    unit: ""
    paper: "bonnet"
    source: "Kinematic response"
    ours: impact.hybrid.head_impact_zone
    agree: {equals: bonnet}
    why: "Not traced. The passive head lands behind the bonnet's rear edge of our generic FCR (data/vehicles/fcr.yaml, placeholder geometry), the active ones in front of it: the edge lies between the models' head contact points."
  - id: figure12.similar
    section: figure12
    quantity: "head path: hybrid nearer the passive one than 1D (rms distance until head contact)"
    unit: "mm"
    paper: "'The passive model and the one with the hybrid muscle model exhibit similar responses ... The EHTM model demonstrates an entirely different response.'"
    source: "Kinematic response, Figure 12"
    ours: impact.hybrid.head_path_rms_to_passive_mm
    agree: {less_than: impact.1d.head_path_rms_to_passive_mm}
    margin: 0.05
    why: "Not traced. The three head paths lie within a few centimetres of each other up to head contact: the paper's 'entirely different' 1D response does not appear, and the cause the paper gives for it, the patella pulled out of the joint, cannot happen to our hinged patella."
  - id: figure12.head_time.passive_first
    section: figure12
    quantity: "head impact time, passive before hybrid"
    unit: "ms"
    paper: "passive shorter ('This leads to a shorter head impact time in the passive model')"
    source: "Kinematic response"
    ours: impact.passive.head_impact_time_ms
    agree: {less_than: impact.hybrid.head_impact_time_ms}
    margin: 0.05
    why: "Not traced. The three head impact times lie close together (see the values; the paper gives none), and which comes first is decided by differences of a few milliseconds."
  - id: figure12.head_time.1d_first
    section: figure12
    quantity: "head impact time, 1D before hybrid"
    unit: "ms"
    paper: "1D shorter ('resulting in a shorter head impact time')"
    source: "Kinematic response"
    ours: impact.1d.head_impact_time_ms
    agree: {less_than: impact.hybrid.head_impact_time_ms}
    margin: 0.05
    why: "The paper's shorter 1D head time follows from its lower leg pulled along the bumper by the displaced patella; our hinged patella cannot be displaced out of the joint, and the three head impact times lie close together."

  # ---- Figure 13
  - id: figure13.hic15.passive
    section: figure13
    quantity: "HIC15, passive"
    unit: "-"
    paper: 160.7
    source: "Kinematic response: 'Hybrid – 120.7, EHTM – 216.8, and Passive – 160.7'"
    ours: impact.passive.hic15
    agree: {ratio_within: 2}
    why: "Our head strikes the vehicle in a short, hard pulse (the HIC15 window of 4-5 ms lies inside the head contact: hic15_head_contact_share in the run's summary.json) at 7.7-8.6 m/s: the generic FCR's bonnet and windscreen stiffnesses are placeholders (data/vehicles/fcr.yaml: class-typical public data, not the TB024 values), where the paper's are FE structures; and the far arm's shoulder and elbow (in the 1D run also the struck ankle) are at their rigid engine limits inside the window (the run's hic15_warning, joint_limit_steps; issue 15)."
  - id: figure13.hic15.1d
    section: figure13
    quantity: "HIC15, 1D"
    unit: "-"
    paper: 216.8
    source: "Kinematic response"
    ours: impact.1d.hic15
    agree: {ratio_within: 2}
    why: "Our head strikes the vehicle in a short, hard pulse (the HIC15 window of 4-5 ms lies inside the head contact: hic15_head_contact_share in the run's summary.json) at 7.7-8.6 m/s: the generic FCR's bonnet and windscreen stiffnesses are placeholders (data/vehicles/fcr.yaml: class-typical public data, not the TB024 values), where the paper's are FE structures; and the far arm's shoulder and elbow (in the 1D run also the struck ankle) are at their rigid engine limits inside the window (the run's hic15_warning, joint_limit_steps; issue 15)."
  - id: figure13.hic15.hybrid
    section: figure13
    quantity: "HIC15, hybrid"
    unit: "-"
    paper: 120.7
    source: "Kinematic response"
    ours: impact.hybrid.hic15
    agree: {ratio_within: 2}
    why: "Our head strikes the vehicle in a short, hard pulse (the HIC15 window of 4-5 ms lies inside the head contact: hic15_head_contact_share in the run's summary.json) at 7.7-8.6 m/s: the generic FCR's bonnet and windscreen stiffnesses are placeholders (data/vehicles/fcr.yaml: class-typical public data, not the TB024 values), where the paper's are FE structures; and the far arm's shoulder and elbow (in the 1D run also the struck ankle) are at their rigid engine limits inside the window (the run's hic15_warning, joint_limit_steps; issue 15)."
  - id: figure13.hic15.hybrid_below_passive
    section: figure13
    quantity: "HIC15 hybrid below passive"
    unit: "-"
    paper: "120.7 < 160.7"
    source: "Kinematic response"
    ours: impact.hybrid.hic15
    agree: {less_than: impact.passive.hic15}
    margin: 0.05
    why: "Not traced. Each HIC15 is one short head strike whose height depends on where and how fast the head lands (head_impact_zone, wad_head_m, head_impact_speed_mps in the runs' summary.json) on placeholder vehicle stiffnesses; differences of that strike between the runs outweigh what the leg muscles change."
  - id: figure13.hic15.1d_highest
    section: figure13
    quantity: "HIC15 1D above passive"
    unit: "-"
    paper: "216.8 > 160.7"
    source: "Kinematic response"
    ours: impact.1d.hic15
    agree: {greater_than: impact.passive.hic15}
    margin: 0.05
    why: "The paper's 1D run is the highest from its patella pulled out of the joint, which our hinged patella cannot do; each of our HIC15 is one short head strike on placeholder vehicle stiffnesses."
  - id: figure13.peak.passive
    section: figure13
    quantity: "head COG acceleration peak, passive"
    unit: "g"
    paper: 52.0
    source: "Kinematic response: 'the acceleration of the head COG being 18% higher (0.51 mm/ms²) than in the active model (0.43 mm/ms²)': 0.51 mm/ms² = 510 m/s² = 52.0 g"
    ours: impact.passive.head_peak_g
    agree: {ratio_within: 2}
    why: "Our peaks are the head's strike on the vehicle (about 1 ms after head contact) on placeholder bonnet and windscreen stiffnesses (data/vehicles/fcr.yaml), with the far arm's shoulder and elbow at their rigid engine limits in that window (hic15_warning; issue 15)."
  - id: figure13.peak.hybrid
    section: figure13
    quantity: "head COG acceleration peak, hybrid"
    unit: "g"
    paper: 43.8
    source: "Kinematic response: 0.43 mm/ms² = 430 m/s² = 43.8 g"
    ours: impact.hybrid.head_peak_g
    agree: {ratio_within: 2}
    why: "Our peaks are the head's strike on the vehicle (about 1 ms after head contact) on placeholder bonnet and windscreen stiffnesses (data/vehicles/fcr.yaml), with the far arm's shoulder and elbow at their rigid engine limits in that window (hic15_warning; issue 15)."
  - id: figure13.peak.1d
    section: figure13
    quantity: "head COG acceleration peak, 1D"
    unit: "g"
    paper: 79.1
    source: "Kinematic response: 'an increased head COG acceleration of 77.6 mm/ms²', read as 0.776 mm/ms² = 776 m/s² = 79.1 g (77.6 mm/ms² would be 7900 g, which a HIC15 of 216.8 cannot hold; our reading, not the paper's words)"
    ours: impact.1d.head_peak_g
    agree: {ratio_within: 2}
    why: "Our peaks are the head's strike on the vehicle (about 1 ms after head contact) on placeholder bonnet and windscreen stiffnesses (data/vehicles/fcr.yaml), with the far arm's shoulder and elbow at their rigid engine limits in that window (hic15_warning; issue 15)."
  - id: figure13.peak.passive_above_hybrid
    section: figure13
    quantity: "head acceleration peak, passive above hybrid"
    unit: "g"
    paper: "52.0 > 43.8 ('18% higher')"
    source: "Kinematic response"
    ours: impact.passive.head_peak_g
    agree: {greater_than: impact.hybrid.head_peak_g}
    margin: 0.05
    why: "Our peaks are the head's strike on the vehicle (about 1 ms after head contact) on placeholder bonnet and windscreen stiffnesses (data/vehicles/fcr.yaml), with the far arm's shoulder and elbow at their rigid engine limits in that window (hic15_warning; issue 15)."

  # ---- Figure 14
  - id: figure14.femur.hybrid_below_passive
    section: figure14
    quantity: "femur section force peak, hybrid below passive"
    unit: "N"
    paper: "'the hybrid model exhibited lower forces in both sections'"
    source: "Cross-sectional forces, Figure 14"
    ours: impact.hybrid.femur_force_peak_N
    agree: {less_than: impact.passive.femur_force_peak_N}
    margin: 0.05
    why: "Not traced."
  - id: figure14.femur.hybrid_below_1d
    section: figure14
    quantity: "femur section force peak, hybrid below 1D"
    unit: "N"
    paper: "'the hybrid model exhibited lower forces in both sections'"
    source: "Cross-sectional forces, Figure 14"
    ours: impact.hybrid.femur_force_peak_N
    agree: {less_than: impact.1d.femur_force_peak_N}
    margin: 0.05
    why: "Not traced."
  - id: figure14.tibia.hybrid_below_passive
    section: figure14
    quantity: "tibia section force peak, hybrid below passive"
    unit: "N"
    paper: "'the hybrid model exhibited lower forces in both sections'"
    source: "Cross-sectional forces, Figure 14"
    ours: impact.hybrid.tibia_force_peak_N
    agree: {less_than: impact.passive.tibia_force_peak_N}
    margin: 0.05
    why: "Not traced."
  - id: figure14.tibia.hybrid_below_1d
    section: figure14
    quantity: "tibia section force peak, hybrid below 1D"
    unit: "N"
    paper: "'the hybrid model exhibited lower forces in both sections'"
    source: "Cross-sectional forces, Figure 14"
    ours: impact.hybrid.tibia_force_peak_N
    agree: {less_than: impact.1d.tibia_force_peak_N}
    margin: 0.05
    why: "Not traced."

  # ---- bones and the patella
  - id: bones.strain.passive
    section: bones
    quantity: "largest cortical bone strain, passive"
    unit: "%"
    paper: "< 1.5"
    source: "Discussion: 'none of the elements exceeded a Maximum Principal Strain of 1.5 % in the cortical bones of the legs'"
    ours: impact.passive.bone_strain_max_pct
    agree: {below: 1.5}
    why: "Our sections' strain is beam theory on the section loads (injury/bone.h), the paper's is per element."
  - id: bones.strain.1d
    section: bones
    quantity: "largest cortical bone strain, 1D"
    unit: "%"
    paper: "< 1.5"
    source: "Discussion"
    ours: impact.1d.bone_strain_max_pct
    agree: {below: 1.5}
    why: "Our sections' strain is beam theory on the section loads (injury/bone.h), the paper's is per element."
  - id: bones.strain.hybrid
    section: bones
    quantity: "largest cortical bone strain, hybrid"
    unit: "%"
    paper: "< 1.5"
    source: "Discussion"
    ours: impact.hybrid.bone_strain_max_pct
    agree: {below: 1.5}
    why: "Our sections' strain is beam theory on the section loads (injury/bone.h), the paper's is per element."
  - id: bones.patella.1d_above_hybrid
    section: bones
    quantity: "patella displacement on the femur, 1D above hybrid"
    unit: "mm"
    paper: "'at the time of impact, the patella is displaced out of the joint' (1D); the hybrid leg 'stable'"
    source: "Kinematic response"
    ours: impact.1d.patella_displacement_max_mm
    agree: {greater_than: impact.hybrid.patella_displacement_max_mm}
    margin: 0.05
    why: "Our patella is hinged on the femoral condyle axis: its displacement on the femur is its turn about that axis with the knee, and it cannot leave the joint."

  # ---- issue 14's checks
  - {id: checks.swing.hybrid.status, section: checks, quantity: "gait swing, hybrid: termination", unit: "", paper: "normal termination", source: "issue 14, Checks", ours: swing.hybrid.status, agree: {equals: normal termination}, check: true, why: "See the run's summary.json reason."}
  - {id: checks.swing.hybrid.energy, section: checks, quantity: "gait swing, hybrid: energy balance error", unit: "%", paper: "<= 5", source: "issue 14, Checks", ours: swing.hybrid.energy_error_pct, agree: {below: 5}, check: true, why: "See the run's energy audit (timeseries.csv)."}
  - {id: checks.swing.hybrid.j_min, section: checks, quantity: "gait swing, hybrid: J_min", unit: "-", paper: "> 0.1", source: "issue 14, Checks", ours: swing.hybrid.j_min, agree: {above: 0.1}, check: true, why: "A tetrahedron nearly inverted."}
  - {id: checks.impact.passive.status, section: checks, quantity: "impact, passive: termination", unit: "", paper: "normal termination", source: "issue 14, Checks", ours: impact.passive.status, agree: {equals: normal termination}, check: true, why: "See the run's summary.json reason."}
  - {id: checks.impact.1d.status, section: checks, quantity: "impact, 1D: termination", unit: "", paper: "normal termination", source: "issue 14, Checks", ours: impact.1d.status, agree: {equals: normal termination}, check: true, why: "See the run's summary.json reason."}
  - {id: checks.impact.hybrid.status, section: checks, quantity: "impact, hybrid: termination", unit: "", paper: "normal termination", source: "issue 14, Checks", ours: impact.hybrid.status, agree: {equals: normal termination}, check: true, why: "See the run's summary.json reason."}
  - {id: checks.impact.passive.energy, section: checks, quantity: "impact, passive: energy balance error", unit: "%", paper: "<= 5", source: "issue 14, Checks", ours: impact.passive.energy_error_pct, agree: {below: 5}, check: true, why: "See the run's energy audit."}
  - {id: checks.impact.1d.energy, section: checks, quantity: "impact, 1D: energy balance error", unit: "%", paper: "<= 5", source: "issue 14, Checks", ours: impact.1d.energy_error_pct, agree: {below: 5}, check: true, why: "See the run's energy audit."}
  - {id: checks.impact.hybrid.energy, section: checks, quantity: "impact, hybrid: energy balance error", unit: "%", paper: "<= 5", source: "issue 14, Checks", ours: impact.hybrid.energy_error_pct, agree: {below: 5}, check: true, why: "See the run's energy audit."}
  - {id: checks.impact.passive.j_min, section: checks, quantity: "impact, passive: J_min", unit: "-", paper: "> 0.1", source: "issue 14, Checks", ours: impact.passive.j_min, agree: {above: 0.1}, check: true, why: "A tetrahedron nearly inverted."}
  - {id: checks.impact.1d.j_min, section: checks, quantity: "impact, 1D: J_min", unit: "-", paper: "> 0.1", source: "issue 14, Checks", ours: impact.1d.j_min, agree: {above: 0.1}, check: true, why: "A tetrahedron nearly inverted."}
  - {id: checks.impact.hybrid.j_min, section: checks, quantity: "impact, hybrid: J_min", unit: "-", paper: "> 0.1", source: "issue 14, Checks", ours: impact.hybrid.j_min, agree: {above: 0.1}, check: true, why: "A tetrahedron nearly inverted."}
  - {id: checks.rest_force.ehtm_modified, section: checks, quantity: "hybrid volume at rest, fully active, vs the EHTM alone (modified EHTM)", unit: "%", paper: "within 5", source: "issue 14, Checks", ours: rig.stress_strain.ehtm_modified.rest_force_vs_ehtm_abs_pct, agree: {below: 5}, check: true, why: "The matrix and the tendon carriers take more of the fibres' force at rest than the mesh should."}
  - {id: checks.rest_force.ehtm, section: checks, quantity: "hybrid volume at rest, fully active, vs the EHTM alone (whole-strand EHTM)", unit: "%", paper: "within 5", source: "issue 14, Checks", ours: rig.stress_strain.ehtm.rest_force_vs_ehtm_abs_pct, agree: {below: 5}, check: true, why: "The matrix takes more of the fibres' force at rest than the mesh should."}
