#include "app/cli_parsing.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "core/error.h"

namespace inkflow::app {

namespace {

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, ',')) parts.push_back(part);
  if (!text.empty() && text.back() == ',') parts.emplace_back();
  return parts;
}

std::optional<double> parse_double(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  while (end && *end == ' ') ++end;
  if (end == s.c_str() || *end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

std::optional<Rect> parse_rect(const std::string& text) {
  const auto parts = split_commas(text);
  if (parts.size() != 4) return std::nullopt;
  int v[4];
  for (int i = 0; i < 4; ++i) {
    const auto d = parse_double(parts[i]);
    if (!d || *d != std::floor(*d) || std::abs(*d) > 1e9) return std::nullopt;
    v[i] = static_cast<int>(*d);
  }
  return Rect{v[0], v[1], v[2], v[3]};
}

std::optional<Vec2> parse_vec2(const std::string& text) {
  const auto parts = split_commas(text);
  if (parts.size() != 2) return std::nullopt;
  const auto a = parse_double(parts[0]);
  const auto b = parse_double(parts[1]);
  if (!a || !b) return std::nullopt;
  return Vec2{*a, *b};
}

Vec2 parse_direction(const std::string& text) {
  const auto dir = parse_vec2(text);
  if (!dir || norm(*dir) == 0) throw InputError("--direction " + text, "expected a non-zero dx,dy");
  return normalized(*dir);
}

cv::Size parse_size(const std::string& text, const std::string& option) {
  int w = 0, h = 0;
  char x = 0;
  std::istringstream s(text);
  std::string rest;
  if (!(s >> w >> x >> h) || x != 'x' || (s >> rest) || w < 16 || h < 16 || w > 7680 || h > 4320)
    throw InputError(option + " " + text, "expected WxH between 16x16 and 7680x4320");
  return {w, h};
}

std::vector<Rect> parse_regions(const std::vector<std::string>& texts) {
  std::vector<Rect> out;
  for (const auto& t : texts) {
    const auto rect = parse_rect(t);
    if (!rect) throw InputError("--region " + t, "expected x,y,w,h as four integers");
    out.push_back(*rect);
  }
  return out;
}

PlaceArg parse_place(const std::string& text) {
  const auto parts = split_commas(text);
  const char* expect = "expected x,y[,scale[,angle]] (pixels, a scale > 0, degrees)";
  if (parts.size() < 2 || parts.size() > 4) throw InputError("--place " + text, expect);
  std::vector<double> v;
  for (const auto& p : parts) {
    const auto d = parse_double(p);
    if (!d) throw InputError("--place " + text, expect);
    v.push_back(*d);
  }
  PlaceArg a;
  a.at = {v[0], v[1]};
  if (v.size() > 2) a.scale = v[2];
  if (v.size() > 3) a.angle_deg = v[3];
  if (!(a.scale > 0)) throw InputError("--place " + text, "the scale must be > 0");
  return a;
}

std::vector<int> parse_ids(const std::vector<std::string>& texts, const std::string& option) {
  std::vector<int> out;
  for (const auto& t : texts)
    for (const auto& p : split_commas(t)) {
      std::size_t used = 0;
      int id = -1;
      try {
        id = std::stoi(p, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != p.size() || id < 0)
        throw InputError(option + " " + t, "expected group ids: non-negative integers like 0,3,7");
      out.push_back(id);
    }
  return out;
}

}  // namespace inkflow::app
