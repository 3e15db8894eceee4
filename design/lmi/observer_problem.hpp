// The fault-estimation observer problem of Section IV and its design.
//
// Plant (44):      dx/dt = A x + B u + E f,   y = C x
// Observer (46):   dx^/dt = A x^ + B u + E f^ - L (y^ - y),   y^ = C x^
// Errors (47):     e_x = x^ - x,  e_y = y^ - y = C e_x,  e_f = f^ - f
// Fault laws:      adaptive (49):  df^/dt = -Gamma F e_y
//                  fast (PI):      df^/dt = -Gamma F (de_y/dt + sigma e_y)
//                                  (Zhang, Jiang, Cocquempot, IJCAS 6(3), 2008, with the sign
//                                  of (49) because e_y = y^ - y as in (47))
// Theorem 4.1 (51): P > 0, P A + A^T P - Y C - C^T Y^T < 0, E^T P = F C; L = P^-1 Y (52).
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <string>

namespace rotorforge::observer {

enum class Law { adaptive, fast };

enum class ObjectiveKind {
  feasibility,  // any solution of the law's LMI
  decay_rate,   // He(P A - Y C) + 2 alpha P < 0: error decays at least like exp(-alpha t)
  min_gain,     // minimise t with ||Y|| <= t, i.e. [[t I, Y], [Y^T, t I]] >= 0
  hinf,         // minimise the L2 gain g from measurement noise to e_x (bounded real lemma,
                // design_lmis.hpp), subject to (51)
};

// Chilali-Gahinet LMI regions for eig(A - L C); each part is optional.
struct PoleRegion {
  std::optional<double> disk_center;  // [rad/s], a point on the real axis (negative: stable)
  std::optional<double> disk_radius;  // [rad/s]
  std::optional<double> sector_half_angle_deg;  // about the negative real axis, in (0, 90)

  bool has_disk() const { return disk_center.has_value() && disk_radius.has_value(); }
  bool has_sector() const { return sector_half_angle_deg.has_value(); }
};

struct Objective {
  ObjectiveKind kind = ObjectiveKind::decay_rate;
  // The least decay rate alpha [1/s], imposed by every objective when > 0. The decay_rate
  // objective also maximises alpha inside the disk by bisection when a disk is given; without
  // one alpha is imposed as is (a full-order observer of a measured state reaches any rate,
  // so the maximum would be unbounded).
  double decay_rate = 0.0;
  PoleRegion region;
};

// What the design's observer selection must meet (observer.requirements), judged without
// measurement noise by the definitions of the fault scenarios' metrics (design/sim/metrics.hpp)
// on the selection's own runs; unset: no requirement. The selection then minimises the noisy
// cost among the candidates that meet them (design/observer/observer_selection.hpp).
struct EstimationRequirements {
  std::optional<double> step_settling_time;  // [s], every step of Fig. 9's schedule, 5 % band
  std::optional<double> sine_rms_error;      // RMS of f^ - f over t >= 10 s on 1.5 sin(w t) [units of f]
  double sine_frequency = 1.0;               // w [rad/s] (Fig. 10: 1)

  bool any() const { return step_settling_time.has_value() || sine_rms_error.has_value(); }
};

struct ObserverProblem {
  std::string model = "custom";  // takeoff | takeoff-printed | custom
  Eigen::MatrixXd A, B, C, E;    // n x n, n x m, p x n, n x r
  Eigen::MatrixXd Gamma;         // r x r learning rate, symmetric positive definite
  double sigma = 1.0;            // PI law weight of the integral term [1/s]
  Law law = Law::adaptive;
  Objective objective;
  // The sample period [s] of the discrete observer that runs (runtime/fault_observer.hpp,
  // exact discretisation); > 0: the certificate covers that discrete system as well
  // (discrete_certificate.hpp). 0: the continuous conditions only.
  double sample_period = 0.0;
  // What the observer's measurements y carry (the `-noisy` scenarios, the simulated selection
  // of observer_selection.hpp): one standard deviation per output [units of y], band-limited
  // like scenario III's noise (design/sim/noise.hpp, held for noise_sample_time). The LMIs and
  // the certificate do not depend on it.
  Eigen::VectorXd measurement_noise;
  double noise_sample_time = 0.01;  // [s]
  // How `rotorforge design` sets Gamma and the decay rate: by simulated estimation cost
  // (design/observer/observer_selection.hpp), or as given (false: selection: none).
  bool select_by_simulation = true;
  EstimationRequirements requirements;
};

std::string law_name(Law law);
std::string objective_name(ObjectiveKind kind);
// nullopt for an unknown name.
std::optional<Law> law_from_name(const std::string& name);
std::optional<ObjectiveKind> objective_from_name(const std::string& name);

}  // namespace rotorforge::observer
