#include "core/icc_profile.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace inkflow {

namespace {

constexpr int kLut = 4096;  ///< samples of the tone and sRGB lookup tables

std::uint32_t be32(const std::vector<unsigned char>& b, std::size_t at) {
  return (std::uint32_t(b[at]) << 24) | (std::uint32_t(b[at + 1]) << 16) |
         (std::uint32_t(b[at + 2]) << 8) | std::uint32_t(b[at + 3]);
}
std::uint16_t be16(const std::vector<unsigned char>& b, std::size_t at) {
  return static_cast<std::uint16_t>((b[at] << 8) | b[at + 1]);
}
double s15f16(const std::vector<unsigned char>& b, std::size_t at) {
  return static_cast<std::int32_t>(be32(b, at)) / 65536.0;
}
std::string sig(const std::vector<unsigned char>& b, std::size_t at) {
  return std::string(reinterpret_cast<const char*>(b.data() + at), 4);
}

struct Tag {
  std::size_t offset = 0, size = 0;
};

bool read_curve(const std::vector<unsigned char>& b, const Tag& t, IccCurve& c) {
  if (t.size < 12 || t.offset + t.size > b.size()) return false;
  const std::string type = sig(b, t.offset);
  if (type == "curv") {
    const std::uint32_t n = be32(b, t.offset + 8);
    if (12 + 2ull * n > t.size) return false;
    if (n == 0) {
      c.kind = IccCurve::Kind::kIdentity;
    } else if (n == 1) {
      c.kind = IccCurve::Kind::kGamma;
      c.gamma = be16(b, t.offset + 12) / 256.0;
    } else {
      c.kind = IccCurve::Kind::kTable;
      c.table.resize(n);
      for (std::uint32_t k = 0; k < n; ++k) c.table[k] = be16(b, t.offset + 12 + 2 * k) / 65535.0;
    }
    return true;
  }
  if (type == "para") {
    const int f = be16(b, t.offset + 8);
    static const int kParams[5] = {1, 3, 4, 5, 7};
    if (f < 0 || f > 4 || t.size < 12 + 4u * kParams[f]) return false;
    c.kind = IccCurve::Kind::kParametric;
    c.function = f;
    for (int k = 0; k < kParams[f]; ++k) c.p[k] = s15f16(b, t.offset + 12 + 4 * k);
    return true;
  }
  return false;
}

bool read_xyz(const std::vector<unsigned char>& b, const Tag& t, std::array<double, 3>& xyz) {
  if (t.size < 20 || t.offset + 20 > b.size() || sig(b, t.offset) != "XYZ ") return false;
  for (int k = 0; k < 3; ++k) xyz[k] = s15f16(b, t.offset + 8 + 4 * k);
  return true;
}

std::string read_description(const std::vector<unsigned char>& b, const Tag& t) {
  if (t.size < 12 || t.offset + t.size > b.size()) return {};
  const std::string type = sig(b, t.offset);
  if (type == "desc") {  // ICC v2 textDescriptionType: ASCII count + text
    const std::uint32_t n = be32(b, t.offset + 8);
    if (12 + std::size_t(n) > t.size || n == 0) return {};
    return std::string(reinterpret_cast<const char*>(b.data() + t.offset + 12), n - 1);
  }
  if (type == "mluc" && t.size >= 28) {  // v4: the first record, UTF-16BE (ASCII kept)
    const std::uint32_t len = be32(b, t.offset + 20), off = be32(b, t.offset + 24);
    std::string s;
    for (std::uint32_t k = 0; k + 1 < len && off + k + 1 < t.size; k += 2) {
      const unsigned c = be16(b, t.offset + off + k);
      if (c < 128) s.push_back(static_cast<char>(c));
    }
    return s;
  }
  return {};
}

double srgb_encode(double l) {
  l = std::clamp(l, 0.0, 1.0);
  return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1 / 2.4) - 0.055;
}

}  // namespace

double IccCurve::linear(double v) const {
  v = std::clamp(v, 0.0, 1.0);
  switch (kind) {
    case Kind::kIdentity:
      return v;
    case Kind::kGamma:
      return std::pow(v, gamma);
    case Kind::kTable: {
      if (table.size() < 2) return v;
      const double x = v * (table.size() - 1);
      const std::size_t i = std::min(table.size() - 2, static_cast<std::size_t>(x));
      const double t = x - i;
      return table[i] * (1 - t) + table[i + 1] * t;
    }
    case Kind::kParametric: {
      const double g = p[0], a = p[1], bb = p[2], c = p[3], d = p[4], e = p[5], f = p[6];
      auto pw = [&](double x) { return x > 0 ? std::pow(x, g) : 0.0; };
      switch (function) {
        case 0:
          return pw(v);
        case 1:
          return a != 0 && v >= -bb / a ? pw(a * v + bb) : 0.0;
        case 2:
          return a != 0 && v >= -bb / a ? pw(a * v + bb) + c : c;
        case 3:
          return v >= d ? pw(a * v + bb) : c * v;
        default:
          return v >= d ? pw(a * v + bb) + e : c * v + f;
      }
    }
  }
  return v;
}

