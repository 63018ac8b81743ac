// Development tool: scores strokes.json against a synth truth JSON.
//   extraction_score TRUTH.json STROKES.json
#include <cstdio>

#include "core/error.h"
#include "core/json_io.h"
#include "core/stroke_io.h"
#include "tests/stroke_extraction/extraction_scoring.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: extraction_score TRUTH.json STROKES.json\n");
    return 2;
  }
  try {
    const auto truth = inkflow::read_synth_truth(inkflow::read_json_file(argv[1]), argv[1]);
    const auto set = inkflow::read_strokes_file(argv[2]);
    const auto s = inkflow::testing::score_extraction(truth.strokes, set.strokes);
    std::printf(
        "true %d extracted %d recovered %d correct %d  P %.3f R %.3f F1 %.3f  centreline %.3f px  "
        "width %.3f px (bias %+.3f)\n",
        s.true_strokes, s.extracted, s.recovered, s.correct, s.precision, s.recall, s.f1,
        s.centreline_error, s.width_error, s.width_bias);
  } catch (const inkflow::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
