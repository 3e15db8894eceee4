// The runtime amalgamation: dependency order, hoisted standard includes, stripped guards,
// and a loud failure for a header that breaks the runtime's pattern.
#include <algorithm>

#include <gtest/gtest.h>

#include "codegen/amalgamate.hpp"
#include "codegen/embedded_files.hpp"
#include "codegen/status_bits.hpp"

namespace rotorforge::codegen {
namespace {

std::string header(const std::string& guard, const std::string& body) {
  return "// doc\n#ifndef " + guard + "\n#define " + guard + "\n\n" + body + "\n#endif  // " + guard + "\n";
}

std::string error_of(const FileSet& files) {
  try {
    amalgamate({"runtime/a.hpp"}, files);
  } catch (const AmalgamationError& e) {
    return e.what();
  }
  return "";
}

TEST(Amalgamate, DependenciesComeFirstOnceEachWithGuardsAndIncludesRemoved) {
  const FileSet files = {
      {"runtime/a.hpp", header("A_HPP", "#include <cmath>\n#include \"runtime/b.hpp\"\n#include \"runtime/c.hpp\"\nint a;")},
      {"runtime/b.hpp", header("B_HPP", "#include <limits>\n#include \"runtime/c.hpp\"\nint b;")},
      {"runtime/c.hpp", header("C_HPP", "#include <cmath>\nint c;")}};
  const Amalgamation m = amalgamate({"runtime/a.hpp"}, files);
  EXPECT_EQ(m.order, (std::vector<std::string>{"runtime/c.hpp", "runtime/b.hpp", "runtime/a.hpp"}));
  EXPECT_EQ(m.std_includes, (std::vector<std::string>{"cmath", "limits"}));
  EXPECT_EQ(m.code.find("#include"), std::string::npos);
  EXPECT_EQ(m.code.find("#ifndef"), std::string::npos);
  EXPECT_EQ(m.code.find("#endif"), std::string::npos);
  EXPECT_LT(m.code.find("int c;"), m.code.find("int b;"));
  EXPECT_LT(m.code.find("int b;"), m.code.find("int a;"));
  EXPECT_NE(m.code.find("// doc"), std::string::npos);  // the documentation stays
}

TEST(Amalgamate, AHeaderOffThePatternFailsLoudlyNamingIt) {
  const std::string b = header("B_HPP", "int b;");
  EXPECT_NE(error_of({{"runtime/a.hpp", "#pragma once\nint a;\n"}, {"runtime/b.hpp", b}}).find("runtime/a.hpp:1"),
            std::string::npos);
  EXPECT_NE(error_of({{"runtime/a.hpp", "#ifndef A\n#define B\nint a;\n#endif\n"}}), "");
  EXPECT_NE(error_of({{"runtime/a.hpp", "#ifndef A\n#define A\nint a;\n"}}), "");         // no #endif
  EXPECT_NE(error_of({{"runtime/a.hpp", "int x;\n#ifndef A\n#define A\n#endif\n"}}), "");  // code first
  EXPECT_NE(error_of({{"runtime/a.hpp", header("A", "#include <vector>")}}).find("<vector>"), std::string::npos);
  EXPECT_NE(error_of({{"runtime/a.hpp", header("A", "#include \"design/x.hpp\"")}}), "");
  EXPECT_NE(error_of({{"runtime/a.hpp", header("A", "#include \"runtime/missing.hpp\"")}}).find("missing"),
            std::string::npos);
  EXPECT_NE(error_of({{"runtime/a.hpp", header("A", "#include \"runtime/b.hpp\"")},
                      {"runtime/b.hpp", header("B", "#include \"runtime/a.hpp\"")}})
                .find("circular"),
            std::string::npos);
}

TEST(Amalgamate, TheRealRuntimeAmalgamatesWithOnlyTheAllowedStandardHeaders) {
  const Amalgamation m = amalgamate({"runtime/controller.hpp", "runtime/fault_observer.hpp"}, embedded_files());
  auto at = [&](const char* h) { return std::find(m.order.begin(), m.order.end(), h) - m.order.begin(); };
  EXPECT_LT(at("runtime/vehicle.hpp"), at("runtime/mixer.hpp"));
  EXPECT_LT(at("runtime/switching.hpp"), at("runtime/attitude_smc.hpp"));
  EXPECT_LT(at("runtime/types.hpp"), at("runtime/controller.hpp"));
  EXPECT_LT(at("runtime/fault_observer.hpp"), static_cast<long>(m.order.size()));
  for (const std::string& h : m.std_includes) EXPECT_TRUE(h == "cmath" || h == "cstdint" || h == "cstddef" || h == "limits") << h;
}

TEST(StatusBits, AreReadFromTheRuntimeTypesHeader) {
  const std::vector<StatusBit> bits = parse_status_bits(embedded_file("runtime/types.hpp"), "runtime/types.hpp");
  ASSERT_GE(bits.size(), 4u);
  bool saturated = false;
  for (const StatusBit& b : bits)
    if (b.name == "kStatusRotorSaturated") saturated = !b.doc.empty() && b.value == "1u << 0";
  EXPECT_TRUE(saturated);
  EXPECT_THROW(parse_status_bits("enum Other { kA = 1 };", "x"), AmalgamationError);
}

}  // namespace
}  // namespace rotorforge::codegen
