// Development tool: scores a field.exr (from inkflow field) against a synth
// truth JSON and its obstacle mask, with the uniform field as the baseline.
//   field_score TRUTH.json OBSTACLES.png FIELD.exr
#include <cstdio>

#include "core/error.h"
#include "core/field/field_io.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "tests/stroke_extraction/field_scoring.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: field_score TRUTH.json OBSTACLES.png FIELD.exr\n");
    return 2;
  }
  try {
    const auto truth = inkflow::read_synth_truth(inkflow::read_json_file(argv[1]), argv[1]);
    const cv::Mat mask = inkflow::read_image_gray(argv[2]);
    const auto field = inkflow::read_field_exr(argv[3]).field;
    const auto s = inkflow::score_field(field, truth.flow, mask);
    const auto u =
        inkflow::score_field(inkflow::uniform_field(field, truth.flow.direction), truth.flow, mask);
    std::printf(
        "water %.2f (uniform %.2f) deg, rocks %.2f (%.2f) deg, whirl %.2f (%.2f) deg, lee %.2f "
        "(%.2f) deg over %d cells\n",
        s.water_deg, u.water_deg, s.rocks_deg, u.rocks_deg, s.whirl_deg, u.whirl_deg, s.lee_deg,
        u.lee_deg, s.lee_cells);
  } catch (const inkflow::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
