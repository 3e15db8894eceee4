#include "codegen/gain_fields.hpp"

namespace rotorforge::codegen {

const std::vector<GainField>& gain_fields() {
  using G = ControllerGains<double>;
  static const std::vector<GainField> fields = {
      {"c", "c", 3, [](G& g) { return g.c; }},
      {"k", "k", 3, [](G& g) { return g.k; }},
      {"rho", "rho", 6, [](G& g) { return g.rho; }},
      {"k_bs", "k_bs", 3, [](G& g) { return g.k_bs; }},
      {"boundary_layer", "boundary_layer", 1, [](G& g) { return &g.boundary_layer; }},
      {"command_filter.frequency", "filter_frequency", 1, [](G& g) { return &g.filter_frequency; }},
      {"command_filter.damping", "filter_damping", 1, [](G& g) { return &g.filter_damping; }},
      {"control_filter.bandwidth", "control_filter_bandwidth", 1,
       [](G& g) { return &g.control_filter_bandwidth; }},
      {"eta", "eta", 3, [](G& g) { return g.eta; }},
      {"integral", "integral", 3, [](G& g) { return g.integral; }},
      {"command_filter.feedforward_frequency", "feedforward_frequency", 1,
       [](G& g) { return &g.feedforward_frequency; }},
  };
  return fields;
}

}  // namespace rotorforge::codegen
