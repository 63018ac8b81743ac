#include "app/pipeline/animation_pipeline.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "app/pipeline/extraction_cache.h"
#include "app/pipeline/input_checks.h"
#include "core/animation/background.h"
#include "core/animation/texture_fill.h"
#include "core/animation/texture_flow.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "core/kept_components.h"
#include "core/padded_box.h"
#include "core/polygon_mask.h"
#include "core/scissors_outline.h"
#include "core/stage_cache.h"
#include "core/stroke_io.h"
#include "stroke_extraction/extract_strokes.h"
#include "walkthrough/scene_builder.h"

namespace inkflow::pipeline {

SceneOptions project_scene_options(const Project& project, const std::string& project_path) {
  return options_from_json<SceneOptions>(project.scene_options, project_path + ": scene.options");
}

Project read_project_file(const std::string& path) {
  ProjectChecks checks;
  checks.extraction = [](const nlohmann::json& section, const OptionsSource& source) {
    ExtractOptions().with_json(section, source);
  };
  checks.scene_options = [](const nlohmann::json& section, const OptionsSource& source) {
    options_from_json<SceneOptions>(section, source);
  };
  return read_project(path, checks);
}

ProjectBoats project_boats(const Project& p, const std::string& path, const cv::Mat& painting,
                           double fps) {
  ProjectBoats out;
  auto& boats = out.boats;
  auto& sprites = out.sprites;
  cv::Mat& cover = out.cover;
  cover = cv::Mat::zeros(painting.size(), CV_8U);
  const double outline_epsilon = project_scene_options(p, path).outline_epsilon;
  for (std::size_t k = 0; k < p.objects.size(); ++k) {
    const ProjectObject& ob = p.objects[k];
    const std::string name = path + ": objects " + std::to_string(k) + " (" + ob.name + ")";
    for (const Vec2& v : ob.path)
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || std::abs(v.x) > 1e6 || std::abs(v.y) > 1e6)
        throw InputError(name, "path point is not a finite painting position");
    const double length = polyline_length(ob.path);
    if (!(length > 0)) throw InputError(name, "path has no length");
    if (!(ob.start >= 0)) throw InputError(name, "start must be >= 0 seconds");
    Boat b;
    b.path = ob.path;
    b.speed = length / (ob.duration * fps);
    b.start = ob.start * fps;
    b.loop = ob.loop;
    b.radius = ob.radius;
    b.painted_centre = ob.path.front();
    BoatSprite sp;
    sp.name = ob.name;
    for (std::size_t s = 0; s < p.scene_objects.size(); ++s)
      if (p.scene_objects[s].name == ob.name) sp.scene_object = static_cast<int>(s);
    if (sp.scene_object >= 0) {
      const SceneObjectSpec& so = p.scene_objects[sp.scene_object];
      const std::string sname =
          path + ": scene object " + std::to_string(sp.scene_object) + " (" + so.name + ")";
      Polyline outline = so.polygon;
      if (outline.empty()) {
        outline = scissors_outline(painting, so.scribble, outline_epsilon, sname);
      } else {
        for (const Vec2& v : outline)
          if (!(v.x >= 0 && v.y >= 0 && v.x <= painting.cols - 1 && v.y <= painting.rows - 1))
            throw InputError(sname, "polygon point (" + std::to_string(v.x) + ", " +
                                        std::to_string(v.y) + ") lies off the painting");
      }
      const cv::Mat m = polygon_mask(outline, painting.size());
      const cv::Moments mo = cv::moments(m, true);
      if (mo.m00 < 1) throw InputError(sname, "outline encloses no area");
      b.painted_centre = {mo.m10 / mo.m00, mo.m01 / mo.m00};
      b.outline = outline;
      sp.box = cv::boundingRect(m) & cv::Rect(0, 0, painting.cols, painting.rows);
      cv::Mat bgra;
      cv::cvtColor(painting(sp.box), bgra, cv::COLOR_BGR2BGRA);
      cv::Mat alpha;
      cv::GaussianBlur(m(sp.box), alpha, {3, 3}, 0);  // a soft 1 px edge
      cv::insertChannel(alpha, bgra, 3);
      sp.texture = bgra;
      cover |= m;
    }
    boats.push_back(b);
    sprites.push_back(std::move(sp));
  }
  return out;
}

