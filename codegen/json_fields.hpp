// Strict typed access to a JSON document: every read names the field by its dotted path
// ("controller.gains.c[1]"), and a missing field, a wrong type, a non-finite number or an
// unknown key is an InputError naming the file and that field (ARCHITECTURE.md: errors name
// the file, line and field).
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rotorforge::codegen {

using Json = nlohmann::ordered_json;

class JsonFields {
 public:
  explicit JsonFields(std::string file) : file_(std::move(file)) {}

  // Parses text; a syntax error is an InputError with the line of the error.
  Json parse(const std::string& text) const;

  [[noreturn]] void fail(const std::string& field, const std::string& what) const;

  static std::string child(const std::string& path, const std::string& key);
  static std::string element(const std::string& path, std::size_t i);

  const Json& field(const Json& obj, const std::string& key, const std::string& path) const;
  const Json& object(const Json& obj, const std::string& key, const std::string& path) const;
  double number(const Json& obj, const std::string& key, const std::string& path) const;
  double number_value(const Json& v, const std::string& field) const;
  std::int64_t integer(const Json& obj, const std::string& key, const std::string& path) const;
  std::string string(const Json& obj, const std::string& key, const std::string& path) const;
  bool boolean(const Json& obj, const std::string& key, const std::string& path) const;
  // A list of `size` numbers (size 0: any length, at least one).
  std::vector<double> numbers(const Json& obj, const std::string& key, const std::string& path,
                              std::size_t size) const;
  // Rejects keys other than `allowed` (a misspelt key is an error, not silently ignored).
  void only(const Json& obj, std::initializer_list<const char*> allowed, const std::string& path) const;

  const std::string& file() const noexcept { return file_; }

 private:
  std::string file_;
};

}  // namespace rotorforge::codegen
