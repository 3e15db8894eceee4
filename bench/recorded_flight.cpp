#include "bench/recorded_flight.hpp"

#include <limits>
#include <map>

#include "bench/paper_setup.hpp"
#include "design/sim/simulator.hpp"

namespace rotorforge::bench {

namespace {

FlightSamples record(int samples) {
  const spec::Spec& spec = paper_spec();
  const sim::Scenario& sc = paper_scenario("paper-I");
  Controller<double> ctrl(paper_controller_config());
  const model::Plant plant(sc.plant_params(spec.vehicle), model::PlantModel::kDesign);
  const Mixer<double> nominal(spec.vehicle, std::numeric_limits<double>::infinity());
  const double h = spec.simulation.step;

  FlightSamples out;
  model::State x = sc.initial_state;
  model::PlantInput in;
  for (int k = 0; k < samples; ++k) {
    const Reference<double> r = sim::evaluate(sc.reference, k * h);
    double xa[kStateSize];
    for (int i = 0; i < kStateSize; ++i) xa[i] = x[i];
    const Command<double> cmd = ctrl.update(xa, r);
    double clipped[4];
    nominal.to_rotor_speeds_squared(cmd.u, in.rotor_speed_squared, clipped);
    out.state.push_back(x);
    out.reference.push_back(r);
    out.rotor_speed_squared.push_back({in.rotor_speed_squared[0], in.rotor_speed_squared[1],
                                       in.rotor_speed_squared[2], in.rotor_speed_squared[3]});
    sim::rk4_step(plant, in, h, x);
  }
  return out;
}

}  // namespace

const FlightSamples& paper_flight(int samples) {
  static std::map<int, FlightSamples> cache;
  auto it = cache.find(samples);
  if (it == cache.end()) it = cache.emplace(samples, record(samples)).first;
  return it->second;
}

}  // namespace rotorforge::bench
