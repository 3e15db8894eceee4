// Why not YAML::LoadAll: on some malformed input (a stray `,` or `]` at the top level, e.g.
// ",a]") yaml-cpp 0.7's parser returns a null document without consuming a token, and LoadAll
// asks for the next document forever, allocating as it goes (jbeder/yaml-cpp pull request 1319,
// after 0.8; Debian 12 ships 0.7). A 29-byte spec exhausted 2 GB this way. Here the documents
// are walked with YAML::Parser, two at most, and a document that starts where the previous one
// started is that malformed input. The first document itself is built by YAML::Load, which
// reads one document and stops.
#include "design/spec/single_document.hpp"

#include <sstream>

#include <yaml-cpp/eventhandler.h>

#include "design/common/errors.hpp"

namespace rotorforge::spec {

namespace {

// Records where each document starts; the content is built by YAML::Load.
class DocumentStarts : public YAML::EventHandler {
 public:
  YAML::Mark last;
  void OnDocumentStart(const YAML::Mark& mark) override { last = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

int line_of(const YAML::Mark& m) { return m.line >= 0 ? m.line + 1 : 0; }

}  // namespace

YAML::Node load_single_document(const std::string& text, const std::string& file) {
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentStarts starts;
    if (parser.HandleNextDocument(starts)) {
      const YAML::Mark first = starts.last;
      if (parser.HandleNextDocument(starts)) {
        if (starts.last.pos == first.pos)
          throw InputError(file, line_of(first), "(syntax)",
                           "malformed YAML: a ',', ']' or '}' outside any [ ] or { } list");
        throw InputError(file, line_of(starts.last), "(syntax)",
                         "a second YAML document; a spec is one document (remove the `---`)");
      }
    }
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(file, e.mark.line + 1, "(syntax)", "malformed YAML: " + e.msg);
  }
}

}  // namespace rotorforge::spec
