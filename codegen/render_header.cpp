#include "codegen/render_header.hpp"

#include <stdexcept>

#include "codegen/amalgamate.hpp"
#include "codegen/header_data.hpp"
#include "codegen/literals.hpp"
#include "codegen/names.hpp"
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

void validate(const Design& d, const std::string& source) {
  if (const std::string p = namespace_problem(d.codegen.name_space); !p.empty())
    throw InputError(source, 0, "codegen.namespace", p);
  if (const std::string p = scalar_problem(d.codegen.scalar); !p.empty())
    throw InputError(source, 0, "codegen.scalar", p);
  if (const std::string p = header_name_problem(d.codegen.header); !p.empty())
    throw InputError(source, 0, "codegen.header", p);
  if (d.observer && !d.observer->certificate.at("passed").get<bool>())
    throw NoSolution("certificate", "the design's observer failed its certificate (" +
                                        d.observer->certificate.value("first_failure", std::string("?")) +
                                        "); it is not generated");
}

}  // namespace

std::vector<std::string> runtime_roots(const Design& d) {
  std::vector<std::string> roots{"runtime/controller.hpp"};
  if (d.observer) roots.push_back("runtime/fault_observer.hpp");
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
    const std::string text =
        render_strict(file_of(files, "templates/controller_header.hpp.in"), "templates/controller_header.hpp.in",
                      controller_header_data(d, t, runtime, bits, observer_class));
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
