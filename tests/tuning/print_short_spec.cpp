// Prints the short tuning spec of short_spec.hpp for the shell tests that run the CLI on it
// (mpi_tune_test.sh), with the tuning keys given as arguments, one YAML line each:
//   print_short_spec "monte_carlo: 0" "budget: 10"
#include <iostream>
#include <string>

#include "tests/tuning/short_spec.hpp"

int main(int argc, char** argv) {
  std::string overrides;
  for (int i = 1; i < argc; ++i) overrides += std::string("  ") + argv[i] + "\n";
  try {
    std::cout << rotorforge::testing::short_spec_yaml(overrides);
  } catch (const std::exception& e) {
    std::cerr << "print_short_spec: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
