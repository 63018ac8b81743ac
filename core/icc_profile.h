// Embedded ICC colour profiles of scans (ICC.1:2010): the matrix/TRC kind
// (RGB primaries as D50 XYZ columns and one tone curve per channel; Adobe
// RGB, ProPhoto, Display P3, eciRGB, camera and scanner profiles), and grey
// profiles with one tone curve, converted to sRGB.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace inkflow {

/// One channel's tone curve: encoded value in [0, 1] to linear light.
struct IccCurve {
  enum class Kind { kIdentity, kGamma, kTable, kParametric };
  Kind kind = Kind::kIdentity;
  double gamma = 1;           ///< kGamma
  std::vector<double> table;  ///< kTable: samples over [0, 1], in [0, 1]
  int function = 0;           ///< kParametric: ICC function type 0..4
  std::array<double, 7> p{};  ///< its parameters g, a, b, c, d, e, f
  /// Linear light of the encoded value v in [0, 1].
  double linear(double v) const;
};

/// A profile inkflow converts: RGB matrix/TRC, or grey TRC.
struct IccProfile {
  bool grey = false;
  /// The primaries' D50 XYZ (columns red, green, blue): rXYZ, gXYZ, bXYZ.
  std::array<std::array<double, 3>, 3> xyz_columns{};
  std::array<IccCurve, 3> curves;  ///< red, green, blue (grey: [0])
  std::string description;         ///< 'desc' text when present
};

/// Parses an ICC profile's bytes. Returns std::nullopt when the profile is
/// not one inkflow converts (LUT-based A2B profiles, CMYK, Lab data) or
/// malformed; the reason goes to *why when given.
std::optional<IccProfile> parse_icc_profile(const std::vector<unsigned char>& bytes,
                                            std::string* why = nullptr);

/// Converts pixels in place from the profile's space to sRGB (IEC 61966-2-1):
/// tone curves to linear light, the primaries' matrix to D50 XYZ, Bradford
/// D50 -> D65 to linear sRGB, clipped to [0, 1], the sRGB curve.
/// rgb: n interleaved triples in [0, 1] (R, G, B order); grey profiles
/// convert the first value of each triple and copy it to the others.
class IccToSrgb {
 public:
  explicit IccToSrgb(const IccProfile& profile);
  void convert(float* rgb, std::size_t n) const;

 private:
  IccProfile profile_;
  std::array<std::array<double, 3>, 3> m_{};  ///< profile RGB (linear) -> linear sRGB
  std::array<std::vector<float>, 3> to_linear_;
  std::vector<float> to_srgb_;
};

}  // namespace inkflow
