// The recorders of an impact run (recorder.h). Each declares its columns, records at the output samples (and
// every step where it needs to) and fills its part of the RunResult. add_run_recorders() adds them in the order
// of the output files' columns:
//   trajectories.csv  t_s, landmarks in W [m], landmarks in the vehicle frame V [m] (with a vehicle)
//   joints.csv        t_s, joint coordinates [deg | m], included knee and hip angles [deg]
//   timeseries.csv    t_s, head COG acceleration [m/s^2, g], whole-body COM [m], section loads [N, N·m],
//                     contact force per vehicle zone [N], energy audit [J]
//   muscles.csv       t_s, per 1D muscle: stim, activation [-], l_MTC, l_CE [m], v_MTC [m/s], F_MTC, F_CE, F_PEE,
//                     F_SEE [N] (muscles.representation: 1d)
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "scenarios/recorder.h"
#include "scenarios/sim_muscles.h"

namespace ped::scenarios {

/// Landmark positions (trajectories.csv); traces "<landmark>_x", "<landmark>_z" of the report's landmarks (HC, C7,
/// T12, AC_R, AC_L, KR, KL, AR, AL).
std::unique_ptr<Recorder> landmark_recorder(const Sim& sim);
/// Joint coordinates and included knee/hip angles (joints.csv); traces by coordinate name; the struck knee's
/// bending and shear maxima.
std::unique_ptr<Recorder> joint_recorder(const Sim& sim);
/// Steps at an engine hard joint limit, per joint (every step, within 0.25 deg or 0.25 mm of the limit).
std::unique_ptr<Recorder> joint_limit_recorder(const Sim& sim);
/// Head COG acceleration, the finite difference of the head's COM velocity over every step, and whether the
/// head touches the vehicle in each step; HIC15/HIC36, 3 ms clip, peak, risk, and the HIC15 warning (a spike
/// window, a run without head contact, or a joint at an engine hard limit inside the window: reads
/// RunResult::joint_limits, so it finishes after joint_limit_recorder()).
std::unique_ptr<Recorder> head_recorder(const Sim& sim);
/// The struck side's patella: its largest displacement on the femur and the patellar ligament's largest strain.
std::unique_ptr<Recorder> patella_recorder(const Sim& sim);
/// Whole-body centre of mass: rigid segments and soft-body nodes.
std::unique_ptr<Recorder> com_recorder(const Sim& sim);
/// That centre of mass now [m]: the segments' mass-weighted COM and every soft-body node with its mass.
engine::Vec3 whole_body_com(const Sim& sim);
/// Section loads of every named bone section; peak strain per section, the struck leg's headline loads.
std::unique_ptr<Recorder> section_recorder(const Sim& sim);
/// Contact force per vehicle zone; first contact, head impact, zone peaks, contact energy (with a vehicle).
std::unique_ptr<Recorder> vehicle_recorder(const Sim& sim);
/// The energy audit (energy_*_J columns and the residual); built at t0, before the first step.
std::unique_ptr<Recorder> energy_audit(const Sim& sim);
/// The 1D muscles (muscles.csv: per muscle stim, activation, l_MTC, v_MTC, l_CE, F_MTC, F_CE, F_PEE, F_SEE) and
/// their peaks; only with Sim::muscles.
std::unique_ptr<Recorder> muscle_recorder(const Sim& sim);
/// The gait swing (body.hip_fixed runs): time to the paper's 177 deg included knee angle (every step, interpolated
/// between steps), largest included knee and hip angles of the swing leg (the struck side).
std::unique_ptr<Recorder> swing_recorder(const Sim& sim);
/// Kinematic snapshots at the output samples nearest to `times_s` (the paper's Appendix 1).
std::unique_ptr<Recorder> snapshot_recorder(const Sim& sim, std::vector<double> times_s);
/// The ParaView series (output.vtk) in `dir`/vtk: bones and soft muscle volumes, every 1/vtk_sample_rate_hz.
std::unique_ptr<Recorder> vtk_recorder(const Sim& sim, const std::string& dir, spdlog::logger& log);

/// Every recorder of an impact run, in file-column order (VTK only when `dir` is given and output.vtk is set).
void add_run_recorders(Recorders& recorders, const Sim& sim, const std::string& dir, spdlog::logger& log);

}  // namespace ped::scenarios
