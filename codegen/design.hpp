// A complete controller design: everything the generated header bakes in, and everything
// needed to render it again (design.json is this struct, written by design_file.hpp).
// The values are in double; the header converts them to its scalar type.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "design/common/setting_names.hpp"
#include "runtime/controller.hpp"

namespace rotorforge::codegen {

// Metadata of one gain, copied from the spec key table (design/spec/key_table.hpp) when the
// design is made, so that design.json and the header's comments carry it.
struct GainMetadata {
  std::vector<double> default_value;  // one entry for a scalar gain
  double min = 0.0;
  double max = 0.0;
  bool min_exclusive = false;  // the range is (min, max] instead of [min, max]
  std::string unit;
  std::string meaning;
};

// A dense row-major matrix of the observer block.
struct Matrix {
  int rows = 0;
  int cols = 0;
  std::vector<double> data;  // rows * cols entries
  double at(int r, int c) const { return data[static_cast<std::size_t>(r * cols + c)]; }
};

// The fault-estimation observer of Section IV, eq. (44)-(52): matrices of the model (44),
// the LMI solution P, Y, F of (51), the gain L = P^-1 Y of (52), the learning rate Gamma of
// (49) with the fault-law gain Gamma F exactly as the LMI layer computed it (the runtime
// FaultObserver is configured with it), and the certificate the LMI layer computed.
struct ObserverDesign {
  std::string model;  // takeoff | takeoff-printed | custom (what y and u are)
  std::string law;    // adaptive (49) | fast
  double sigma = 1.0;          // weight of the fast law [1/s]
  double sample_period = 0.0;  // update period of the discrete observer [s]
  Matrix A, B, C, E, P, Y, F, L, Gamma, GammaF;
  nlohmann::ordered_json certificate;  // object with at least "passed": bool
  // How Gamma and the decay rate were chosen when `rotorforge design` selected them by
  // simulated estimation cost (design/observer/observer_selection.hpp); null otherwise.
  nlohmann::ordered_json selection;
  int state_size() const { return A.rows; }
  int input_size() const { return B.cols; }
  int output_size() const { return C.rows; }
  int fault_size() const { return E.cols; }
};

// The all-rotor fault observer (design/lmi/rotor_fault_model.hpp) as designed by
// `rotorforge design` for the vehicle and the sample period (design/runs/rotor_observer_design.hpp):
// the runtime FaultObserver<8, 4, 8, 4>'s row-major matrices and the certificate's figures.
// The header's FaultTolerantController runs exactly these numbers.
struct RotorObserverBlock {
  static constexpr int kStates = 8, kFaults = 4;  // and 4 inputs, 8 outputs
  std::string law = "fast";    // adaptive (49) | fast
  double sigma = 1.0;          // weight of the fast law [1/s]
  double sample_period = 0.0;  // [s], the controller's
  Matrix A, B, C, E, L, GammaF;  // 8x8, 8x4, 8x8, 8x4, 8x8, 4x8
  // The learning rate of each fault channel, Gamma = diag(Gamma): GammaF's row i is Gamma[i]
  // times row i of F. GammaF is what runs; Gamma records the choice.
  std::vector<double> Gamma;  // 4 entries
  // How the Gammas were chosen (design/observer/selection_json.hpp); null: not recorded.
  nlohmann::ordered_json selection;
  double decay_rate = 0.0;       // certified decay rate of the continuous error [1/s]
  double spectral_radius = 0.0;  // of the sampled error map (< 1)
};

struct SpecOrigin {
  std::string file;        // as given, or "<built-in paper spec>"
  std::uint64_t hash = 0;  // FNV-1a 64 of the spec text (fnv1a.hpp)
};

struct CodegenSettings {
  std::string name_space;  // C++ namespace of the header
  std::string scalar;      // "double" | "float"
  std::string header;      // file name of the header
};

struct Design {
  std::string tool_version;  // rotorforge version that made the design
  SpecOrigin spec;
  VehicleParams<double> vehicle{};
  ControllerGains<double> gains{};
  std::vector<GainMetadata> gain_metadata;  // one per gain_fields() entry, same order
  AttitudeLaw law = AttitudeLaw::kSlidingMode;
  Switching switching = Switching::kSaturation;
  bool control_filter = false;
  double sample_period = 1e-3;     // [s]
  double max_rotor_speed = 0.0;    // [rad/s]; 0: no limit (as the spec's key)
  double min_rotor_speed = 0.0;    // [rad/s]
  bool desired_angle_raw = true;   // controller.desired_angle
  bool tilt_from_measured_yaw = true;  // controller.tilt_yaw
  bool thrust_scaling = true;          // controller.thrust_scaling
  double yaw_governor_acceleration = 0.0;  // [rad/s^2]; 0: off
  double yaw_governor_frequency = 1.0;     // [rad/s]
  double reference_ramp = 0.0;     // [s]
  double integral_limit = 1.0;     // [m/s]
  double max_tilt = 1.2;           // [rad]
  double min_vertical_acceleration = 0.981;  // [m/s^2]
  std::optional<ObserverDesign> observer;
  std::optional<RotorObserverBlock> rotor_observer;
  CodegenSettings codegen;

  // The runtime configuration this design stands for (what the header's Controller runs).
  ControllerConfig<double> controller_config() const noexcept;
};

}  // namespace rotorforge::codegen
