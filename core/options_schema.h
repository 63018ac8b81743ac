// One description per options struct (issue 12): every options struct lists
// its fields once, in a member template
//
//   template <class V> void visit(V& v) {
//     v("t_main", t_main, {"px", Range::above(0), "main-stroke candidates are longer"});
//     v("fading", fading, {"", {}, "ink fading (Sec. 5.5)"});    // a nested options struct
//     v.choice("mode", mode, {"auto", "on", "off"}, {"", {}, "when it runs"});
//     v.group("smooth", [&](auto& g) { g("tensor", tensor_smoothing, {...}); });  // a sub-object
//     v.rule(max_period >= base_period, "max_period", "must be >= base_period");
//   }
//
// (a struct may add `void after_read()`, run after reading, e.g. to normalise).
//
// and everything else comes from that one list: writing it as JSON
// (options_to_json), reading JSON with errors that name the key, its line and
// the problem (options_from_json: unknown keys, wrong types, values out of
// range, unknown choices, broken rules), checking values set in code
// (validate_options) and the documentation table (options_table), which a
// test compares with docs/project.md.
#pragma once

#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/json_lines.h"

namespace inkflow {

/// The allowed values of a numeric option (always finite).
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  ///< min itself is not allowed
  bool max_open = false;  ///< max itself is not allowed

  static Range any() { return {}; }
  static Range at_least(double v) { return {v, std::numeric_limits<double>::infinity()}; }
  static Range above(double v) { return {v, std::numeric_limits<double>::infinity(), true, false}; }
  static Range between(double lo, double hi) { return {lo, hi}; }
  /// [lo, hi)
  static Range from_below(double lo, double hi) { return {lo, hi, false, true}; }
  /// (lo, hi]
  static Range above_to(double lo, double hi) { return {lo, hi, true, false}; }

  bool contains(double v) const;
  /// "any", ">= 0", "> 0", "[0, 1]", "(0, 1]", "[0, 1)", "<= 4".
  std::string text() const;
  /// The problem of a value outside: "must lie in [0, 1]", "must be > 0" (finite).
  std::string must() const;
};

/// What a field means: its unit ("px", "frames", "deg", "" for a ratio or a
/// count), its allowed values and one line of documentation.
struct OptionInfo {
  std::string unit;
  Range range;
  std::string doc;
};

/// One row of an options table: the key's dotted path, its JSON type, its
/// default (as JSON text), unit, allowed values and documentation.
struct OptionRow {
  std::string key, type, default_value, unit, allowed, doc;
};

/// Where options come from, for messages: a parsed document and the JSON
/// pointer of the options object in it ("file: line N: /field/grid: ..."),
/// or a plain name ("strokes.json: params", "--grid") and dotted keys.
class OptionsSource {
 public:
  OptionsSource(std::string name) : name_(std::move(name)) {}  // NOLINT: implicit from a name
  OptionsSource(const char* name) : name_(name) {}             // NOLINT
  OptionsSource(const JsonDocument& doc, std::string pointer)
      : doc_(&doc), pointer_(std::move(pointer)) {}
  /// The input naming the key at path (keys from the options object down).
  std::string where(const std::vector<std::string>& path) const;

 private:
  std::string name_;
  const JsonDocument* doc_ = nullptr;
  std::string pointer_;
};

namespace options_detail {

/// Any visitor type: a nested options struct is one with a visit member template.
struct AnyVisitor {
  template <class M>
  void operator()(const char*, M&, const OptionInfo& = {}) {}
};
template <class T>
struct IsVisitable {
  static constexpr bool value = requires(T & t, AnyVisitor& v) { t.visit(v); };
};

std::string json_type_name(const nlohmann::json& v);
std::string dotted(const std::vector<std::string>& path);

/// Concatenation by append (GCC 12 warns falsely on chains of operator+ here).
template <class... Parts>
std::string cat(const Parts&... parts) {
  std::string out;
  (out.append(parts), ...);
  return out;
}

/// Writes every field as JSON.
class Writer {
 public:
  nlohmann::json out = nlohmann::json::object();
  template <class M>
  void operator()(const char* key, M& member, const OptionInfo& = {}) {
    if constexpr (IsVisitable<M>::value) {
      Writer w;
      member.visit(w);
      out[key] = std::move(w.out);
    } else {
      out[key] = member;
    }
  }
  template <class M>
  void choice(const char* key, M& member, const std::vector<std::pair<std::string, M>>& names,
              const OptionInfo& = {}) {
    for (const auto& [n, v] : names)
      if (v == member) out[key] = n;
  }
  void choice(const char* key, std::string& member, const std::vector<std::string>&,
              const OptionInfo& = {}) {
    out[key] = member;
  }
  template <class M>
  void pair(const char* key, M& a, M& b, const OptionInfo& = {}) {
    out[key] = nlohmann::json::array({a, b});
  }
  template <class F>
  void group(const char* key, F&& fields, const OptionInfo& = {}) {
    Writer w;
    fields(w);
    out[key] = std::move(w.out);
  }
  void rule(bool, const char*, const char*) {}
};

/// Reads fields present in a JSON object, checking type, range and choices;
/// then unknown keys and the rules. Throws InputError at source.where(key).
class Reader {
 public:
  Reader(const nlohmann::json& j, const OptionsSource& source, std::vector<std::string> path)
      : j_(j), source_(source), path_(std::move(path)) {}

