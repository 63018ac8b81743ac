#include "core/options_schema.h"

#include <sstream>

namespace inkflow {

namespace {
std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (min_open ? !(v > min) : !(v >= min)) return false;
  if (max_open ? !(v < max) : !(v <= max)) return false;
  return true;
}

std::string Range::text() const {
  const bool lo = std::isfinite(min), hi = std::isfinite(max);
  std::string out;
  if (!lo && !hi) {
    out = "any";
  } else if (!hi) {
    out.append(min_open ? "> " : ">= ").append(number(min));
  } else if (!lo) {
    out.append(max_open ? "< " : "<= ").append(number(max));
  } else {
    out.append(min_open ? "(" : "[").append(number(min)).append(", ").append(number(max));
    out.append(max_open ? ")" : "]");
  }
  return out;
}

std::string Range::must() const {
  if (!std::isfinite(min) && !std::isfinite(max)) return "must be a finite number";
  if (std::isfinite(min) && std::isfinite(max)) return "must lie in " + text();
  return "must be " + text();
}

std::string OptionsSource::where(const std::vector<std::string>& path) const {
  if (doc_) {
    std::string p = pointer_;
    for (const auto& k : path) p += "/" + k;
    return doc_->where(p);
  }
  return path.empty() ? name_ : name_ + ": " + options_detail::dotted(path);
}

namespace options_detail {

std::string json_type_name(const nlohmann::json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number_integer()) return "an integer";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  return "an object";
}

std::string dotted(const std::vector<std::string>& path) {
  std::string out;
  for (const auto& k : path) out += (out.empty() ? "" : ".") + k;
  return out;
}

std::string Reader::list(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k)
    out += (k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + names[k];
  return out;
}

void Reader::finish() const {
  for (auto it = j_.begin(); it != j_.end(); ++it)
    if (!known_.count(it.key())) {
      std::string all;
      for (const auto& k : known_) all += (all.empty() ? "" : ", ") + k;
      throw InputError(source_.where(sub(it.key().c_str())),
                       "unknown key (known here: " + all + ")");
    }
}

}  // namespace options_detail

std::string markdown_table(const std::vector<OptionRow>& rows) {
  auto cell = [](std::string s) {
    std::string out;
    for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
  };
  std::string out =
      "| key | type | default | unit | allowed | meaning |\n|---|---|---|---|---|---|\n";
  for (const auto& r : rows)
    out += "| `" + r.key + "` | " + r.type + " | `" + cell(r.default_value) + "` | " +
           cell(r.unit) + " | " + cell(r.allowed) + " | " + cell(r.doc) + " |\n";
  return out;
}

}  // namespace inkflow
