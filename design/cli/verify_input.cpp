#include "design/cli/verify_input.hpp"

#include <filesystem>

#include "codegen/design_file.hpp"
#include "codegen/observer_from_spec.hpp"
#include "design/cli/common_options.hpp"
#include "design/common/bounded_read.hpp"
#include "design/common/errors.hpp"
#include "design/common/limits.hpp"

namespace rotorforge::cli {

namespace {

bool ends_with_json(const std::string& path) {
  const std::string ext = ".json";
  return path.size() >= ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0;
}

// The controller of a design, on the campaign's spec (codegen::design_from_spec inverted).
void apply_design(const codegen::Design& d, spec::Spec& s) {
  s.vehicle = d.vehicle;
  spec::ControllerSettings& c = s.controller;
  c.gains = d.gains;
  c.switching = d.switching;
  c.control_filter = d.control_filter;
  c.sample_period = d.sample_period;
  c.max_rotor_speed = d.max_rotor_speed;
  c.min_rotor_speed = d.min_rotor_speed;
  c.desired_angle_raw = d.desired_angle_raw;
  c.tilt_from_measured_yaw = d.tilt_from_measured_yaw;
  c.thrust_scaling = d.thrust_scaling;
  c.yaw_governor_acceleration = d.yaw_governor_acceleration;
  c.yaw_governor_frequency = d.yaw_governor_frequency;
  c.reference_ramp = d.reference_ramp;
  c.integral_limit = d.integral_limit;
  c.max_tilt = d.max_tilt;
  c.min_vertical_acceleration = d.min_vertical_acceleration;
}

std::optional<runs::TakeoffObserverGains> observer_of(const codegen::Design& d) {
  if (!d.observer) return std::nullopt;
  const codegen::ObserverDesign& o = *d.observer;
  if (o.state_size() != 2 || o.input_size() != 1 || o.output_size() != 2 || o.fault_size() != 1) return std::nullopt;
  runs::TakeoffObserverGains g;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      g.A[static_cast<std::size_t>(i * 2 + j)] = o.A.at(i, j);
      g.C[static_cast<std::size_t>(i * 2 + j)] = o.C.at(i, j);
      g.L[static_cast<std::size_t>(i * 2 + j)] = o.L.at(i, j);
    }
    g.B[static_cast<std::size_t>(i)] = o.B.at(i, 0);
    g.E[static_cast<std::size_t>(i)] = o.E.at(i, 0);
    g.gamma_f[static_cast<std::size_t>(i)] = o.GammaF.at(0, i);
  }
  g.sigma = o.sigma;
  g.law = o.law == "fast" ? FaultLaw::kFast : FaultLaw::kAdaptive;
  return g;
}

}  // namespace

VerifyInput load_verify_input(const std::string& input, const std::string& spec_file, const std::string& gains_file) {
  VerifyInput in;
  bool design = false;
  std::string text;
  if (!input.empty()) {
    std::error_code ec;
    if (std::filesystem::is_directory(input, ec)) throw InputError(input, 0, "SPEC", "is a folder, not a spec or design.json");
    text = read_bounded(input, limits::kMaxDesignJsonBytes, "SPEC", "kMaxDesignJsonBytes");
    design = ends_with_json(input) || codegen::looks_like_design_json(text);
  }
  if (!design) {
    if (!spec_file.empty()) throw InputError("", 0, "--spec", "--spec goes with a design.json input; here SPEC is the spec");
    in.spec = load_spec_with_gains(input, gains_file);
    in.source = in.spec.file;
    return in;
  }
  if (!gains_file.empty()) throw InputError("", 0, "--gains", "a design.json has its own gains; --gains goes with a spec");
  const codegen::Design d = codegen::read_design_json(text, input);
  std::string campaign = spec_file;
  if (campaign.empty() && d.spec.file != spec::kBuiltinSpecName) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(d.spec.file, ec)) campaign = d.spec.file;
  }
  in.spec = spec::load_spec(campaign);
  apply_design(d, in.spec);
  in.design_observer = observer_of(d);
  // The reader checked the block's sizes and that its sample period is the design's.
  if (d.rotor_observer) in.design_rotor_observer = rotor_observer_gains(*d.rotor_observer);
  // The noisy scenarios' measurement noise is the campaign spec's sensors', not the design's.
  if (in.design_observer) set_measurement_noise(codegen::observer_problem_of(in.spec), *in.design_observer);
  in.source = input;
  in.from_design = true;
  return in;
}

}  // namespace rotorforge::cli