  template <class M>
  void operator()(const char* key, M& member, const OptionInfo& info = {}) {
    known_.insert(key);
    if (!j_.contains(key)) return;
    const nlohmann::json& v = j_.at(key);
    if constexpr (IsVisitable<M>::value) {
      if (!v.is_object()) fail(key, cat("expected an object, found ", json_type_name(v)));
      Reader r(v, source_, sub(key));
      member.visit(r);
      r.finish();
      if constexpr (requires { member.after_read(); }) member.after_read();
    } else {
      read_value(key, v, member, info);
    }
  }
  template <class M>
  void choice(const char* key, M& member, const std::vector<std::pair<std::string, M>>& names,
              const OptionInfo& = {}) {
    known_.insert(key);
    if (!j_.contains(key)) return;
    const std::string s = string_value(key);
    for (const auto& [n, val] : names)
      if (n == s) {
        member = val;
        return;
      }
    std::vector<std::string> all;
    for (const auto& nv : names) all.push_back(nv.first);
    fail(key, cat("must be one of ", list(all), ", found \"", s, "\""));
  }
  void choice(const char* key, std::string& member, const std::vector<std::string>& names,
              const OptionInfo& = {}) {
    known_.insert(key);
    if (!j_.contains(key)) return;
    const std::string s = string_value(key);
    for (const auto& n : names)
      if (n == s) {
        member = s;
        return;
      }
    fail(key, cat("must be one of ", list(names), ", found \"", s, "\""));
  }
  template <class M>
  void pair(const char* key, M& a, M& b, const OptionInfo& info = {}) {
    known_.insert(key);
    if (!j_.contains(key)) return;
    const nlohmann::json& v = j_.at(key);
    if (!v.is_array() || v.size() != 2)
      fail(key, cat("expected [a, b], found ", json_type_name(v)));
    read_value(key, v[0], a, info);
    read_value(key, v[1], b, info);
  }
  template <class F>
  void group(const char* key, F&& fields, const OptionInfo& = {}) {
    known_.insert(key);
    if (!j_.contains(key)) return;
    const nlohmann::json& v = j_.at(key);
    if (!v.is_object()) fail(key, cat("expected an object, found ", json_type_name(v)));
    Reader r(v, source_, sub(key));
    fields(r);
    r.finish();
  }
  void rule(bool ok, const char* key, const char* problem) {
    if (!ok) fail(key, problem);
  }
  /// Unknown keys of the object.
  void finish() const;

 private:
  std::vector<std::string> sub(const char* key) const {
    auto p = path_;
    p.push_back(key);
    return p;
  }
  [[noreturn]] void fail(const char* key, const std::string& problem) const {
    throw InputError(source_.where(sub(key)), problem);
  }
  std::string string_value(const char* key) const {
    const nlohmann::json& v = j_.at(key);
    if (!v.is_string()) fail(key, cat("expected a string, found ", json_type_name(v)));
    return v.get<std::string>();
  }
  static std::string list(const std::vector<std::string>& names);
  template <class M>
  void read_value(const char* key, const nlohmann::json& v, M& member, const OptionInfo& info) {
    if constexpr (std::is_same_v<M, bool>) {
      if (!v.is_boolean()) fail(key, cat("expected true or false, found ", json_type_name(v)));
      member = v.get<bool>();
    } else if constexpr (std::is_same_v<M, std::string>) {
      if (!v.is_string()) fail(key, cat("expected a string, found ", json_type_name(v)));
      member = v.get<std::string>();
    } else if constexpr (std::is_integral_v<M>) {
      if (!v.is_number_integer()) fail(key, cat("expected an integer, found ", json_type_name(v)));
      if constexpr (std::is_unsigned_v<M>) {
        if (v.is_number_unsigned() || v.get<std::int64_t>() >= 0) {
          member = v.get<M>();
        } else {
          fail(key, "must be >= 0");
        }
      } else {
        const double d = v.get<double>();
        if (d < static_cast<double>(std::numeric_limits<M>::min()) ||
            d > static_cast<double>(std::numeric_limits<M>::max()))
          fail(key, "is out of range");
        member = v.get<M>();
      }
      if (!info.range.contains(static_cast<double>(member))) fail(key, info.range.must());
    } else {
      static_assert(std::is_floating_point_v<M>, "options fields are numbers, bools or strings");
      if (!v.is_number()) fail(key, cat("expected a number, found ", json_type_name(v)));
      member = v.get<M>();
      if (!info.range.contains(member)) fail(key, info.range.must());
    }
  }

