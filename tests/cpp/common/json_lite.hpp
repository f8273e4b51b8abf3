#pragma once
// A minimal JSON reader for test data (numbers, strings, bools, null, arrays, objects).
// Test-only code: it allocates freely and throws std::runtime_error on malformed input.
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace pardyn_test {

struct Json {
  enum class Type { Null, Bool, Number, String, Array, Object } type = Type::Null;
  double number = 0;
  bool boolean = false;
  std::string string;
  std::vector<Json> array;
  std::map<std::string, Json> object;

  const Json& operator[](const std::string& key) const {
    auto it = object.find(key);
    if (it == object.end()) throw std::runtime_error("missing key " + key);
    return it->second;
  }
  const Json& operator[](std::size_t i) const { return array.at(i); }
  std::size_t size() const { return type == Type::Array ? array.size() : object.size(); }
  bool has(const std::string& key) const { return object.count(key) != 0; }

  static Json parse_file(const std::string& path) {
    std::ifstream f(path);
    if (!f) throw std::runtime_error("cannot open " + path);
    std::stringstream ss;
    ss << f.rdbuf();
    const std::string text = ss.str();
    std::size_t pos = 0;
    return parse_value(text, pos);
  }

 private:
  static void skip(const std::string& s, std::size_t& i) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\n' || s[i] == '\r' || s[i] == '\t')) ++i;
  }
  static Json parse_value(const std::string& s, std::size_t& i) {
    skip(s, i);
    if (i >= s.size()) throw std::runtime_error("unexpected end of JSON");
    Json j;
    const char c = s[i];
    if (c == '{') {
      j.type = Type::Object;
      ++i;
      skip(s, i);
      if (s[i] == '}') { ++i; return j; }
      for (;;) {
        skip(s, i);
        Json key = parse_value(s, i);
        skip(s, i);
        if (s[i++] != ':') throw std::runtime_error("expected ':'");
        j.object[key.string] = parse_value(s, i);
        skip(s, i);
        if (s[i] == ',') { ++i; continue; }
        if (s[i++] != '}') throw std::runtime_error("expected '}'");
        return j;
      }
    }
    if (c == '[') {
      j.type = Type::Array;
      ++i;
      skip(s, i);
      if (s[i] == ']') { ++i; return j; }
      for (;;) {
        j.array.push_back(parse_value(s, i));
        skip(s, i);
        if (s[i] == ',') { ++i; continue; }
        if (s[i++] != ']') throw std::runtime_error("expected ']'");
        return j;
      }
    }
    if (c == '"') {
      j.type = Type::String;
      ++i;
      while (s[i] != '"') {
        if (s[i] == '\\') ++i;
        j.string += s[i++];
      }
      ++i;
      return j;
    }
    if (s.compare(i, 4, "true") == 0) { j.type = Type::Bool; j.boolean = true; i += 4; return j; }
    if (s.compare(i, 5, "false") == 0) { j.type = Type::Bool; i += 5; return j; }
    if (s.compare(i, 4, "null") == 0) { i += 4; return j; }
    char* end = nullptr;
    j.type = Type::Number;
    j.number = std::strtod(s.c_str() + i, &end);
    if (end == s.c_str() + i) throw std::runtime_error("bad JSON number");
    i = static_cast<std::size_t>(end - s.c_str());
    return j;
  }
};

}  // namespace pardyn_test
