// observer.json: an observer design as JSON (nlohmann-json), and the reader `lmi --check`
// uses. Matrices are arrays of rows; doubles are written so that they read back bit for bit.
//
//   { "format": "rotorforge-observer", "version": 1, "model": "takeoff",
//     "A", "B", "C", "E", "P", "Y", "F", "L", "Gamma", "GammaF": matrices,
//     "sigma": number, "law": "adaptive" | "fast",
//     "objective": { "kind", "value", "decay_rate", "pole_region": {...} },
//     "solver": { "name": "CSDP", "solve_seconds", "calls" },
//     "certificate": { "passed", "first_failure", "reason", margins, "poles", "conditions" } }
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "design/lmi/certificate.hpp"
#include "design/lmi/design_observer.hpp"

namespace rotorforge::observer {

// ordered_json: the keys are written in the order above, readable top to bottom.
nlohmann::ordered_json certificate_to_json(const Certificate& c);
nlohmann::ordered_json design_to_json(const ObserverDesign& d);

// What `lmi --check` certifies: the model, the matrices, and the objective's value.
struct CheckInput {
  ObserverProblem problem;
  ObserverGains gains;  // Y = P L when only L was given
  double objective_value = 0.0;
};

// Required: P, F, and Y or L; A, C, E unless "model" names a built-in model (then they
// default to it). Optional: B, Gamma, sigma, law, objective (default: feasibility).
// A missing or malformed field is an InputError naming it.
CheckInput check_input_from_json(const nlohmann::json& j, const std::string& file);
// Reads and parses the file; unreadable files and JSON syntax errors are InputErrors (with
// the line of the syntax error).
CheckInput read_check_input(const std::string& path);

}  // namespace rotorforge::observer
