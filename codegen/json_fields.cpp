#include "codegen/json_fields.hpp"

#include <algorithm>
#include <cmath>

#include "design/common/errors.hpp"

namespace rotorforge::codegen {

namespace {

const char* type_of(const Json& v) {
  switch (v.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::object: return "an object";
    case Json::value_t::array: return "a list";
    case Json::value_t::string: return "a string";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "a number";
    default: return "something else";
  }
}

}  // namespace

Json JsonFields::parse(const std::string& text) const {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    const std::size_t end = std::min<std::size_t>(e.byte, text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(end), '\n'));
    throw InputError(file_, line, "(syntax)", std::string("malformed JSON: ") + e.what());
  } catch (const Json::exception& e) {  // a number beyond double, and the like
    throw InputError(file_, 0, "(syntax)", std::string("malformed JSON: ") + e.what());
  }
}

void JsonFields::fail(const std::string& field, const std::string& what) const {
  throw InputError(file_, 0, field, what);
}

std::string JsonFields::child(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string JsonFields::element(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

const Json& JsonFields::field(const Json& obj, const std::string& key, const std::string& path) const {
  const std::string name = child(path, key);
  if (!obj.is_object()) fail(path.empty() ? "(document)" : path, std::string("expected an object, got ") + type_of(obj));
  const auto it = obj.find(key);
  if (it == obj.end()) fail(name, "missing field");
  return *it;
}

const Json& JsonFields::object(const Json& obj, const std::string& key, const std::string& path) const {
  const Json& v = field(obj, key, path);
  if (!v.is_object()) fail(child(path, key), std::string("expected an object, got ") + type_of(v));
  return v;
}

double JsonFields::number_value(const Json& v, const std::string& name) const {
  if (!v.is_number()) fail(name, std::string("expected a number, got ") + type_of(v));
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(name, "expected a finite number");
  return x;
}

double JsonFields::number(const Json& obj, const std::string& key, const std::string& path) const {
  return number_value(field(obj, key, path), child(path, key));
}

std::int64_t JsonFields::integer(const Json& obj, const std::string& key, const std::string& path) const {
  const Json& v = field(obj, key, path);
  if (!v.is_number_integer()) fail(child(path, key), std::string("expected a whole number, got ") + type_of(v));
  return v.get<std::int64_t>();
}

std::string JsonFields::string(const Json& obj, const std::string& key, const std::string& path) const {
  const Json& v = field(obj, key, path);
  if (!v.is_string()) fail(child(path, key), std::string("expected a string, got ") + type_of(v));
  return v.get<std::string>();
}

bool JsonFields::boolean(const Json& obj, const std::string& key, const std::string& path) const {
  const Json& v = field(obj, key, path);
  if (!v.is_boolean()) fail(child(path, key), std::string("expected true or false, got ") + type_of(v));
  return v.get<bool>();
}

std::vector<double> JsonFields::numbers(const Json& obj, const std::string& key, const std::string& path,
                                        std::size_t size) const {
  const std::string name = child(path, key);
  const Json& v = field(obj, key, path);
  if (!v.is_array()) fail(name, std::string("expected a list of numbers, got ") + type_of(v));
  if (size > 0 && v.size() != size)
    fail(name, "expected " + std::to_string(size) + " numbers, got " + std::to_string(v.size()));
  if (v.empty()) fail(name, "expected at least one number");
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(number_value(v[i], element(name, i)));
  return out;
}

void JsonFields::only(const Json& obj, std::initializer_list<const char*> allowed, const std::string& path) const {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    const bool known = std::any_of(allowed.begin(), allowed.end(), [&](const char* k) { return it.key() == k; });
    if (!known) fail(child(path, it.key()), "unknown field");
  }
}

}  // namespace rotorforge::codegen
