// libFuzzer target: the --inputs CSV reader sim::parse_input_csv on arbitrary bytes. Beyond
// the parser contract (fuzz_contract.hpp), rows that parse must be what the replay relies
// on: at least one row, finite values, times starting at >= 0 and strictly increasing.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "design/sim/input_replay.hpp"
#include "tests/fuzz/fuzz_contract.hpp"

namespace {

void check_rows(const std::vector<rotorforge::sim::InputSample>& rows) {
  if (rows.empty() || !(rows.front().t >= 0.0)) std::abort();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (!std::isfinite(rows[i].t)) std::abort();
    for (double u : rows[i].u)
      if (!std::isfinite(u)) std::abort();
    if (i > 0 && !(rows[i].t > rows[i - 1].t)) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  rotorforge::fuzz::expect_contract("fuzz.csv", [&] { check_rows(rotorforge::sim::parse_input_csv(text, "fuzz.csv")); });
  return 0;
}