StrokeWater strokes_and_water(const Project& p, const std::string& path, const cv::Mat& painting,
                              const FlowRegions& regions, const ExtractOptions& options,
                              ProgressSink& progress) {
  StrokeWater out;
  const cv::Mat region = region_mask(regions, painting.cols, painting.rows);
  cv::Mat drawn;
  if (!p.water_polygons.empty()) {
    const FlowRegions w{{}, p.water_polygons};
    validate_regions(w, painting.cols, painting.rows, path + ": water", path + ": water");
    drawn = region_mask(w, painting.cols, painting.rows);
  }
  const bool across = p.field.relation == StrokeRelation::kPerpendicular;
  const WaterStrokeOptions water_options = options.effective().water;  // lengths scaled
  const bool cached = !p.strokes.empty();
  // Extracted strokes told apart, kept in the stage cache like the
  // extraction (init tells them apart and animate, shot, scene and the rest
  // again); a strokes file or a brushed water is read and told apart anew.
  const bool keep = !cached && p.water_brush.empty() && stage_cache().enabled();
  std::optional<CacheKey> key;  // (hashing a scan's pixels takes a while: only when kept)
  if (keep) {
    key = extraction_key("water-v1", painting, regions, options);
    key->add(p.field.direction.x).add(p.field.direction.y).add(across ? 1.0 : 0.0);
    if (!drawn.empty()) key->add(drawn);
    if (const auto entry = stage_cache().get(*key)) {
      try {
        PackedWater w = unpack_water(*entry);
        const nlohmann::json& f = w.facts;
        out.strokes = std::move(w.strokes);
        out.water = w.water.empty() ? cv::Mat::zeros(painting.size(), CV_8U) : w.water;
        out.ink = w.ink.empty() ? cv::Mat::zeros(painting.size(), CV_8U) : w.ink;
        if (out.water.size() != painting.size() || out.ink.size() != painting.size())
          throw std::runtime_error("mask size");
        out.water_direction = {f.at("direction").at(0), f.at("direction").at(1)};
        out.lines = {f.at("lines").at(0), f.at("lines").at(1)};
        out.painted = f.at("painted");
        out.painted_near_strokes = f.at("painted_near_strokes");
        out.ink_fraction = f.at("ink_fraction");
        out.water_strokes = f.at("water_strokes");
        out.still_reasons = f.at("still_reasons").get<std::vector<std::pair<std::string, int>>>();
        progress.report("water from the cache", 1.0);
        return out;
      } catch (const std::exception&) {
        out = StrokeWater();  // a malformed entry is a miss: told apart again
      }
    }
  }
  if (cached) {
    out.strokes = read_strokes_file(p.resolve(p.strokes));
    check_strokes_fit(out.strokes, painting, p.resolve(p.strokes));
  } else {
    check_extraction_size(painting.size(), regions, options, p.resolve(p.painting));
    out.strokes = cached_extract_strokes(painting, regions, options, &progress);
  }
  // The water corrected by hand: brush strokes over the drawn or estimated water.
  if (!p.water_brush.empty()) {
    if (drawn.empty()) {
      StrokeSet estimate = out.strokes;
      drawn = identify_water_strokes(painting, region, estimate, p.field.direction, across,
                                     water_options, {})
                  .water.clone();
    }
    paint_brush(drawn, p.water_brush);
    drawn &= region;
  }
  // A cached file's water flags stand: it is identified on a copy for the water only.
  progress.report("water", 0.0);
  StrokeSet copy;
  StrokeSet& identified = cached ? (copy = out.strokes) : out.strokes;
  const WaterIdentification id = identify_water_strokes(
      painting, region, identified, p.field.direction, across, water_options, drawn);
  out.water = id.water;
  out.ink = id.ink;
  out.water_direction = id.direction;
  out.painted = id.painted;
  out.painted_near_strokes = id.painted && id.net < water_options.net_structure &&
                             id.net_near_strokes >= water_options.net_near_min;
  out.lines = id.lines;
  out.ink_fraction = id.ink_fraction;
  for (const auto& s : out.strokes.strokes) out.water_strokes += s.water;
  if (!cached) out.still_reasons = still_reasons(id);
  progress.report("water", 1.0);
  if (keep) {
    const PackedWater w{out.strokes,
                        out.water,
                        out.ink,
                        {{"direction", {out.water_direction.x, out.water_direction.y}},
                         {"lines", {out.lines.x, out.lines.y}},
                         {"painted", out.painted},
                         {"painted_near_strokes", out.painted_near_strokes},
                         {"ink_fraction", out.ink_fraction},
                         {"water_strokes", out.water_strokes},
                         {"still_reasons", out.still_reasons}}};
    stage_cache().put(*key, pack_water(w));
  }
  return out;
}

