# Muscle activation levels of the swing phase of gait: Table 2 ("Muscle activation levels - Swing phase") of the
# paper 26-0163 (Investigating the influence of the 3D muscle representation with hybrid active properties in the
# Ansys Hans human body model for vehicle safety applications), which took them from the experiments of its
# reference [19]. The paper drives its 1D EHTM and hybrid legs with these constant levels for the 500 ms swing
# simulation and until the impact (150 ms hybrid, 223 ms EHTM).
#
# quantity: activation. The values are levels of the muscle activity q (the steady state the muscle is fed to
# reach), not stimulations: the run derives the stimulation STIM from each level through the activation dynamics'
# steady state (muscles.activation_dynamics). Feeding the level as STIM would activate the muscles much more than
# the table says: with Hatze dynamics (Kistemaker et al. 2006 constants, rho = c*eta = 7.2 at l_CE = l_CE,opt)
# STIM 0.3 gives q = (rho*0.3)^3/(1 + (rho*0.3)^3) ~ 0.9.
#
# Table 2 lists eight muscles. vastus_lateralis and vastus_intermedius (muscles of the AM50 body,
# data/bodies/am50/muscles/muscles.yaml) are not in it: they stay at muscles.activation.default (0 unless the
# scenario sets it). The names apply to both legs; a scenario can override one side with <name>_r or <name>_l.
name: paper_table2_swing
quantity: activation
description: Swing-phase activation levels of the paper's Table 2 (from its reference [19]), constant in time
levels:
  semitendinosus: 0.50
  biceps_femoris_long_head: 0.20
  rectus_femoris: 0.30
  vastus_medialis: 0.30
  gastrocnemius_medialis: 0.30
  gastrocnemius_lateralis: 0.30
  tibialis_anterior: 0.60
  soleus: 0.10
