// libFuzzer target: a spec's observer block, as `rotorforge lmi` and `generate` read it: the
// spec loader passes the block through (it is opaque to the key table) and
// observer::observer_problem_from_yaml validates it. Only the parser contract
// (fuzz_contract.hpp) is checked; the LMI is not solved.
#include <cstddef>
#include <cstdint>
#include <string>

#include "design/lmi/observer_yaml.hpp"
#include "design/spec/spec.hpp"
#include "tests/fuzz/fuzz_contract.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  rotorforge::fuzz::expect_contract("fuzz.yaml", [&] {
    const rotorforge::spec::Spec s = rotorforge::spec::load_spec_text(text, "fuzz.yaml");
    (void)rotorforge::observer::observer_problem_from_yaml(s.observer, "fuzz.yaml");
  });
  return 0;
}