std::vector<std::pair<std::string, int>> still_reasons(const WaterIdentification& id) {
  std::map<std::string, int> count;
  for (const WaterStrokeFeatures& f : id.features)
    if (!f.reason.empty()) ++count[f.reason];  // (a stroke is water when it has none)
  std::vector<std::pair<std::string, int>> out(count.begin(), count.end());
  std::stable_sort(out.begin(), out.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  return out;
}

std::string still_reasons_line(const std::vector<std::pair<std::string, int>>& reasons,
                               std::size_t most) {
  if (reasons.empty()) return "";
  std::string line = "still:";
  int other = 0;
  for (std::size_t k = 0; k < reasons.size(); ++k) {
    if (k >= most) {
      other += reasons[k].second;
      continue;
    }
    line += (k ? ", " : " ") + std::to_string(reasons[k].second) + " " + reasons[k].first;
  }
  if (other > 0) line += ", " + std::to_string(other) + " other";
  return line;
}

bool water_is_inked(const cv::Mat& water, const cv::Mat& ink) {
  const double water_px = cv::countNonZero(water);
  return water_px > 0 && cv::countNonZero(ink & water) > 0.02 * water_px;
}

bool water_is_painted(const cv::Mat& painting, const cv::Mat& water, const cv::Mat& ink,
                      const Vec2& direction, bool perpendicular, const TextureFlowOptions& options,
                      NetStructure* net) {
  const bool inked = water_is_inked(water, ink);
  if (options.net_structure >= 1) return inked;
  NetStructure n = net_structure(painting, water, ink, direction, perpendicular, options.net_sigma,
                                 options.net_margin);
  const bool painted = inked && n.mean >= options.net_structure;
  if (net) *net = std::move(n);
  return painted;
}

const char* no_water_strokes_note(bool painted) {
  return painted ? kNetWater : kBlankWater;
}

std::string no_water_strokes_line(const cv::Mat& painting, const cv::Mat& water, const cv::Mat& ink,
                                  const Vec2& given, const Vec2& used, const Vec2& lines,
                                  bool perpendicular, const TextureFlowOptions& texture,
                                  double min_deg, bool identified_painted) {
  if (std::string note = lines_note(given, used, perpendicular, lines, min_deg); !note.empty())
    return note;
  return no_water_strokes_note(
      identified_painted && water_is_painted(painting, water, ink, used, perpendicular, texture));
}

std::vector<StrokeMesh> AnimationScene::meshes(double frame) const {
  std::vector<StrokeMesh> out;
  const auto& s = strokes.strokes;
  std::vector<StrokeInstance> instances = timeline->at(frame);
  if (wake) {
    wake->advance_to(frame);
    wake->displace(instances);
  }
  for (const auto& in : instances)
    out.push_back(instance_mesh(s[in.stroke], ribbons[in.stroke], in));
  return out;
}

std::vector<BoatPose> AnimationScene::boat_poses(double frame) const {
  std::vector<BoatPose> out;
  if (wake)
    for (std::size_t k = 0; k < boats.size(); ++k)
      out.push_back(wake->pose(static_cast<int>(k), frame));
  return out;
}

nlohmann::json AnimationScene::options_json() const {
  return options_to_json(options);
}

std::size_t AnimationScene::animated_count() const {
  std::size_t n = 0;
  for (std::size_t k = 0; k < strokes.strokes.size(); ++k)
    n += timeline->animated(static_cast<int>(k));
  return n;
}

namespace {

/// The mean of m at the skeleton's points (nearest pixel, clamped to m):
/// the share of them on m's non-zero pixels (CV_8UC1) or m's mean value
/// there (CV_32F); 0 for an empty skeleton.
double mean_along(const cv::Mat& m, const Polyline& skeleton) {
  if (skeleton.empty()) return 0;
  double sum = 0;
  for (const Vec2& v : skeleton) {
    const int y = std::clamp(cvRound(v.y), 0, m.rows - 1);
    const int x = std::clamp(cvRound(v.x), 0, m.cols - 1);
    sum += m.type() == CV_32F ? m.at<float>(y, x) : (m.at<uchar>(y, x) != 0 ? 1.0 : 0.0);
  }
  return sum / skeleton.size();
}

/// still less a net's marks (TextureFlowOptions::take_marks): strokes that
/// is_shape_mark tells marks, lying mostly in water (CV_8UC1,
/// min_in_water of their skeleton) where such marks cover mark_density of
/// the square of half-side mark_reach round them (the mean along the skeleton).
std::vector<SkeletalStroke> without_net_marks(const std::vector<SkeletalStroke>& still,
                                              const cv::Mat& water, const WaterStrokeOptions& wo,
                                              const TextureFlowOptions& to) {
  std::vector<char> mark(still.size(), 0);
  std::vector<SkeletalStroke> marks;
  for (std::size_t k = 0; k < still.size(); ++k) {
    mark[k] = !still[k].skeleton.empty() &&
              mean_along(water, still[k].skeleton) >= wo.min_in_water &&
              is_shape_mark(still[k], wo);
    if (mark[k]) marks.push_back(still[k]);
  }
  if (marks.empty()) return still;
  const int r = std::max(1, static_cast<int>(std::lround(to.mark_reach)));
  cv::Mat density;
  cv::boxFilter(stroke_mask(marks, water.size(), 0), density, CV_32F, {2 * r + 1, 2 * r + 1},
                {-1, -1}, true, cv::BORDER_REFLECT);
  density /= 255.0;
  std::vector<SkeletalStroke> kept;
  for (std::size_t k = 0; k < still.size(); ++k)
    if (!mark[k] || mean_along(density, still[k].skeleton) < to.mark_density)
      kept.push_back(still[k]);
  return kept;
}

}  // namespace

std::unique_ptr<AnimationScene> prepare_animation(const Project& p, const std::string& path,
                                                  std::optional<int> loop_frames,
                                                  std::optional<std::uint64_t> seed,
                                                  ProgressSink& progress, double fps) {
  INKFLOW_CHECK(fps > 0);
  auto sc = std::make_unique<AnimationScene>();
  sc->options = p.animation;
  validate_options(sc->options, path + ": animation");  // a project made in code, too
  if (loop_frames) sc->options.timeline.loop_frames = *loop_frames;
  if (seed) sc->options.timeline.seed = *seed;
  sc->painting = read_image_bgr(p.resolve(p.painting));
  const cv::Mat& painting = sc->painting;
  const FlowRegions regions{p.regions, p.polygons};
  validate_regions(regions, painting.cols, painting.rows, path + ": regions", path + ": polygons");
  // Strokes: cached (their water flags as written) or extracted and told
  // apart now; the water itself estimated unless the project draws it.
  const ExtractOptions extract_options = ExtractOptions().with_json(p.extraction, path);
  sc->region = region_mask(regions, painting.cols, painting.rows);
  Vec2 water_direction = p.field.direction;  // the painted lines' orientation
  bool identified_painted = false;           // WaterIdentification::painted
  bool painted_near_strokes = false;         // StrokeWater::painted_near_strokes
  {
    const StrokeWater w = strokes_and_water(p, path, painting, regions, extract_options, progress);
    sc->strokes = w.strokes;
    sc->water = w.water;
    sc->ink = w.ink;
    water_direction = w.water_direction;
    identified_painted = w.painted;
    painted_near_strokes = w.painted_near_strokes;
  }
  // Only the water's strokes move; the rest of the ink stays as painted.
  {
    auto& st = sc->strokes.strokes;
    std::vector<SkeletalStroke> moving;
    for (auto& s : st) (s.water ? moving : sc->still).push_back(std::move(s));
    st = std::move(moving);
  }
  // Obstacles: the mask, the polygons and (optionally) the extracted ink masses.
  cv::Mat mask = cv::Mat::zeros(painting.size(), CV_8U);
  if (!p.obstacle_mask.empty()) {
    const cv::Mat m = read_image_gray(p.resolve(p.obstacle_mask));
    check_same_size(m, painting, p.resolve(p.obstacle_mask));
    mask |= m > 0;
  }
  for (const auto& poly : p.obstacle_polygons) fill_polygon(mask, poly);
  // The boats: their painted places are water they leave (no obstacle, no strokes).
  ProjectBoats pb = project_boats(p, path, painting, fps);
  const std::vector<Boat>& boats = pb.boats;
  sc->boats = pb.sprites;
  cv::Mat boat_cover = pb.cover;
  if (!boats.empty() && cv::countNonZero(boat_cover) > 0) {
    cv::dilate(boat_cover, boat_cover, cv::getStructuringElement(cv::MORPH_ELLIPSE, {7, 7}));
    auto& st = sc->strokes.strokes;
    st.erase(std::remove_if(st.begin(), st.end(),
                            [&](const SkeletalStroke& s) {
                              int in = 0;
                              for (const Vec2& v : s.skeleton) {
                                const int x = std::clamp(cvRound(v.x), 0, painting.cols - 1);
                                const int y = std::clamp(cvRound(v.y), 0, painting.rows - 1);
                                in += boat_cover.at<uchar>(y, x) != 0;
                              }
                              return 2 * in > static_cast<int>(s.skeleton.size());
                            }),
             st.end());
  }
  if (p.extracted_obstacles) mask |= obstacle_mask_from_strokes(sc->strokes);
  paint_brush(mask, p.obstacle_brush);  // painted and erased by hand, last
  if (!boat_cover.empty()) mask.setTo(0, boat_cover);
  sc->obstacles = mask;
  const cv::Rect rb = cv::boundingRect(sc->region);
  const Rect field_rect{rb.x, rb.y, rb.width, rb.height};
  sc->field = build_field(sc->strokes, field_rect, mask, project_field_edits(p, painting.size()),
                          p.field, progress);
  const auto& strokes = sc->strokes.strokes;
  sc->groups = group_strokes(strokes, sc->field.field, sc->field.regions, sc->options.groups);
  // Where streaming strokes must not go: obstacles, circulating regions and
  // cells outside the flow regions (polygons leave some of the box out).
  const FlowGrid& f = sc->field.field;
  std::vector<unsigned char> blocked = sc->field.solid;
  const auto circ = circulating_mask(f, sc->field.regions);
  for (int j = 0; j < f.ny; ++j)
    for (int i = 0; i < f.nx; ++i) {
      const Vec2 c = f.cell_centre(i, j);
      const int x = std::clamp(static_cast<int>(c.x), 0, painting.cols - 1);
      const int y = std::clamp(static_cast<int>(c.y), 0, painting.rows - 1);
      const int idx = f.index(i, j);
      blocked[idx] = blocked[idx] || circ[idx] || sc->region.at<uchar>(y, x) == 0;
    }
  progress.report("timeline", 0.0);
  sc->timeline = std::make_unique<StrokeTimeline>(strokes, sc->groups, f, blocked,
                                                  sc->field.regions, sc->options.timeline);
  progress.report("timeline", 1.0);
  // The background: what the animated strokes' render meshes cover is
  // inpainted away, except still ink (the other strokes, ink no moving
  // stroke covers) and obstacles, which stay exactly as painted and are
  // never drawn over.
  for (const auto& s : strokes)
    sc->ribbons.push_back(ribbon_flesh(s, painting.cols, painting.rows));
  std::vector<StrokeFlesh> moving;
  for (std::size_t k = 0; k < strokes.size(); ++k)
    if (sc->timeline->animated(static_cast<int>(k))) moving.push_back(sc->ribbons[k]);
  sc->ink_share = mesh_coverage(moving, painting.size());
  const cv::Mat covered = sc->ink_share > 0;
  std::vector<SkeletalStroke> still = sc->still;
  for (std::size_t k = 0; k < strokes.size(); ++k)
    if (!sc->timeline->animated(static_cast<int>(k))) still.push_back(strokes[k]);
  const cv::Mat still_strokes = stroke_mask(still, painting.size(), 0);
  // The water's texture moves too where the strokes leave most of its ink
  // (ripple nets extraction cannot split): its ink is then no still ink.
  const cv::Mat water_ink = sc->ink & sc->water & sc->region;
  const double water_ink_px = cv::countNonZero(water_ink);
  const double covered_px = cv::countNonZero(water_ink & covered);
  // The texture's lengths (margins, reach, blurs) are the scan's: scaled by
  // extraction.scale like the extraction's own (sc->options keeps them as given).
  const TextureFlowOptions to = scaled_lengths(sc->options.texture, extract_options.scale);
  const bool across = p.field.relation == StrokeRelation::kPerpendicular;
  // Painted water: with the net test on, its bare paper shows a ripple net
  // (min_strokes then plays no part); with it off, enough strokes move.
  const bool use_net = to.mode != "off" && to.net_structure < 1;
  NetStructure net;
  // Painted by the identification's tests (ink, net, strata) and by this
  // water's own (less obstacles), both; where the identification read the
  // net along its strokes only (a wide sky dilutes the mean), this water's
  // own ink test and the texture's local net (net_local_sigma) suffice.
  const cv::Mat own_water = sc->water & sc->region & ~sc->obstacles;
  const bool own_net = to.mode != "off" && water_is_painted(painting, own_water, sc->ink,
                                                            water_direction, across, to, &net);
  const bool painted = to.mode != "off" && identified_painted &&
                       (own_net || (painted_near_strokes && water_is_inked(own_water, sc->ink) &&
                                    to.net_local_sigma > 0 && !net.structure.empty()));
  const bool texture =
      to.mode == "on" || (to.mode == "auto" && painted &&
                          (use_net || static_cast<int>(sc->animated_count()) >= to.min_strokes) &&
                          covered_px < to.auto_below * water_ink_px);
  // A moving stroke carries the water's ink under it, a still stroke's
  // mark there included (a short ripple on a wash band moves with the band);
  // off the water a still stroke under it (a tree's foot) stays.
  const cv::Mat carried = covered & sc->water;
  cv::Mat still_marks = still_strokes & ~carried;
  // A net's marks lying in the water are the texture's (take_marks): only
  // the other still strokes' marks stay.
  if (texture && (to.take_marks || to.take_held)) {
    std::vector<SkeletalStroke> kept =
        to.take_marks
            ? without_net_marks(sc->still, sc->water, extract_options.effective().water, to)
            : sc->still;
    // The water strokes left still (no room to stream) are the texture's too
    // where they lie in the water (take_held).
    const double in_water = extract_options.effective().water.min_in_water;
    for (std::size_t k = 0; k < strokes.size(); ++k)
      if (!sc->timeline->animated(static_cast<int>(k)) &&
          !(to.take_held && !strokes[k].skeleton.empty() &&
            mean_along(sc->water, strokes[k].skeleton) >= in_water))
        kept.push_back(strokes[k]);
    still_marks = stroke_mask(kept, painting.size(), 0) & ~carried;
  }
  cv::Mat still_ink = (sc->ink & ~covered) | still_marks;
  if (texture) still_ink = (sc->ink & ~covered & ~sc->water) | still_marks;
  still_ink &= sc->region;
  if (!boat_cover.empty()) still_ink.setTo(0, boat_cover);
  sc->keep_out = sc->obstacles | still_ink;
  // Under keep_out the background is the painting, so a moving stroke's
  // darkening (painting / background) is none there: that ink stays.
  sc->moving = covered & ~sc->keep_out;
  if (texture) {
    cv::Mat near_strokes;
    cv::dilate(covered, near_strokes, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
    cv::Mat domain = sc->water & sc->region & ~sc->keep_out & ~near_strokes;
    // The pixels within r px (Euclidean) of mask's non-zero ones: a distance
    // transform, linear in the pixels whatever r (a dilation by a disc of
    // support_reach took 5 s on a 4800 x 3032 scan). Only the region's
    // pixels are read (the domain lies in it): the transform runs on the
    // region's box and the largest r round it, where every mask pixel within
    // r of the region lies, and is 0 farther out.
    const cv::Rect rbox = cv::boundingRect(sc->region);
    const int reach = static_cast<int>(std::ceil(
                          std::max({to.still_margin, to.region_margin, to.support_reach, 0.0}))) +
                      2;
    const cv::Rect near = padded_box(rbox, reach, painting.size());
    const auto within = [&near, reach](const cv::Mat& mask, double r) {
      INKFLOW_CHECK_LE(r, reach - 2);
      cv::Mat d, out = cv::Mat::zeros(mask.size(), CV_8U);
      cv::distanceTransform(mask(near) == 0, d, cv::DIST_L2, cv::DIST_MASK_PRECISE);
      cv::Mat(d <= r).copyTo(out(near));
      return out;
    };
    // Not within still_margin of a still stroke on the water: the ink round
    // its flesh (a boat's mast, a line's soft edge) is its own.
    if (to.still_margin > 0) domain &= ~within(still_marks & sc->water, to.still_margin);
    // Not within shore_margin of the land (the shore's own fringe ink
    // stays), but at most shore_share of the water's local half-width.
    if (to.shore_margin > 0) domain &= off_the_shore(sc->water | ~sc->region, to);
    if (to.region_margin > 0) domain &= ~within(~sc->region, to.region_margin);
    // Only where the painting's structure runs along the flow: not bare sky or mist.
    if (to.min_structure > -1)
      domain &= along_flow_structure(painting, p.field.direction, across, to.structure_sigma) >
                to.min_structure;
    // Only where the paper round it shows the net: not the sky or mist the
    // estimate joins to the lake (net_local_sigma, net_local_min).
    if (to.net_local_sigma > 0 && !net.structure.empty())
      domain &= local_net_structure(net, to.net_local_sigma) >= to.net_local_min;
    cv::morphologyEx(domain, domain, cv::MORPH_OPEN,
                     cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
    if (!boat_cover.empty()) domain.setTo(0, boat_cover);
    // Only pieces of water within support_reach of a moving water stroke,
    // or whose own bare paper shows a ripple net.
    if (to.support_reach > 0) {
      const cv::Mat near_moving = within(covered, to.support_reach);
      const bool have_net = !net.structure.empty();
      cv::Mat labels;
      const int n = cv::connectedComponents(domain, labels, 8, CV_32S);
      std::vector<uchar> keep(n, 0);
      std::vector<double> structure(n, 0.0), paper(n, 0.0), area(n, 0.0);
      for (int y = 0; y < labels.rows; ++y) {
        const int* l = labels.ptr<int>(y);
        const uchar* m = near_moving.ptr<uchar>(y);
        const uchar* pp = have_net ? net.paper.ptr<uchar>(y) : nullptr;
        const float* r = have_net ? net.structure.ptr<float>(y) : nullptr;
        for (int x = 0; x < labels.cols; ++x) {
          if (l[x] == 0) continue;
          area[l[x]] += 1;
          if (m[x]) keep[l[x]] = 1;
          if (pp && pp[x]) structure[l[x]] += r[x], paper[l[x]] += 1;
        }
      }
      // A large piece (a lake, not a gap between rocks) is judged by its own net.
      if (have_net) {
        const double total = std::accumulate(area.begin() + 1, area.end(), 0.0);
        for (int k = 1; k < n; ++k)
          if (to.net_piece < 1 && area[k] >= to.net_piece * total && paper[k] > 0 &&
              structure[k] >= to.net_structure * paper[k])
            keep[k] = 1;
      }
      domain = kept_components(labels, keep);
    }
    // One water, one tone: a piece tinted unlike the largest lies under
    // another wash (max_piece_tint).
    if (to.max_piece_tint > 0) domain = pieces_of_one_tint(painting, domain, to.max_piece_tint);
    sc->texture =
        std::make_unique<TextureFlow>(painting, domain, f, sc->options.timeline.loop_frames, to);
    sc->moving |= sc->texture->moving_mask(painting.size());
  }
  cv::Mat hole = covered & sc->ink & ~sc->keep_out;
  if (!boat_cover.empty()) hole |= boat_cover;
  TextureFillOptions fill;
  fill.seed = sc->options.timeline.seed;
  // The fill is the slowest stage of a short job: cached by its inputs.
  CacheKey key("background-v7");  // bump the version when texture_fill changes
  key.add(painting).add(hole).add(sc->ink);
  for (double v :
       {static_cast<double>(fill.tone_ring), fill.grain_sigma, static_cast<double>(fill.tile),
        fill.min_offset, fill.max_offset, static_cast<double>(fill.seed), fill.max_grain_gain})
    key.add(v);
  if (auto cached = stage_cache().get(key);
      cached && cached->size() == painting.size() && cached->type() == painting.type()) {
    sc->background = *cached;
  } else {
    sc->background = texture_fill(painting, hole, sc->ink, fill);
    stage_cache().put(key, sc->background);
  }
  sc->hole = hole;
  if (!boats.empty())
    sc->wake = std::make_unique<BoatWake>(f, sc->field.solid, boats,
                                          sc->options.timeline.loop_frames, sc->options.boats);
  return sc;
}

void composite_boats(const AnimationScene& scene, double frame, cv::Mat& img) {
  const std::vector<BoatPose> poses = scene.boat_poses(frame);
  const double sx = static_cast<double>(img.cols) / scene.painting.cols;
  const double sy = static_cast<double>(img.rows) / scene.painting.rows;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const BoatSprite& b = scene.boats[k];
    if (b.texture.empty() || poses[k].opacity <= 0) continue;
    // Sprite pixel (c, r) lands at ((box.x + offset.x + c) sx, (box.y + offset.y + r) sy).
    const double x0 = (b.box.x + poses[k].offset.x) * sx, y0 = (b.box.y + poses[k].offset.y) * sy;
    const cv::Rect dst =
        cv::Rect(static_cast<int>(std::floor(x0)), static_cast<int>(std::floor(y0)),
                 static_cast<int>(std::ceil(b.box.width * sx)) + 2,
                 static_cast<int>(std::ceil(b.box.height * sy)) + 2) &
        cv::Rect(0, 0, img.cols, img.rows);
    if (dst.empty()) continue;
    const cv::Matx23d m(sx, 0, x0 - dst.x, 0, sy, y0 - dst.y);
    cv::Mat patch;
    cv::warpAffine(b.texture, patch, m, dst.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT,
                   cv::Scalar(0, 0, 0, 0));
    cv::Mat roi = img(dst);
    for (int r = 0; r < roi.rows; ++r)
      for (int c = 0; c < roi.cols; ++c) {
        const cv::Vec4b s = patch.at<cv::Vec4b>(r, c);
        const double a = s[3] / 255.0 * poses[k].opacity;
        if (a <= 0) continue;
        cv::Vec3b& d = roi.at<cv::Vec3b>(r, c);
        for (int ch = 0; ch < 3; ++ch)
          d[ch] = cv::saturate_cast<uchar>(d[ch] * (1 - a) + s[ch] * a);
      }
  }
}

}  // namespace inkflow::pipeline
