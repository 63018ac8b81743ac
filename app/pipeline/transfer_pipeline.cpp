#include "app/pipeline/transfer_pipeline.h"

#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "app/pipeline/animation_pipeline.h"
#include "app/pipeline/input_checks.h"
#include "core/animation/background.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "core/polygon_mask.h"
#include "core/regions.h"
#include "core/stroke_io.h"

namespace inkflow::pipeline {

namespace fs = std::filesystem;

namespace {

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

/// The direction a group is turned by: the way its strokes run (their
/// chords, weighted by length and turned to agree with the field there),
/// so a lake's level ripples stay level where the target's flow is; across
/// the flow (perpendicular strokes) the field's mean direction along them.
Vec2 group_direction(const std::vector<SkeletalStroke>& strokes, const FlowGrid& field,
                     const Vec2& fallback, bool across) {
  Vec2 flow{0, 0};
  for (const auto& s : strokes)
    for (const Vec2& p : s.skeleton) {
      const Vec2 u = field.sample(p);
      if (norm(u) > 1e-9) flow = flow + normalized(u);
    }
  flow = norm(flow) > 1e-6 ? normalized(flow) : normalized(fallback);
  if (across) return flow;
  Vec2 run{0, 0};
  for (const auto& s : strokes) {
    if (s.skeleton.size() < 2) continue;
    Vec2 chord = s.skeleton.back() - s.skeleton.front();
    if (dot(chord, flow) < 0) chord = chord * -1.0;
    run = run + chord;  // longer strokes weigh more
  }
  return norm(run) > 1e-6 ? normalized(run) : flow;
}

/// path relative to the folder of file (for paths written inside it).
std::string relative_to_file(const std::string& path, const std::string& file) {
  const fs::path folder = fs::absolute(fs::path(file)).parent_path();
  return fs::relative(fs::absolute(fs::path(path)), folder).generic_string();
}

Polyline rect_polygon(const cv::Rect& r) {
  return {{double(r.x), double(r.y)},
          {double(r.x + r.width), double(r.y)},
          {double(r.x + r.width), double(r.y + r.height)},
          {double(r.x), double(r.y + r.height)}};
}

}  // namespace

SourceTiles source_tiles(const std::string& project_path, const std::vector<int>& ids,
                         const GroupTransferOptions& options, ProgressSink& progress) {
  SourceTiles out;
  out.project = read_project_file(project_path);
  const auto scene =
      prepare_animation(out.project, project_path, std::nullopt, std::nullopt, progress);
  out.painting = scene->painting;
  const auto& groups = scene->groups.groups;
  const auto& strokes = scene->strokes.strokes;
  std::vector<int> chosen = ids;
  if (chosen.empty())
    for (int k = 0; k < static_cast<int>(groups.size()); ++k) chosen.push_back(k);
  for (int id : chosen) {
    if (id < 0 || id >= static_cast<int>(groups.size()))
      throw InputError(
          "--groups",
          "no group " + std::to_string(id) + " in " + project_path +
              (groups.empty() ? std::string(": it has no stroke pattern groups")
                              : ": its groups are 0.." + std::to_string(groups.size() - 1) +
                                    " (see inkflow groups --project)"));
    std::vector<SkeletalStroke> members;
    for (int m : groups[id].members()) members.push_back(strokes[m]);
    const Vec2 dir = group_direction(members, scene->field.field, out.project.field.direction,
                                     out.project.field.relation == StrokeRelation::kPerpendicular);
    out.tiles.push_back(make_group_tile(id, members, out.painting.size(), dir, options));
  }
  const cv::Mat water = scene->water & scene->region;
  const double water_px = cv::countNonZero(water);
  const cv::Mat ink = stroke_mask(strokes, out.painting.size(), 0) & water;
  out.density = water_px > 0 ? cv::countNonZero(ink) / water_px : 0;
  return out;
}

std::vector<GroupPlacement> placements_for(const std::vector<GroupTile>& tiles,
                                           const std::vector<TransferPlace>& places,
                                           const cv::Size& target) {
  std::vector<GroupPlacement> placements;
  if (tiles.empty()) return placements;
  // The chosen groups move together about their common centre.
  Vec2 about{0, 0};
  double area = 0;
  for (const auto& t : tiles) about = about + t.omega_area * t.centre, area += t.omega_area;
  about = about * (1.0 / area);
  for (const auto& p : places) {
    Similarity s;
    s.about = about;
    s.to = p.at;
    s.scale = p.scale;
    s.angle_deg = p.angle_deg;
    for (std::size_t t = 0; t < tiles.size(); ++t) {
      if (!place_omega(tiles[t], s, target))
        throw InputError("--place " + p.text,
                         "puts group " + std::to_string(tiles[t].id) + " off the target (" +
                             std::to_string(target.width) + "x" + std::to_string(target.height) +
                             "): its footprint must lie inside with a pixel to spare");
      placements.push_back({static_cast<int>(t), s});
    }
  }
  return placements;
}

TransferSummary run_transfer(const TransferRequest& rq, ProgressSink& progress) {
  if (rq.groups.empty()) throw InputError("--groups", "name at least one group id");
  if (rq.places.empty() == rq.fill.empty())
    throw InputError(rq.fill.empty() ? "--place" : "--fill",
                     "give --place (one or more) or --fill, not both and not neither");
  for (const auto& p : rq.places)
    if (!(p.scale > 0) || !std::isfinite(p.scale) || !std::isfinite(p.angle_deg))
      throw InputError("--place " + p.text, "scale must be positive and the angle finite");
  validate_options(rq.options, "transfer options");
  validate_options(rq.fill_options, "fill options");
  // Outputs: the project, its strokes beside it, the composite.
  const fs::path out_path(rq.out);
  const std::string stem = (out_path.parent_path() / out_path.stem()).string();
  const std::string composite = rq.composite.empty() ? stem + "_painting.png" : rq.composite;
  const std::string strokes_file = stem + "_strokes.json";
  const std::vector<std::string> inputs{rq.from, rq.to, rq.fill};
  for (const auto& o : {rq.out, composite, strokes_file}) check_not_an_input(o, inputs);
  if (fs::path(composite).extension() == ".json")
    throw InputError(composite, "the composite is a picture: give a .png, .tif or .jpg");
  OutputSet outputs;
  const std::string tmp_project = outputs.add(rq.out);
  const std::string tmp_composite = outputs.add(composite);
  const std::string tmp_strokes = outputs.add(strokes_file);

  const cv::Mat target = read_image_bgr(rq.to);
  std::vector<Polyline> fill;
  if (!rq.fill.empty()) {
    fill = read_polygons_file(rq.fill);
    for (std::size_t k = 0; k < fill.size(); ++k) {
      const std::string name = rq.fill + (fill.size() > 1 ? " polygon " + std::to_string(k) : "");
      if (fill[k].size() < 3) throw InputError(name, "needs at least 3 points");
      if (polygon_self_intersects(fill[k]))
        throw InputError(name, "crosses itself: draw the water's outline without crossings");
      if (std::abs(polygon_area(fill[k])) < 1) throw InputError(name, "encloses no area");
      for (const Vec2& p : fill[k])
        if (p.x < 0 || p.y < 0 || p.x > target.cols || p.y > target.rows)
          throw InputError(name, "point (" + fmt(p.x) + ", " + fmt(p.y) + ") is off the target (" +
                                     std::to_string(target.cols) + "x" +
                                     std::to_string(target.rows) + ")");
    }
  }
  progress.report("source", 0.0);
  const SourceTiles src = source_tiles(rq.from, rq.groups, rq.options, progress);
  progress.report("source", 1.0);
  const Vec2 source_dir = normalized(src.project.field.direction);

  // The placements.
  std::vector<GroupPlacement> placements;
  Vec2 target_dir = rq.direction ? normalized(*rq.direction) : source_dir;
  double fill_coverage = 0;
  if (!rq.places.empty()) {
    placements = placements_for(src.tiles, rq.places, target.size());
    if (!rq.direction)
      target_dir = Similarity{{}, {}, 1.0, rq.places[0].angle_deg}.apply_direction(source_dir);
  } else {
    if (!(src.density > 0))
      throw InputError(rq.from, "its water holds no stroke ink to measure a density by");
    double covered = 0, total = 0;
    for (std::size_t k = 0; k < fill.size(); ++k) {
      GroupFillOptions fo = rq.fill_options;
      fo.seed = rq.fill_options.seed + k;
      const GroupFill f = fill_with_groups(src.tiles, fill[k], target.size(), target_dir,
                                           std::min(1.0, src.density), fo);
      if (f.placements.empty())
        throw InputError(rq.fill, "no chosen group fits inside the polygon" +
                                      (fill.size() > 1 ? " " + std::to_string(k) : "") +
                                      ": draw a larger water or choose smaller groups");
      placements.insert(placements.end(), f.placements.begin(), f.placements.end());
      const double a = cv::countNonZero(polygon_mask(fill[k], target.size()));
      covered += f.coverage * a, total += a;
    }
    fill_coverage = total > 0 ? covered / total : 0;
  }

  // Blend them in.
  progress.report("blend", 0.0);
  const GroupTransferResult r =
      transfer_groups(src.painting, src.tiles, placements, target, rq.options);
  progress.report("blend", 1.0);

  // The target's project: the composite is its painting, the transferred
  // strokes its (water) strokes, the placed extent or the fill its region.
  Project tp;
  tp.file = rq.out;
  tp.painting = relative_to_file(composite, rq.out);
  tp.strokes = relative_to_file(strokes_file, rq.out);
  if (!fill.empty()) {
    tp.polygons = fill;
    tp.water_polygons = fill;
  } else {
    cv::Rect extent = cv::boundingRect(r.omega);
    const int pad = std::max(32, static_cast<int>(0.25 * std::max(extent.width, extent.height)));
    extent =
        cv::Rect(extent.x - pad, extent.y - pad, extent.width + 2 * pad, extent.height + 2 * pad) &
        cv::Rect(0, 0, target.cols, target.rows);
    tp.regions = {Rect{extent.x, extent.y, extent.width, extent.height}};
    tp.water_polygons = {rect_polygon(extent)};
  }
  tp.extracted_obstacles = false;  // the target's own ink outside is left as painted
  tp.extraction = src.project.extraction;
  tp.field = src.project.field;
  tp.field.direction = target_dir;
  tp.animation = src.project.animation;
  nlohmann::json rec;
  rec["from"] = relative_to_file(rq.from, rq.out);
  rec["to"] = relative_to_file(rq.to, rq.out);
  rec["groups"] = rq.groups;
  if (!rq.fill.empty()) rec["fill"] = relative_to_file(rq.fill, rq.out);
  rec["placements"] = nlohmann::json::array();
  for (const auto& p : placements)
    rec["placements"].push_back({{"group", src.tiles[p.tile].id},
                                 {"about", {p.transform.about.x, p.transform.about.y}},
                                 {"to", {p.transform.to.x, p.transform.to.y}},
                                 {"scale", p.transform.scale},
                                 {"angle_deg", p.transform.angle_deg}});
  rec["options"] = options_to_json(rq.options);
  if (!rq.fill.empty()) rec["fill_options"] = options_to_json(rq.fill_options);
  rec["source_density"] = src.density;
  tp.transfer = rec;

  StrokeSet set;
  set.image_width = target.cols;
  set.image_height = target.rows;
  set.painting = tp.painting;
  set.regions = tp.regions;
  set.polygons = tp.polygons;
  set.strokes = r.strokes;
  set.params = {{"transfer", rec}, {"extraction", src.project.extraction}};

  TransferSummary sum;
  sum.placements = static_cast<int>(placements.size());
  sum.strokes = static_cast<int>(r.strokes.size());
  sum.source_density = src.density;
  {
    const cv::Mat region = region_mask({tp.regions, tp.polygons}, target.cols, target.rows);
    const double rpx = cv::countNonZero(region);
    const cv::Mat ink = stroke_mask(r.strokes, target.size(), 0) & region;
    sum.coverage = rpx > 0 ? cv::countNonZero(ink) / rpx : fill_coverage;
  }
  sum.composite = composite;
  sum.strokes_file = strokes_file;
  sum.blend = r.blend;

  write_image(tmp_composite, r.composite);
  write_strokes_file(tmp_strokes, set);
  write_project(tmp_project, tp);
  outputs.commit();
  return sum;
}

}  // namespace inkflow::pipeline
