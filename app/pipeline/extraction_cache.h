// Stroke extraction kept in the stage cache (core/stage_cache.h): `init`
// extracts the painting (once per scale it tries) and `animate`, `shot`,
// `scene` and the rest extract the same painting, regions and options
// again; with the cache on, the second and later runs read the strokes back.
#pragma once

#include <opencv2/core.hpp>

#include "core/progress.h"
#include "core/regions.h"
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

/// A hash of the sources stroke extraction is built from (core/ and
/// stroke_extraction/), the build type and the compiler: written at build
/// time (cmake/source_hash.cmake) so an edited program makes new cache keys.
const char* extraction_source_hash();

}  // namespace inkflow::pipeline
