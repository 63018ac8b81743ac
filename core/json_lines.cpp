#include "core/json_lines.h"

#include <cctype>

#include "core/error.h"
#include "core/json_io.h"

#include <fstream>
#include <sstream>

namespace inkflow {

namespace {

/// A scanner over valid JSON that records the line of every value.
struct Scanner {
  const std::string& t;
  std::size_t i = 0;
  int line = 1;
  std::map<std::string, int>& out;

  void ws() {
    while (i < t.size() && std::isspace(static_cast<unsigned char>(t[i]))) {
      if (t[i] == '\n') ++line;
      ++i;
    }
  }
  std::string string() {
    std::string s;
    ++i;  // opening quote
    while (i < t.size() && t[i] != '"') {
      if (t[i] == '\\' && i + 1 < t.size()) {
        s += t[i];
        ++i;
      }
      if (t[i] == '\n') ++line;
      s += t[i++];
    }
    ++i;  // closing quote
    return s;
  }
  static std::string escape(const std::string& key) {
    std::string e;
    for (char c : key) {
      if (c == '~')
        e += "~0";
      else if (c == '/')
        e += "~1";
      else
        e += c;
    }
    return e;
  }
  void value(const std::string& ptr) {
    ws();
    if (i >= t.size()) return;
    out.emplace(ptr, line);
    const char c = t[i];
    if (c == '{') {
      ++i;
      ws();
      if (i < t.size() && t[i] == '}') {
        ++i;
        return;
      }
      while (i < t.size()) {
        ws();
        const std::string key = string();
        ws();
        ++i;  // ':'
        value(ptr + "/" + escape(key));
        ws();
        if (i < t.size() && t[i] == ',') {
          ++i;
          continue;
        }
        ++i;  // '}'
        return;
      }
    } else if (c == '[') {
      ++i;
      ws();
      if (i < t.size() && t[i] == ']') {
        ++i;
        return;
      }
      for (int k = 0; i < t.size(); ++k) {
        value(ptr + "/" + std::to_string(k));
        ws();
        if (i < t.size() && t[i] == ',') {
          ++i;
          continue;
        }
        ++i;  // ']'
        return;
      }
    } else if (c == '"') {
      string();
    } else {
      while (i < t.size() && t[i] != ',' && t[i] != '}' && t[i] != ']' &&
             !std::isspace(static_cast<unsigned char>(t[i])))
        ++i;
    }
  }
};

const char* kind_phrase(const nlohmann::json& v) {
  if (v.is_number()) return "a number";
  if (v.is_boolean()) return "true or false";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  if (v.is_object()) return "an object";
  return "null";
}

bool same_kind(const nlohmann::json& a, const nlohmann::json& b) {
  if (a.is_number() && b.is_number()) return true;
  return a.type() == b.type();
}

}  // namespace

std::map<std::string, int> json_value_lines(const std::string& text) {
  std::map<std::string, int> out;
  Scanner s{text, 0, 1, out};
  s.value("");
  return out;
}

int JsonDocument::line_of(const std::string& pointer) const {
  std::string p = pointer;
  for (;;) {
    const auto it = lines.find(p);
    if (it != lines.end()) return it->second;
    const auto slash = p.rfind('/');
    if (slash == std::string::npos || p.empty()) return 1;
    p = p.substr(0, slash);
  }
}

std::string JsonDocument::where(const std::string& pointer) const {
  std::string key = pointer.empty() ? "(top level)" : pointer.substr(1);
  return path + ": line " + std::to_string(line_of(pointer)) + ": " + key;
}

JsonDocument read_json_document(const std::string& path) {
  JsonDocument d;
  d.path = path;
  d.value = read_json_file(path);  // errors with line and column
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  d.lines = json_value_lines(ss.str());
  return d;
}

void check_against_schema(const JsonDocument& doc, const std::string& pointer,
                          const nlohmann::json& value, const nlohmann::json& schema) {
  if (schema.is_null()) return;  // unchecked here
  if (!same_kind(value, schema))
    throw InputError(doc.where(pointer), std::string("expected ") + kind_phrase(schema) +
                                             ", found " + kind_phrase(value));
  if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it) {
      const std::string p = pointer + "/" + it.key();
      if (!schema.contains(it.key())) {
        std::string known;
        for (auto s = schema.begin(); s != schema.end(); ++s)
          known += (known.empty() ? "" : ", ") + s.key();
        throw InputError(doc.where(p), "unknown key (known here: " + known + ")");
      }
      check_against_schema(doc, p, it.value(), schema.at(it.key()));
    }
  } else if (value.is_array() && !schema.empty()) {
    for (std::size_t k = 0; k < value.size(); ++k)
      check_against_schema(doc, pointer + "/" + std::to_string(k), value[k], schema[0]);
  }
}

}  // namespace inkflow