std::optional<IccProfile> parse_icc_profile(const std::vector<unsigned char>& b, std::string* why) {
  auto fail = [&](const std::string& w) -> std::optional<IccProfile> {
    if (why) *why = w;
    return std::nullopt;
  };
  if (b.size() < 132 || sig(b, 36) != "acsp") return fail("not an ICC profile");
  if (be32(b, 0) > b.size()) return fail("truncated ICC profile");
  const std::string space = sig(b, 16), pcs = sig(b, 20);
  if (pcs != "XYZ ") return fail("its connection space is " + pcs + ", not XYZ");
  const std::uint32_t count = be32(b, 128);
  if (132 + 12ull * count > b.size()) return fail("truncated ICC tag table");
  auto find = [&](const char* name) -> std::optional<Tag> {
    for (std::uint32_t k = 0; k < count; ++k) {
      const std::size_t at = 132 + 12 * k;
      if (sig(b, at) == name) {
        Tag t{be32(b, at + 4), be32(b, at + 8)};
        if (t.offset + t.size > b.size()) return std::nullopt;
        return t;
      }
    }
    return std::nullopt;
  };
  IccProfile p;
  if (auto d = find("desc")) p.description = read_description(b, *d);
  if (space == "GRAY") {
    const auto k = find("kTRC");
    if (!k || !read_curve(b, *k, p.curves[0])) return fail("a grey profile without a tone curve");
    p.grey = true;
    return p;
  }
  if (space != "RGB ") return fail("its colour space is " + space + ", not RGB or grey");
  const char* xyz_tags[3] = {"rXYZ", "gXYZ", "bXYZ"};
  const char* trc_tags[3] = {"rTRC", "gTRC", "bTRC"};
  for (int c = 0; c < 3; ++c) {
    const auto x = find(xyz_tags[c]);
    const auto t = find(trc_tags[c]);
    if (!x || !t) return fail("a LUT-based profile (no matrix and tone curves)");
    std::array<double, 3> col{};
    if (!read_xyz(b, *x, col) || !read_curve(b, *t, p.curves[c]))
      return fail("malformed matrix or tone curve tags");
    for (int r = 0; r < 3; ++r) p.xyz_columns[r][c] = col[r];
  }
  return p;
}

IccToSrgb::IccToSrgb(const IccProfile& profile) : profile_(profile) {
  // D50 XYZ (the profile connection space) to linear sRGB, Bradford-adapted.
  static const double kXyzD50ToSrgb[3][3] = {{3.1338561, -1.6168667, -0.4906146},
                                             {-0.9787684, 1.9161415, 0.0334540},
                                             {0.0719453, -0.2289914, 1.4052427}};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      double s = 0;
      for (int k = 0; k < 3; ++k) s += kXyzD50ToSrgb[r][k] * profile.xyz_columns[k][c];
      m_[r][c] = s;
    }
  for (int c = 0; c < (profile.grey ? 1 : 3); ++c) {
    to_linear_[c].resize(kLut + 1);
    for (int k = 0; k <= kLut; ++k)
      to_linear_[c][k] = static_cast<float>(profile.curves[c].linear(k / double(kLut)));
  }
  to_srgb_.resize(kLut + 1);
  for (int k = 0; k <= kLut; ++k) to_srgb_[k] = static_cast<float>(srgb_encode(k / double(kLut)));
}

void IccToSrgb::convert(float* rgb, std::size_t n) const {
  auto lut = [](const std::vector<float>& t, float v) {
    const float x = std::clamp(v, 0.0f, 1.0f) * kLut;
    const int i = std::min(kLut - 1, static_cast<int>(x));
    const float f = x - i;
    return t[i] * (1 - f) + t[i + 1] * f;
  };
  for (std::size_t i = 0; i < n; ++i) {
    float* px = rgb + 3 * i;
    if (profile_.grey) {
      // A grey profile's tone curve gives luminance: encode it as sRGB grey.
      const float g = lut(to_srgb_, lut(to_linear_[0], px[0]));
      px[0] = px[1] = px[2] = g;
      continue;
    }
    const double l[3] = {lut(to_linear_[0], px[0]), lut(to_linear_[1], px[1]),
                         lut(to_linear_[2], px[2])};
    for (int r = 0; r < 3; ++r) {
      const double v = m_[r][0] * l[0] + m_[r][1] * l[1] + m_[r][2] * l[2];
      px[r] = lut(to_srgb_, static_cast<float>(v));
    }
  }
}

}  // namespace inkflow
