// Build-time helper of the codegen tests: writes a design.json given as the first argument
// again, with the rotor_observer block `rotorforge design` ships (the all-rotor observer
// designed for the design's vehicle and sample period), to the second argument. The headers
// of the FaultTolerantController tests are generated from it, as from a design's output.
#include <fstream>
#include <iostream>
#include <sstream>

#include "codegen/design_file.hpp"
#include "design/cli/common_options.hpp"
#include "design/runs/rotor_observer_design.hpp"
#include "design/spec/spec.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: with_rotor_observer IN.json OUT.json\n";
    return 2;
  }
  try {
    std::ifstream in(argv[1], std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    rotorforge::codegen::Design d = rotorforge::codegen::read_design_json(text.str(), argv[1]);
    // The noise the Gammas are chosen under: the built-in spec's sensors (verification.sensor_noise),
    // which examples/paper.yaml, the spec of these designs, keeps.
    const rotorforge::runs::RotorObserverDesign& r = rotorforge::runs::rotor_observer_for(
        d.vehicle, d.sample_period, rotorforge::runs::rotor_measurement_noise(rotorforge::spec::load_spec("")));
    d.rotor_observer = rotorforge::cli::rotor_observer_block(r, d.sample_period);
    std::ofstream out(argv[2], std::ios::binary);
    out << rotorforge::codegen::write_design_json(d);
    return out ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "with_rotor_observer: " << e.what() << "\n";
    return 1;
  }
}
