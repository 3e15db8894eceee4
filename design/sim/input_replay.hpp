// Open-loop replay of recorded inputs (`simulate --controller openloop --inputs U.csv`):
// a CSV with the header `t,U1,U2,U3,U4`, held between rows (zero-order hold) and turned
// into squared rotor speeds by the nominal mixer, as a controller's command would be.
#pragma once

#include <string>
#include <vector>

#include "runtime/mixer.hpp"
#include "runtime/types.hpp"

namespace rotorforge::sim {

struct InputSample {
  double t;
  double u[4];
};

// Parses the CSV text; errors are InputError naming file, line and column.
std::vector<InputSample> parse_input_csv(const std::string& text, const std::string& file);
std::vector<InputSample> load_input_csv(const std::string& path);

class InputReplay {
 public:
  InputReplay(std::vector<InputSample> samples, const VehicleParams<double>& nominal,
              double control_period);
  Command<double> update(const double (&x)[12], const Reference<double>& r) noexcept;
  void reset() noexcept { step_ = 0; index_ = 0; }

 private:
  std::vector<InputSample> samples_;
  Mixer<double> mixer_;
  double period_;
  long step_ = 0;
  std::size_t index_ = 0;
};

}  // namespace rotorforge::sim
