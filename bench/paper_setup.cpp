#include "bench/paper_setup.hpp"

#include <stdexcept>
#include <string>

namespace rotorforge::bench {

const spec::Spec& paper_spec() {
  static const spec::Spec s = spec::load_spec("");
  return s;
}

const sim::Scenario& paper_scenario(const char* name) {
  const sim::Scenario* s = sim::find_scenario(paper_spec().scenarios, name);
  if (!s) throw std::runtime_error(std::string("the paper spec has no scenario ") + name);
  return *s;
}

ControllerConfig<double> paper_controller_config() {
  const sim::Scenario& sc = paper_scenario("paper-I");
  return paper_spec().controller_config(AttitudeLaw::kSlidingMode, sc.control_filter);
}

}  // namespace rotorforge::bench
