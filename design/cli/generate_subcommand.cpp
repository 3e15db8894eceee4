// rotorforge generate [DESIGN.json | SPEC] -o DIR [--namespace NS] [--scalar double|float]
//                     [--header NAME]
// From a design.json: writes DIR/<header> rendered from that file alone. From a spec (or no
// argument: the built-in paper spec): builds the design from the spec as written (its fixed
// gains, no tuning; the observer designed from its observer block) and writes
// DIR/design.json and DIR/<header>. Nothing is written when anything fails.
#include <iostream>

#include "codegen/design_file.hpp"
#include "codegen/generate.hpp"
#include "design/cli/commands.hpp"
#include "design/common/bounded_read.hpp"
#include "design/common/errors.hpp"
#include "design/common/limits.hpp"
#include "design/common/output_dir.hpp"
#include "design/spec/spec.hpp"

namespace rotorforge::cli {

namespace {

bool has_json_extension(const std::string& path) {
  const std::string ext = ".json";
  return path.size() >= ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0;
}

}  // namespace

void register_generate(CLI::App& app, GlobalOptions& g) {
  struct Options {
    std::string input, out;
    codegen::CodegenOverrides overrides;
  };
  auto o = std::make_shared<Options>();
  CLI::App* c = app.add_subcommand(
      "generate",
      "Write the controller header from a design.json, or design.json and the header from a spec's fixed gains");
  c->add_option("INPUT", o->input,
                "A design.json (read when the name ends in .json or the text starts with '{'), otherwise a "
                "YAML spec; default: the built-in paper spec");
  c->add_option("-o,--output", o->out, "Output folder")->required();
  c->add_option("--namespace", o->overrides.name_space, "Namespace of the header (overrides codegen.namespace); a header with the default name "
                "<namespace>.hpp is renamed with it unless --header is given");
  c->add_option("--scalar", o->overrides.scalar, "double | float (overrides codegen.scalar)");
  c->add_option("--header", o->overrides.header, "File name of the header (overrides codegen.header)");
  c->footer(
      "INPUT is a design when its file name ends in .json or its first non-blank character is '{'; "
      "then only the header is written, from that file alone. Otherwise INPUT is a spec: the design is "
      "built from it as written and DIR gets design.json and the header.");
  c->callback([o, &g]() {
    codegen::Design design;
    std::string source;
    bool from_spec = true;
    if (!o->input.empty()) {
      const std::string text = read_bounded(o->input, limits::kMaxDesignJsonBytes, "INPUT", "kMaxDesignJsonBytes");
      from_spec = !(has_json_extension(o->input) || codegen::looks_like_design_json(text));
      source = o->input;
      design = from_spec ? codegen::design_from_spec_as_written(spec::load_spec_text(text, o->input))
                         : codegen::read_design_json(text, o->input);
    } else {
      const spec::Spec s = spec::load_spec("");
      source = s.file;
      design = codegen::design_from_spec_as_written(s);
    }
    codegen::apply_overrides(design, o->overrides);
    const codegen::OutputFiles files = codegen::generated_files(design, source, from_spec);
    codegen::write_output_files(o->out, files);
    if (!g.quiet) {
      std::cerr << "generate: " << (from_spec ? "design from the spec " : "from the design ") << source << " ->";
      for (const auto& f : files) std::cerr << " " << o->out << "/" << f.first;
      std::cerr << " (namespace " << design.codegen.name_space << ", " << design.codegen.scalar
                << (design.observer ? ", with FaultObserver" : "") << ")\n";
    }
  });
}

}  // namespace rotorforge::cli
