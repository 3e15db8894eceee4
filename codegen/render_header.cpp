#include "codegen/render_header.hpp"

#include <stdexcept>
#include <utility>

#include "codegen/amalgamate.hpp"
#include "codegen/header_data.hpp"
#include "codegen/literals.hpp"
#include "codegen/names.hpp"
#include "codegen/rotor_observer_block.hpp"
#include "codegen/status_bits.hpp"
#include "codegen/strict_template.hpp"
#include "design/common/errors.hpp"

namespace rotorforge::codegen {

namespace {

const std::string& file_of(const FileSet& files, const std::string& name) {
  const auto it = files.find(name);
  if (it == files.end()) throw std::logic_error("the generator has no file " + name);
  return it->second;
}

// With --scalar float, every number of the vehicle, the gains and the settings must be a
// float as well (literals.hpp): named here, so that the error says which value it is.
void float_problems(const Design& d, const std::string& source) {
  auto check = [&](const std::string& field, double x) {
    try {
      (void)float_literal(x);
    } catch (const std::invalid_argument& e) {
      throw InputError(source, 0, field, std::string("cannot be written as float: ") + e.what());
    }
  };
  const VehicleParams<double>& v = d.vehicle;
  check("vehicle.mass", v.mass);
  check("vehicle.arm_length", v.arm_length);
  check("vehicle.thrust_coefficient", v.thrust_coefficient);
  check("vehicle.drag_torque_coefficient", v.drag_torque_coefficient);
  check("vehicle.rotor_inertia", v.rotor_inertia);
  check("vehicle.gravity", v.gravity);
  for (int i = 0; i < 3; ++i) {
    const std::string k = "[" + std::to_string(i) + "]";
    check("vehicle.inertia" + k, v.inertia[i]);
    check("vehicle.rotational_drag" + k, v.rotational_drag[i]);
    check("vehicle.translational_drag" + k, v.translational_drag[i]);
  }
  for (int i = 0; i < 4; ++i) {
    const std::string k = "[" + std::to_string(i) + "]";
    check("vehicle.rotors" + k + ".thrust_coefficient", v.rotor_thrust_coefficient[i]);
    check("vehicle.rotors" + k + ".drag_torque_coefficient", v.rotor_drag_torque_coefficient[i]);
    check("vehicle.rotors" + k + ".position[0]", v.rotor_position[i][0]);
    check("vehicle.rotors" + k + ".position[1]", v.rotor_position[i][1]);
  }
  check("controller.sample_period", d.sample_period);
  check("vehicle.max_rotor_speed", d.max_rotor_speed);
  check("vehicle.min_rotor_speed", d.min_rotor_speed);
  const ControllerGains<double>& g = d.gains;
  for (int i = 0; i < 3; ++i) {
    const std::string k = "[" + std::to_string(i) + "]";
    check("controller.c" + k, g.c[i]);
    check("controller.k" + k, g.k[i]);
    check("controller.k_bs" + k, g.k_bs[i]);
    check("controller.eta" + k, g.eta[i]);
    check("controller.integral" + k, g.integral[i]);
  }
  for (int i = 0; i < 6; ++i) check("controller.rho[" + std::to_string(i) + "]", g.rho[i]);
  check("controller.boundary_layer", g.boundary_layer);
  check("controller.command_filter.frequency", g.filter_frequency);
  check("controller.command_filter.feedforward_frequency", g.feedforward_frequency);
  if (d.rotor_observer) {
    const RotorObserverBlock& o = *d.rotor_observer;
    check("rotor_observer.sigma", o.sigma);
    check("rotor_observer.sample_period", o.sample_period);
    const std::pair<const char*, const Matrix*> mats[] = {{"A", &o.A}, {"B", &o.B}, {"C", &o.C},
                                                          {"E", &o.E}, {"L", &o.L}, {"GammaF", &o.GammaF}};
    for (const auto& m : mats)
      for (int r = 0; r < m.second->rows; ++r)
        for (int c = 0; c < m.second->cols; ++c)
          if (const double x = m.second->at(r, c); x != 0.0)
            check(std::string("rotor_observer.") + m.first + "[" + std::to_string(r) + "][" + std::to_string(c) + "]", x);
  }
}

void validate(const Design& d, const std::string& source) {
  if (const std::string p = namespace_problem(d.codegen.name_space); !p.empty())
    throw InputError(source, 0, "codegen.namespace", p);
  if (const std::string p = scalar_problem(d.codegen.scalar); !p.empty())
    throw InputError(source, 0, "codegen.scalar", p);
  if (const std::string p = header_name_problem(d.codegen.header); !p.empty())
    throw InputError(source, 0, "codegen.header", p);
  // The rotor_observer block's sizes and numbers before anything is rendered from it (a
  // Design need not have come from a checked design.json).
  if (d.rotor_observer) {
    const BlockProblem p = rotor_observer_problem(*d.rotor_observer);
    if (!p.field.empty()) throw InputError(source, 0, p.field, p.what);
    if (d.rotor_observer->sample_period != d.sample_period)
      throw InputError(source, 0, "rotor_observer.sample_period", "differs from controller.sample_period");
  }
  if (d.codegen.scalar == "float") float_problems(d, source);
  if (d.observer && !d.observer->certificate.at("passed").get<bool>())
    throw NoSolution("certificate", "the design's observer failed its certificate (" +
                                        d.observer->certificate.value("first_failure", std::string("?")) +
                                        "); it is not generated");
}

}  // namespace

std::vector<std::string> runtime_roots(const Design& d) {
  std::vector<std::string> roots{"runtime/controller.hpp"};
  if (d.observer) roots.push_back("runtime/fault_observer.hpp");
  if (d.rotor_observer) roots.push_back("runtime/rotor_fault_estimator.hpp");
  return roots;
}

GeneratedHeader render_header(const Design& d, const std::string& source, const FileSet& files) {
  validate(d, source);
  const ScalarType t = d.codegen.scalar == "float" ? ScalarType::kFloat : ScalarType::kDouble;
  const Amalgamation runtime = amalgamate(runtime_roots(d), files);
  const std::vector<StatusBit> bits = parse_status_bits(file_of(files, "runtime/types.hpp"), "runtime/types.hpp");
  try {
    std::string observer_class;
    if (d.observer) {
      observer_class = render_strict(file_of(files, "templates/fault_observer.hpp.in"),
                                     "templates/fault_observer.hpp.in", fault_observer_data(*d.observer, t));
    }
    std::string rotor_observer_class;
    if (d.rotor_observer) {
      rotor_observer_class =
          render_strict(file_of(files, "templates/fault_tolerant_controller.hpp.in"),
                        "templates/fault_tolerant_controller.hpp.in", rotor_observer_data(*d.rotor_observer, t));
    }
    const std::string text =
        render_strict(file_of(files, "templates/controller_header.hpp.in"), "templates/controller_header.hpp.in",
                      controller_header_data(d, t, runtime, bits, observer_class, rotor_observer_class));
    return GeneratedHeader{d.codegen.header, text};
  } catch (const std::invalid_argument& e) {
    // A number the scalar type cannot represent (literals.hpp).
    throw InputError(source, 0, "codegen.scalar", std::string("cannot write the design as ") + scalar_name(t) + ": " + e.what());
  }
}

GeneratedHeader render_header(const Design& d, const std::string& source) {
  return render_header(d, source, embedded_files());
}

}  // namespace rotorforge::codegen
