#include "codegen/strict_template.hpp"

#include <algorithm>
#include <vector>

#include <kainjow/mustache.hpp>

namespace rotorforge::codegen {

namespace {

using Json = nlohmann::ordered_json;
namespace mu = kainjow::mustache;

struct Tag {
  enum class Kind { kVariable, kSection, kInverted, kEnd, kComment };
  Kind kind;
  std::string name;
  int line;
};

struct Node {
  Tag tag;
  std::vector<Node> children;  // for sections
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

class Checker {
 public:
  Checker(const std::string& text, std::string name) : text_(text), name_(std::move(name)) {}

  [[noreturn]] void fail(int line, const std::string& what) const {
    throw TemplateError(name_ + ":" + std::to_string(line) + ": " + what);
  }

  // Every tag of the template, in order.
  std::vector<Tag> collect_tags() const {
    std::vector<Tag> tags;
    std::size_t pos = 0;
    while ((pos = text_.find("{{", pos)) != std::string::npos) {
      const int line = 1 + static_cast<int>(std::count(text_.begin(), text_.begin() + static_cast<long>(pos), '\n'));
      const bool triple = text_.compare(pos, 3, "{{{") == 0;
      const std::string close = triple ? "}}}" : "}}";
      const std::size_t start = pos + (triple ? 3 : 2);
      const std::size_t end = text_.find(close, start);
      if (end == std::string::npos) fail(line, "unclosed tag");
      std::string body = trim(text_.substr(start, end - start));
      pos = end + close.size();
      if (body.empty()) fail(line, "empty tag");
      Tag t{Tag::Kind::kVariable, body, line};
      if (!triple) {
        bool sigil = true;
        switch (body[0]) {
          case '#': t.kind = Tag::Kind::kSection; break;
          case '^': t.kind = Tag::Kind::kInverted; break;
          case '/': t.kind = Tag::Kind::kEnd; break;
          case '!': t.kind = Tag::Kind::kComment; break;
          case '&': break;
          case '>': fail(line, "partials are not used in strict templates");
          case '=': fail(line, "delimiter changes are not used in strict templates");
          default: sigil = false; break;
        }
        if (sigil) t.name = trim(body.substr(1));
      }
      if (t.kind != Tag::Kind::kComment && t.name.empty()) fail(line, "tag without a name");
      tags.push_back(t);
    }
    return tags;
  }

  // The section tree, with balanced sections.
  std::vector<Node> tree(const std::vector<Tag>& tags) const {
    std::vector<Node> root;
    std::vector<std::vector<Node>*> stack{&root};
    std::vector<const Tag*> open;  // the sections open at this point, innermost last
    for (const Tag& t : tags) {
      if (t.kind == Tag::Kind::kComment) continue;
      if (t.kind == Tag::Kind::kEnd) {
        if (open.empty()) fail(t.line, "`{{/" + t.name + "}}` closes no section");
        if (open.back()->name != t.name)
          fail(t.line, "`{{/" + t.name + "}}` closes `" + open.back()->name + "` opened on line " +
                           std::to_string(open.back()->line));
        open.pop_back();
        stack.pop_back();
        continue;
      }
      stack.back()->push_back(Node{t, {}});
      if (t.kind == Tag::Kind::kSection || t.kind == Tag::Kind::kInverted) {
        open.push_back(&stack.back()->back().tag);
        stack.push_back(&stack.back()->back().children);
      }
    }
    if (!open.empty()) fail(open.back()->line, "section `" + open.back()->name + "` is never closed");
    return root;
  }

  void check(const std::vector<Node>& nodes, std::vector<const Json*>& ctx) const {
    for (const Node& n : nodes) {
      const Json* v = resolve(n.tag.name, ctx);
      if (!v) fail(n.tag.line, "tag `" + n.tag.name + "` has no value in the data");
      switch (n.tag.kind) {
        case Tag::Kind::kVariable:
          if (!v->is_string())
            fail(n.tag.line, "variable `" + n.tag.name + "` must be a string (numbers are formatted before rendering)");
          break;
        case Tag::Kind::kSection:
          if (v->is_boolean()) {
            if (v->get<bool>()) check(n.children, ctx);
          } else if (v->is_array()) {
            for (const Json& item : *v) {
              ctx.push_back(&item);
              check(n.children, ctx);
              ctx.pop_back();
            }
          } else if (v->is_object()) {
            ctx.push_back(v);
            check(n.children, ctx);
            ctx.pop_back();
          } else {
            fail(n.tag.line, "section `" + n.tag.name + "` must be a boolean, a list or an object");
          }
          break;
        case Tag::Kind::kInverted:
          if (!v->is_boolean() && !v->is_array())
            fail(n.tag.line, "inverted section `" + n.tag.name + "` must be a boolean or a list");
          if ((v->is_boolean() && !v->get<bool>()) || (v->is_array() && v->empty())) check(n.children, ctx);
          break;
        default: break;
      }
    }
  }

 private:
  // Mustache name resolution: "." is the current item; otherwise the first part of a dotted
  // name is looked up from the innermost context outwards, and the rest descends from there.
  static const Json* resolve(const std::string& name, const std::vector<const Json*>& ctx) {
    if (name == ".") return ctx.back();
    std::vector<std::string> parts;
    for (std::size_t b = 0;;) {
      const std::size_t e = name.find('.', b);
      parts.push_back(name.substr(b, e == std::string::npos ? std::string::npos : e - b));
      if (e == std::string::npos) break;
      b = e + 1;
    }
    const Json* found = nullptr;
    for (auto it = ctx.rbegin(); it != ctx.rend() && !found; ++it) {
      if ((*it)->is_object() && (*it)->contains(parts[0])) found = &(**it)[parts[0]];
    }
    for (std::size_t i = 1; found && i < parts.size(); ++i)
      found = found->is_object() && found->contains(parts[i]) ? &(*found)[parts[i]] : nullptr;
    return found;
  }

  const std::string& text_;
  std::string name_;
};

mu::data to_mustache(const Json& j, const std::string& where) {
  switch (j.type()) {
    case Json::value_t::object: {
      mu::data d{mu::data::type::object};
      for (auto it = j.begin(); it != j.end(); ++it) d.set(it.key(), to_mustache(it.value(), where + "." + it.key()));
      return d;
    }
    case Json::value_t::array: {
      mu::data d{mu::data::type::list};
      for (const Json& e : j) d.push_back(to_mustache(e, where + "[]"));
      return d;
    }
    case Json::value_t::string: return mu::data{j.get<std::string>()};
    case Json::value_t::boolean: return mu::data{j.get<bool>()};
    default: throw TemplateError("template data " + where + ": only objects, lists, strings and booleans are allowed");
  }
}

}  // namespace

std::string render_strict(const std::string& template_text, const std::string& template_name, const Json& data) {
  if (!data.is_object()) throw TemplateError(template_name + ": the data must be an object");
  Checker checker(template_text, template_name);
  const std::vector<Node> tree = checker.tree(checker.collect_tags());
  std::vector<const Json*> ctx{&data};
  checker.check(tree, ctx);

  mu::mustache tmpl{template_text};
  if (!tmpl.is_valid()) throw TemplateError(template_name + ": " + tmpl.error_message());
  tmpl.set_custom_escape([](const std::string& s) { return s; });
  std::string out = tmpl.render(to_mustache(data, "data"));
  if (!tmpl.is_valid()) throw TemplateError(template_name + ": " + tmpl.error_message());
  return out;
}

}  // namespace rotorforge::codegen
