// A force element: code of ours that puts loads on the bodies of a World every step (passive joint laws, the
// soft muscles' confinement tethers, the 1D active muscles, the vehicle's zone contact), and keeps the account of
// the energy it exchanges with them.
//
// Protocol, once per step of the run loop (scenarios/run.cpp):
//   for every element: apply(world)     loads from the state at world.time(), held over the coming step
//   world.step()
//   for every element: settle(world)    the work of those held loads over the step just taken
// The run's energy balance is made of energy() of every element; no element is named there.
#pragma once

#include <string>

#include "engine/api/world.h"

namespace ped::engine {

/// Energy an element has exchanged with the bodies since t0, in J.
struct ElementEnergy {
  /// W: work of the element's loads on the bodies it acts on (positive: energy given to them) [J].
  double work = 0.0;
  /// E_s: energy held by the element itself now (elastic energy of a contact or a tether) [J].
  double stored = 0.0;
  /// D: energy the element has turned into heat (hysteresis, damping, friction) [J].
  double dissipated = 0.0;
};

class ForceElement {
 public:
  virtual ~ForceElement() = default;
  /// Short identifier used in messages and the energy audit ("passive_joints", "tethers", "vehicle").
  virtual std::string name() const = 0;
  /// Adds the element's loads for the next step, computed from the state at w.time(); they are held constant
  /// over the step (World's load convention).
  virtual void apply(World& w) = 0;
  /// After the step: accounts the work of the held loads over the step just taken.
  virtual void settle(const World& w) = 0;
  /// The energy account since t0.
  virtual ElementEnergy energy() const = 0;
};

}  // namespace ped::engine
