#include "app/pipeline/edit_pipeline.h"

#include <filesystem>
#include <memory>

#include "app/pipeline/animation_pipeline.h"
#include "app/pipeline/input_checks.h"
#include "app/pipeline/transfer_pipeline.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "core/stroke_io.h"
#include "stroke_extraction/extract_strokes.h"
#include "stroke_extraction/water_strokes.h"

namespace inkflow::pipeline {

namespace fs = std::filesystem;

std::unique_ptr<EditSession> open_edit_session(const Project& p, const std::string& path,
                                               ProgressSink& progress) {
  EditInputs in;
  in.painting = read_image_bgr(p.resolve(p.painting));
  const cv::Mat painting = in.painting;
  validate_regions(FlowRegions{p.regions, p.polygons}, painting.cols, painting.rows,
                   path + ": regions", path + ": polygons");
  const ExtractOptions options = ExtractOptions().with_json(p.extraction, path);
  const std::string cached = p.strokes.empty() ? "" : p.resolve(p.strokes);
  // The project's own regions are extracted now (with progress); regions
  // drawn in the editor later, when they are drawn (the session outlives
  // progress).
  auto extract = [painting, options, cached](const FlowRegions& regions, ProgressSink* prog) {
    if (!cached.empty()) {
      StrokeSet s = read_strokes_file(cached);
      check_strokes_fit(s, painting, cached);
      return s;
    }
    FlowRegions r = regions;
    if (r.rects.empty() && r.polygons.empty()) r.rects = {{0, 0, painting.cols, painting.rows}};
    return extract_strokes(painting, r, options, prog);
  };
  const FlowRegions first{p.regions, p.polygons};
  auto first_strokes = std::make_shared<const StrokeSet>(extract(first, &progress));
  in.strokes = [extract, first, first_strokes](const FlowRegions& regions) {
    if (regions.rects == first.rects && regions.polygons == first.polygons) return *first_strokes;
    return extract(regions, nullptr);
  };
  const Vec2 direction = p.field.direction;
  const bool across = p.field.relation == StrokeRelation::kPerpendicular;
  // As strokes_and_water: a cached file's water flags stand (the water is
  // identified on a copy), extracted strokes take the identification's.
  const bool keep_flags = !cached.empty();
  in.identify = [painting, options, direction, across, keep_flags](
                    const StrokeSet& strokes, const cv::Mat& region, const cv::Mat& drawn) {
    IdentifiedWater out;
    out.strokes = strokes;
    StrokeSet copy = strokes;
    out.water = identify_water_strokes(painting, region, keep_flags ? copy : out.strokes, direction,
                                       across, options.effective().water, drawn)
                    .water;
    return out;
  };
  auto s = std::make_unique<EditSession>(std::move(in), p, path);
  return s;
}

std::shared_ptr<const AnimatedWater> editor_animation(const Project& p, const std::string& path,
                                                      int loop_frames, std::uint64_t seed,
                                                      double fps) {
  NullProgress np;
  std::shared_ptr<const AnimationScene> an = prepare_animation(p, path, loop_frames, seed, np, fps);
  auto w = std::make_shared<AnimatedWater>();
  WaterSource& src = w->source;
  src.painting = an->painting;
  src.background = an->background;
  src.obstacles = an->keep_out;
  src.ink_share = an->ink_share;
  const AnimationScene* scene = an.get();
  src.meshes = [scene](double frame) { return scene->meshes(frame); };
  if (an->texture) {
    const TextureFlow* tf = an->texture.get();
    src.texture = [tf](double frame, cv::Mat& bg) { tf->apply(frame, bg); };
    src.texture_box = tf->box();
  }
  w->owner = an;
  return w;
}

namespace {

std::vector<TransferPlace> as_places(const std::vector<TransferPlaceSpec>& places) {
  std::vector<TransferPlace> out;
  for (const auto& q : places) {
    TransferPlace t;
    t.at = q.at, t.scale = q.scale, t.angle_deg = q.angle_deg;
    char text[96];
    std::snprintf(text, sizeof(text), "%.2f,%.2f,%.4g,%.4g", q.at.x, q.at.y, q.scale, q.angle_deg);
    t.text = text;
    out.push_back(t);
  }
  return out;
}

}  // namespace

TransferEditInputs transfer_edit_inputs(const std::string& source_project,
                                        const std::string& target, const std::string& out,
                                        ProgressSink& progress) {
  TransferEditInputs in;
  in.target = read_image_bgr(target);  // a bad target is named before the source's work
  auto src = std::make_shared<const SourceTiles>(
      source_tiles(source_project, {}, GroupTransferOptions{}, progress));
  in.source = src->painting;
  in.tiles = src->tiles;
  const cv::Mat tgt = in.target;
  in.preview = [src, tgt](const std::vector<int>& groups,
                          const std::vector<TransferPlaceSpec>& places) {
    std::vector<GroupTile> tiles;
    for (int id : groups) tiles.push_back(src->tiles.at(static_cast<std::size_t>(id)));
    const auto placements = placements_for(tiles, as_places(places), tgt.size());
    return transfer_groups(src->painting, tiles, placements, tgt).composite;
  };
  in.write = [source_project, target, out](const std::vector<int>& groups,
                                           const std::vector<TransferPlaceSpec>& places) {
    TransferRequest rq;
    rq.from = source_project;
    rq.groups = groups;
    rq.to = target;
    rq.places = as_places(places);
    rq.out = out;
    NullProgress np;
    const TransferSummary sum = run_transfer(rq, np);
    return "wrote " + out + " (" + std::to_string(sum.strokes) + " strokes in " +
           std::to_string(sum.placements) + " placements) and " + sum.composite;
  };
  return in;
}

}  // namespace inkflow::pipeline