  const nlohmann::json& j_;
  const OptionsSource& source_;
  std::vector<std::string> path_;
  std::set<std::string> known_;
};

/// Checks values set in code: ranges, choices and rules.
class Validator {
 public:
  Validator(const OptionsSource& source, std::vector<std::string> path)
      : source_(source), path_(std::move(path)) {}
  template <class M>
  void operator()(const char* key, M& member, const OptionInfo& info = {}) {
    if constexpr (IsVisitable<M>::value) {
      auto p = path_;
      p.push_back(key);
      Validator v(source_, p);
      member.visit(v);
    } else if constexpr (std::is_arithmetic_v<M> && !std::is_same_v<M, bool>) {
      if (!info.range.contains(static_cast<double>(member))) fail(key, info.range.must());
    }
  }
  template <class M>
  void choice(const char*, M&, const std::vector<std::pair<std::string, M>>&,
              const OptionInfo& = {}) {}
  void choice(const char* key, std::string& member, const std::vector<std::string>& names,
              const OptionInfo& = {}) {
    for (const auto& n : names)
      if (n == member) return;
    fail(key, cat("must be one of the documented values, found \"", member, "\""));
  }
  template <class M>
  void pair(const char* key, M& a, M& b, const OptionInfo& info = {}) {
    (*this)(key, a, info);
    (*this)(key, b, info);
  }
  template <class F>
  void group(const char* key, F&& fields, const OptionInfo& = {}) {
    auto p = path_;
    p.push_back(key);
    Validator v(source_, p);
    fields(v);
  }
  void rule(bool ok, const char* key, const char* problem) {
    if (!ok) fail(key, problem);
  }

 private:
  [[noreturn]] void fail(const char* key, const std::string& problem) const {
    auto p = path_;
    p.push_back(key);
    throw InputError(source_.where(p), problem);
  }
  const OptionsSource& source_;
  std::vector<std::string> path_;
};

/// Collects the table rows.
class Documenter {
 public:
  explicit Documenter(std::string prefix) : prefix_(std::move(prefix)) {}
  std::vector<OptionRow> rows;
  template <class M>
  void operator()(const char* key, M& member, const OptionInfo& info = {}) {
    if constexpr (IsVisitable<M>::value) {
      Documenter d(cat(prefix_, key, "."));
      member.visit(d);
      rows.insert(rows.end(), d.rows.begin(), d.rows.end());
    } else {
      rows.push_back(row(key, type_of<M>(), nlohmann::json(member).dump(), info, allowed<M>(info)));
    }
  }
  template <class M>
  void choice(const char* key, M& member, const std::vector<std::pair<std::string, M>>& names,
              const OptionInfo& info = {}) {
    std::string def, all;
    for (const auto& [n, v] : names) {
      if (v == member) def = cat("\"", n, "\"");
      all.append(all.empty() ? "" : ", ").append(n);
    }
    rows.push_back(row(key, "string", def, info, all));
  }
  void choice(const char* key, std::string& member, const std::vector<std::string>& names,
              const OptionInfo& info = {}) {
    std::string all;
    for (const auto& n : names) all.append(all.empty() ? "" : ", ").append(n);
    rows.push_back(row(key, "string", cat("\"", member, "\""), info, all));
  }
  template <class M>
  void pair(const char* key, M& a, M& b, const OptionInfo& info = {}) {
    rows.push_back(row(key, cat("[", type_of<M>(), ", ", type_of<M>(), "]"),
                       nlohmann::json::array({a, b}).dump(), info, allowed<M>(info)));
  }
  template <class F>
  void group(const char* key, F&& fields, const OptionInfo& = {}) {
    Documenter d(cat(prefix_, key, "."));
    fields(d);
    rows.insert(rows.end(), d.rows.begin(), d.rows.end());
  }
  void rule(bool, const char* key, const char* problem) {
    // Rules document themselves on their key's row.
    for (auto& r : rows)
      if (r.key == cat(prefix_, key))
        r.allowed.append(r.allowed.empty() ? "" : "; ").append(problem);
  }

