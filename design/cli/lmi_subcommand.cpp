// rotorforge lmi [SPEC] -o DIR      solve (51) for the spec's observer block: DIR/observer.json
// rotorforge lmi --check FILE.json  certify given matrices against (51)
#include "codegen/observer_from_spec.hpp"
#include "design/cli/commands.hpp"
#include "design/cli/lmi_command.hpp"
#include "design/common/errors.hpp"
#include "design/lmi/observer_yaml.hpp"
#include "design/spec/spec.hpp"

namespace rotorforge::cli {

void register_lmi(CLI::App& app, GlobalOptions& g) {
  struct Options { std::string spec, out, check; bool json = false; };
  auto o = std::make_shared<Options>();
  CLI::App* c = app.add_subcommand("lmi", "Solve the observer LMI (51) of Theorem 4.1, or certify given matrices");
  c->add_option("SPEC", o->spec, "Spec file with an observer: block (default: the built-in paper spec)");
  c->add_option("-o,--output", o->out, "Output folder for observer.json");
  c->add_option("--check", o->check, "observer.json-format file holding A, B, C, E, P, F and Y or L to certify");
  c->add_flag("--json", o->json, "Print the result object on stdout");
  c->add_flag("-q,--quiet", g.quiet, "Print no progress lines");
  c->callback([o, &g]() {
    int code = 0;
    if (!o->check.empty()) {
      if (!o->spec.empty() || !o->out.empty())
        throw InputError("", 0, "--check", "--check FILE.json takes no SPEC and no -o");
      code = run_lmi_check(o->check, o->json);
    } else {
      if (o->out.empty()) throw InputError("", 0, "-o", "an output folder is required (-o DIR)");
      const spec::Spec s = spec::load_spec(o->spec);
      if (!s.observer.IsDefined() || s.observer.IsNull())
        throw InputError(s.file, 0, "observer", "the spec has no observer: block to design");
      code = run_lmi_design(codegen::observer_problem_of(s), o->out, o->json, g.quiet);
    }
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace rotorforge::cli
