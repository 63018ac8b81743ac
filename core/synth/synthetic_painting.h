// A generator of synthetic Chinese ink paintings of water with ground truth
// (strokes, flow, obstacles), so extraction and field building can be scored.
// Strokes are traced along a known flow in the three styles of TVCG 2016
// Sec. 4.4: short single-wave Ping-po, long multi-wave Wan-jin, and arc-like
// Chiu-je around a whirl.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/options_schema.h"
#include "core/synth/synthetic_flow.h"

namespace inkflow {

enum class StrokeStyle { kPingPo, kWanJin, kChiuJe };
std::string to_string(StrokeStyle s);

/// Generator options. Defaults give a clean, sparse 640 x 480 painting.
struct SynthOptions {
  int width = 640;                ///< pixels
  int height = 480;               ///< pixels
  std::uint64_t seed = 1;         ///< every random choice comes from it
  int strokes = 36;               ///< target number of strokes
  bool dense = false;             ///< allow touching and crossing strokes
  int rocks = 2;                  ///< circular rocks in the stream (0..4)
  bool bank = true;               ///< a dark bank along the top or bottom edge
  bool whirl = true;              ///< a whirl (with Chiu-je strokes) behind a rock
  double max_stroke_width = 7.0;  ///< widest brush, pixels
  // Ageing / scan knobs (0 = off).
  double faded = 0.0;            ///< 0..1: ink density scaled by (1 - 0.55 * faded)
  int stains = 0;                ///< number of water stains
  double uneven_lighting = 0.0;  ///< 0..1: strength of the lighting gradient and vignette
  double bleeding = 0.0;         ///< Gaussian sigma (pixels) of ink bleeding into the paper
  int jpeg_quality = 0;          ///< 0 = no JPEG round trip, else 1..100
  double dry_brush = 0.35;       ///< fraction of strokes painted with a dry brush

  /// The "dense + aged" preset: crossing strokes, faded ink, stains, lighting, bleeding, JPEG 60.
  static SynthOptions dense_aged(std::uint64_t seed);
  nlohmann::json to_json() const { return options_to_json(*this); }

  /// The schema (core/options_schema.h): JSON keys, units, ranges, docs.
  template <class V>
  void visit(V& v) {
    v("width", width, {"px", Range::between(64, 8192), "painting width"});
    v("height", height, {"px", Range::between(64, 8192), "painting height"});
    v("seed", seed, {"", {}, "every random choice comes from it"});
    v("strokes", strokes, {"", Range::between(0, 5000), "target number of strokes"});
    v("dense", dense, {"", {}, "allow touching and crossing strokes"});
    v("rocks", rocks, {"", Range::between(0, 4), "circular rocks in the stream"});
    v("bank", bank, {"", {}, "a dark bank along the top or bottom edge"});
    v("whirl", whirl, {"", {}, "a whirl (with Chiu-je strokes) behind a rock"});
    v("max_stroke_width", max_stroke_width, {"px", Range::between(1.5, 30), "widest brush"});
    v("faded", faded, {"", Range::between(0, 1), "ink density scaled by (1 - 0.55 faded)"});
    v("stains", stains, {"", Range::between(0, 50), "number of water stains"});
    v("uneven_lighting", uneven_lighting,
      {"", Range::between(0, 1), "strength of the lighting gradient and vignette"});
    v("bleeding", bleeding,
      {"px", Range::between(0, 5), "Gaussian sigma of ink bleeding into the paper"});
    v("jpeg_quality", jpeg_quality,
      {"", Range::between(0, 100), "JPEG round trip quality (0 = none)"});
    v("dry_brush", dry_brush,
      {"", Range::between(0, 1), "fraction of strokes painted with a dry brush"});
  }
};

/// One true stroke.
struct SynthStroke {
  int id = 0;
  StrokeStyle style = StrokeStyle::kPingPo;
  Polyline centreline;           ///< about 1 px spacing, painting pixels
  std::vector<double> width;     ///< full brush width per centreline point, pixels
  double ink_density = 0.0;      ///< peak ink density (0 paper .. 1 black) before ageing
  double dry_brush_ratio = 0.0;  ///< fraction of the footprint left unpainted
};

/// A painted obstacle (rock or bank).
struct SynthObstacle {
  std::string kind;  ///< "rock" or "bank"
  Polyline outline;  ///< closed polygon, painting pixels
};

struct SynthTruth {
  SynthOptions options;
  SyntheticFlow flow;
  Rect flow_region;
  std::vector<SynthStroke> strokes;
  std::vector<SynthObstacle> obstacles;
  nlohmann::json to_json() const;
};

struct SynthPainting {
  cv::Mat image;          ///< CV_8UC3 BGR painting
  cv::Mat obstacle_mask;  ///< CV_8UC1, 255 inside rocks and banks
  SynthTruth truth;
};

/// Paints a synthetic ink painting of flowing water. Deterministic in options.seed.
/// Throws InputError for nonsense options (size < 64 px, negative counts, ...).
SynthPainting generate_synthetic_painting(const SynthOptions& options);

/// Reads the truth JSON written by SynthTruth::to_json (strokes, flow, region).
SynthTruth read_synth_truth(const nlohmann::json& j, const std::string& source);

}  // namespace inkflow