 private:
  template <class M>
  static std::string type_of() {
    if constexpr (std::is_same_v<M, bool>)
      return "bool";
    else if constexpr (std::is_same_v<M, std::string>)
      return "string";
    else if constexpr (std::is_integral_v<M>)
      return "integer";
    else
      return "number";
  }
  template <class M>
  static std::string allowed(const OptionInfo& info) {
    if constexpr (std::is_same_v<M, bool>)
      return "true, false";
    else if constexpr (std::is_same_v<M, std::string>)
      return "";
    else
      return info.range.text();
  }
  OptionRow row(const char* key, std::string type, std::string def, const OptionInfo& info,
                std::string allowed) const {
    return {cat(prefix_, key), std::move(type),    std::move(def),
            info.unit,         std::move(allowed), info.doc};
  }
  std::string prefix_;
};

/// Multiplies every length ("px") by s and every area ("px^2") by s^2.
class LengthScaler {
 public:
  explicit LengthScaler(double s) : s_(s) {}
  template <class M>
  void operator()(const char*, M& member, const OptionInfo& info = {}) {
    if constexpr (IsVisitable<M>::value) {
      member.visit(*this);
    } else if constexpr (std::is_arithmetic_v<M> && !std::is_same_v<M, bool>) {
      const double f = info.unit == "px" ? s_ : info.unit == "px^2" ? s_ * s_ : 1.0;
      if constexpr (std::is_integral_v<M>)
        member = static_cast<M>(std::llround(member * f));
      else
        member = static_cast<M>(member * f);
    }
  }
  template <class M>
  void choice(const char*, M&, const std::vector<std::pair<std::string, M>>&,
              const OptionInfo& = {}) {}
  void choice(const char*, std::string&, const std::vector<std::string>&, const OptionInfo& = {}) {}
  template <class M>
  void pair(const char* key, M& a, M& b, const OptionInfo& info = {}) {
    (*this)(key, a, info);
    (*this)(key, b, info);
  }
  template <class F>
  void group(const char*, F&& fields, const OptionInfo& = {}) {
    fields(*this);
  }
  void rule(bool, const char*, const char*) {}

 private:
  double s_;
};

}  // namespace options_detail

/// The options for a scan at s times the resolution they were written for:
/// every length ("px" fields, nested structs included) times s, every area
/// ("px^2") times s^2; the rest (ratios, degrees, counts) as they are.
/// Values that switch a test off (0, or < 0 for "never") stay so.
template <class T>
T scaled_lengths(T options, double s) {
  options_detail::LengthScaler v(s);
  options.visit(v);
  return options;
}

/// The options as JSON (every field, nested structs as objects).
template <class T>
nlohmann::json options_to_json(const T& options) {
  T copy = options;
  options_detail::Writer w;
  copy.visit(w);
  return w.out;
}

/// Options from JSON: keys present in j replace those of defaults. Unknown
/// keys, wrong types, values out of range, unknown choices and broken rules
/// throw InputError naming source, the key (and its line, with a document).
template <class T>
T options_from_json(const nlohmann::json& j, const OptionsSource& source, T defaults = {}) {
  if (!j.is_object())
    throw InputError(source.where({}),
                     "expected an object, found " + options_detail::json_type_name(j));
  options_detail::Reader r(j, source, {});
  defaults.visit(r);
  r.finish();
  if constexpr (requires(T & t) { t.after_read(); }) defaults.after_read();
  return defaults;
}

/// Checks options set in code (ranges, choices, rules); InputError naming
/// source and the key otherwise.
template <class T>
void validate_options(const T& options, const OptionsSource& source) {
  T copy = options;
  options_detail::Validator v(source, {});
  copy.visit(v);
}

/// The documentation table of an options struct: one row per field, keys
/// dotted from prefix (e.g. "field.").
template <class T>
std::vector<OptionRow> options_table(const std::string& prefix = "", T defaults = {}) {
  options_detail::Documenter d(prefix);
  defaults.visit(d);
  return d.rows;
}

/// The rows as a Markdown table (key, type, default, unit, allowed, meaning).
std::string markdown_table(const std::vector<OptionRow>& rows);

}  // namespace inkflow
