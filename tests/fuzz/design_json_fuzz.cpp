// libFuzzer target: the design.json reader codegen::read_design_json on arbitrary bytes
// (`rotorforge generate DESIGN.json` reads hand-edited or truncated files). Beyond the parser
// contract (fuzz_contract.hpp), a design that reads must write back to text that reads to
// the same text again: the round trip design_file.hpp promises.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "codegen/design_file.hpp"
#include "tests/fuzz/fuzz_contract.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  rotorforge::fuzz::expect_contract("fuzz.json", [&] {
    const rotorforge::codegen::Design d = rotorforge::codegen::read_design_json(text, "fuzz.json");
    const std::string once = rotorforge::codegen::write_design_json(d);
    const std::string twice =
        rotorforge::codegen::write_design_json(rotorforge::codegen::read_design_json(once, "fuzz.json"));
    if (once != twice) std::abort();
  });
  return 0;
}
