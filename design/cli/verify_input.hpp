// What `rotorforge verify` flies: a spec (with an optional gains.json on top), or a
// design.json as shipped. A design.json carries the vehicle and the controller but no
// scenarios or campaign, so those come from --spec, else from the spec the design names
// when that file is there, else from the built-in spec; the design's vehicle, gains and
// controller settings then replace the spec's.
#pragma once

#include <optional>
#include <string>

#include "design/runs/observed_controller.hpp"
#include "design/runs/rotor_fault_controller.hpp"
#include "design/spec/spec.hpp"

namespace rotorforge::cli {

struct VerifyInput {
  spec::Spec spec;
  std::string source;  // the file the controller came from
  // The observer of a design.json (fault scenarios fly it), or none.
  std::optional<runs::TakeoffObserverGains> design_observer;
  // The all-rotor observer of a design.json (the rotor-loss scenarios fly it), or none.
  std::optional<runs::RotorObserverGains> design_rotor_observer;
  bool from_design = false;
};

VerifyInput load_verify_input(const std::string& input, const std::string& spec_file, const std::string& gains_file);

}  // namespace rotorforge::cli
