// Stroke extraction kept in the stage cache (core/stage_cache.h): `init`
// extracts the painting (once per scale it tries) and `animate`, `shot`,
// `scene` and the rest extract the same painting, regions and options
// again; with the cache on, the second and later runs read the strokes back.
// The water strokes told apart from them (strokes_and_water) are kept the
// same way, in an entry of their own (PackedWater).
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>

#include "core/progress.h"
#include "core/regions.h"
#include "core/stage_cache.h"
#include "stroke_extraction/extract_strokes.h"

namespace inkflow::pipeline {

/// extract_strokes(painting, regions, options, progress), read from the
/// process's stage cache when an entry for the same inputs is there, and
/// stored there otherwise. The key hashes the painting's pixels, the regions,
/// the options (ExtractOptions::to_json) and extraction_source_hash() (the
/// sources the extraction is built from), so a changed painting, project or
/// program never reads an old entry. The result is the same as
/// extract_strokes's (strokes.json keeps every field at full precision).
/// With the cache off (tests and the library by default) this is
/// extract_strokes.
/// \param painting  in: CV_8UC3 BGR scan, pixels (origin top-left, y down).
/// \param regions   in: the flow regions in painting pixels.
/// \param options   in: the extraction options, as extract_strokes takes them.
/// \param progress  in/out: reports extraction's stages; on a hit one report
///                  ("strokes from the cache", 1).
StrokeSet cached_extract_strokes(const cv::Mat& painting, const FlowRegions& regions,
                                 const ExtractOptions& options, ProgressSink* progress);

/// The stage cache's key of a stage computed from extract_strokes(painting,
/// regions, options): stage (its name and version, "strokes-v1"), the
/// painting's pixels, the regions, the options (ExtractOptions::to_json) and
/// extraction_source_hash(). A stage that reads more adds it to the key.
CacheKey extraction_key(const std::string& stage, const cv::Mat& painting,
                        const FlowRegions& regions, const ExtractOptions& options);

/// A stroke set with its water identified (strokes_and_water), as one cache
/// entry: the strokes' every field, two painting-sized masks and facts.
struct PackedWater {
  StrokeSet strokes;
  cv::Mat water, ink;    ///< CV_8UC1 (empty allowed)
  nlohmann::json facts;  ///< whatever else the stage keeps (numbers, flags, lists)
};
/// w in native binary (StageCache::put's matrix; masks as the box round
/// their non-zero pixels).
cv::Mat pack_water(const PackedWater& w);
/// pack_water's entry back, to the bit; throws std::runtime_error on a short
/// or malformed one (a miss for the caller).
PackedWater unpack_water(const cv::Mat& m);

/// A hash of the sources the extraction and the water's identification are
/// built from (core/, stroke_extraction/ and the pipeline's
/// animation_pipeline.cpp and extraction_cache.cpp), the build type and the
/// compiler: written at build time (cmake/source_hash.cmake) so an edited
/// program makes new cache keys.
const char* extraction_source_hash();

}  // namespace inkflow::pipeline
