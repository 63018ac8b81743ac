#include "stroke_extraction/water_strokes.h"

#include <cmath>
#include <map>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "core/animation/texture_flow.h"
#include "core/bspline.h"
#include "core/error.h"
#include "core/field/arc_strokes.h"
#include "core/json_io.h"
#include "core/kept_components.h"
#include "core/polygon_mask.h"
#include "stroke_extraction/ink_density.h"
#include "stroke_extraction/ink_segmentation.h"
#include "stroke_extraction/skeletal_stroke_fit.h"

namespace inkflow {

namespace {

/// Families of strokes: union-find over their indices.
struct Families {
  std::vector<int> parent;
  explicit Families(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int root(int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void join(int a, int b) { parent[root(a)] = root(b); }
};

/// Each connected component's extent along t and across it (pixels, the
/// bounding box in the flow's frame), indexed by label; labels CV_32S from
/// cv::connectedComponents with n labels, t unit.
std::vector<Vec2> component_extents(const cv::Mat& labels, int n, const Vec2& t) {
  const Vec2 nrm = perp(t);
  std::vector<double> lo_t(n, 1e30), hi_t(n, -1e30), lo_n(n, 1e30), hi_n(n, -1e30);
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x) {
      const int l = labels.at<int>(y, x);
      if (l == 0) continue;
      const double a = x * t.x + y * t.y, b = x * nrm.x + y * nrm.y;
      lo_t[l] = std::min(lo_t[l], a), hi_t[l] = std::max(hi_t[l], a);
      lo_n[l] = std::min(lo_n[l], b), hi_n[l] = std::max(hi_n[l], b);
    }
  std::vector<Vec2> extent(n);
  for (int l = 1; l < n; ++l) extent[l] = {hi_t[l] - lo_t[l] + 1, hi_n[l] - lo_n[l] + 1};
  return extent;
}

/// Islands in the water for the boat rule (WaterStrokeOptions::boat_max_family):
/// the pieces of land (region & ~water) that touch neither the region's edge
/// nor an ink mass, are smaller than a disc of radius px and stand across the
/// flow t (extent across at least across_ratio times the extent along).
/// All masks CV_8UC1 of one size; returns 255 = island.
cv::Mat water_islands(const cv::Mat& region, const cv::Mat& water, const cv::Mat& masses,
                      const Vec2& t, double radius, double across_ratio) {
  const cv::Mat land = region & ~water;
  cv::Mat edge;  // the region's edge: outside it, grown by a pixel, and the crop's border
  cv::dilate(~region, edge, cv::Mat(), {-1, -1}, 1, cv::BORDER_CONSTANT, cv::Scalar(255));
  edge |= masses;
  cv::Mat labels, stats, centroids;
  const int nl = cv::connectedComponentsWithStats(land, labels, stats, centroids, 8, CV_32S);
  std::vector<uchar> keep(nl, 1);
  keep[0] = 0;
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x)
      if (edge.at<uchar>(y, x)) keep[labels.at<int>(y, x)] = 0;
  const std::vector<Vec2> extent = component_extents(labels, nl, t);
  const double max_area = M_PI * radius * radius;
  for (int l = 1; l < nl; ++l)
    keep[l] = keep[l] && stats.at<int>(l, cv::CC_STAT_AREA) < max_area &&
              extent[l].y >= across_ratio * extent[l].x;
  return kept_components(labels, keep);
}

struct Sampled {
  Polyline points;
  std::vector<Vec2> tangents;
};

Sampled sample(const Polyline& skeleton) {
  Sampled s;
  s.points = resample_polyline(skeleton, 3.0);
  const std::size_t n = s.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = s.points[i > 0 ? i - 1 : 0];
    const Vec2 b = s.points[i + 1 < n ? i + 1 : n - 1];
    s.tangents.push_back(normalized(b - a));
  }
  return s;
}

/// Unit principal axis of points (the least-squares line, fit_line).
Vec2 principal_axis(const Polyline& p) {
  const BSpline line = fit_line(p);
  return normalized(line.control_points.back() - line.control_points.front());
}
/// m's value at the pixel nearest p, p clamped to m.
template <class T = uchar>
T at_clamped(const cv::Mat& m, const Vec2& p) {
  const int x = std::clamp(static_cast<int>(std::lround(p.x)), 0, m.cols - 1);
  const int y = std::clamp(static_cast<int>(std::lround(p.y)), 0, m.rows - 1);
  return m.at<T>(y, x);
}

/// Mean of rough over a band round the stroke (outside its own ink), or 0.
double band_mean(const cv::Mat& rough, const Polyline& skel, double width) {
  const int inner = static_cast<int>(std::ceil(width + 4));
  const int outer = inner + 16;
  cv::Rect box = cv::boundingRect(std::vector<cv::Point2f>([&] {
    std::vector<cv::Point2f> v;
    for (const Vec2& p : skel) v.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
    return v;
  }()));
  box.x -= outer;
  box.y -= outer;
  box.width += 2 * outer;
  box.height += 2 * outer;
  box &= cv::Rect(0, 0, rough.cols, rough.rows);
  if (box.empty()) return 0;
  std::vector<cv::Point> pts;
  for (const Vec2& p : skel) pts.emplace_back(cvRound(p.x) - box.x, cvRound(p.y) - box.y);
  cv::Mat band(box.size(), CV_8U, cv::Scalar(0)), core(box.size(), CV_8U, cv::Scalar(0));
  cv::polylines(band, pts, false, cv::Scalar(255), outer);
  cv::polylines(core, pts, false, cv::Scalar(255), inner);
  band.setTo(0, core);
  if (cv::countNonZero(band) == 0) return 0;
  return cv::mean(rough(box), band)[0];
}

/// The colour difference (CIE76 delta E) between the paper on the two sides
/// of a stroke: the mean CIELAB colour of the ink-free pixels from 3 px beyond
/// its flesh out to reach px beyond it, left of the skeleton against right.
/// A ripple line has the same water on both sides; the outline of a spit,
/// sandbar or bank parts the water from pale sand, green mineral pigment or
/// a wash. lab: CV_32FC3; ink: CV_8UC1 (255 = ink); the stroke's samples in
/// the same crop frame. 0 when a side has no paper.
double side_contrast(const cv::Mat& lab, const cv::Mat& ink, const Sampled& sm, double width,
                     double reach) {
  cv::Vec3d sum[2] = {{0, 0, 0}, {0, 0, 0}};
  int count[2] = {0, 0};
  for (std::size_t i = 0; i < sm.points.size(); ++i) {
    const Vec2 nrm = perp(sm.tangents[i]);
    for (double d = 0.5 * width + 3.0; d <= 0.5 * width + reach; d += 2.0)
      for (int side = 0; side < 2; ++side) {
        const Vec2 q = sm.points[i] + nrm * (side ? -d : d);
        const int x = static_cast<int>(std::lround(q.x)), y = static_cast<int>(std::lround(q.y));
        if (x < 0 || y < 0 || x >= lab.cols || y >= lab.rows || ink.at<uchar>(y, x)) continue;
        sum[side] += cv::Vec3d(lab.at<cv::Vec3f>(y, x));
        ++count[side];
      }
  }
  if (count[0] == 0 || count[1] == 0) return 0;
  return cv::norm(sum[0] / count[0] - sum[1] / count[1]);
}

/// A whirl's rings (TVCG 2016 Sec. 4.4): the strokes that are circular arcs
/// in a cluster round a common centre off the ink masses (regions_from_arcs)
/// whose eye is paper.
struct WhirlRings {
  cv::Mat ink;  ///< CV_8UC1 work-crop-sized, 255 = their skeletons widened to flesh + 2 px
  std::vector<char> ring;  ///< per stroke (index into the set): one of the rings
  std::vector<int> whirl;  ///< per stroke: which whirl's ring it is (-1: none)
};

/// Draws a stroke's skeleton widened to its flesh + 2 px into mask (crop frame).
void draw_widened(cv::Mat& mask, const SkeletalStroke& st, const cv::Point& origin) {
  std::vector<cv::Point> pts;
  for (const Vec2& p : st.skeleton)
    pts.emplace_back(cvRound(p.x) - origin.x, cvRound(p.y) - origin.y);
  const int thick = std::max(1, static_cast<int>(std::lround(st.mean_width + 4)));
  cv::polylines(mask, pts, false, cv::Scalar(255), thick);
}

WhirlRings whirl_rings(const StrokeSet& set, const cv::Rect& work, const cv::Mat& masses,
                       const cv::Mat& ink, const Vec2& direction, double max_eye_ink) {
  WhirlRings out;
  out.ink = cv::Mat(work.size(), CV_8U, cv::Scalar(0));
  out.ring.assign(set.strokes.size(), 0);
  out.whirl.assign(set.strokes.size(), -1);
  const Rect area{work.x, work.y, work.width, work.height};
  std::vector<ArcStroke> arcs = find_arc_strokes(set.strokes, area);
  // (A net's arcs are its texture, not a whirl's rings.)
  std::unordered_set<int> net_ids;
  for (const SkeletalStroke& s : set.strokes)
    if (s.net_arc) net_ids.insert(s.id);
  std::erase_if(arcs, [&](const ArcStroke& a) { return net_ids.count(a.stroke) > 0; });
  if (arcs.empty()) return out;
  std::unordered_map<int, std::size_t> index_of;
  for (std::size_t k = 0; k < set.strokes.size(); ++k) index_of[set.strokes[k].id] = k;
  std::unordered_map<int, double> radius_of;
  for (const ArcStroke& a : arcs) radius_of[a.stroke] = a.radius;
  // The spin is not needed here: a uniform stream stands in for the field.
  FlowGrid stream(8, 8, area);
  const Vec2 g = normalized(direction);
  for (std::size_t c = 0; c < stream.size(); ++c)
    stream.u[c] = static_cast<float>(g.x), stream.v[c] = static_cast<float>(g.y);
  int whirls = 0;
  for (const CirculatingRegion& reg : regions_from_arcs(arcs, {}, stream, {}, {}, direction)) {
    const Vec2 c = reg.centre - Vec2(work.x, work.y);
    const int cx = static_cast<int>(std::lround(c.x)), cy = static_cast<int>(std::lround(c.y));
    if (cx >= 0 && cy >= 0 && cx < masses.cols && cy < masses.rows && masses.at<uchar>(cy, cx))
      continue;  // strokes bending round a rock
    // The eye inside the innermost ring is open water: paper but for the
    // rings' own ink. The curled outline of a rock's end (its centre inside
    // the rock's texture and wash) is not a whirl.
    double inner = 1e30;
    for (int id : reg.strokes)
      if (radius_of.count(id)) inner = std::min(inner, radius_of.at(id));
    if (inner < 1e30 && max_eye_ink < 1) {
      cv::Mat own(work.size(), CV_8U, cv::Scalar(0));
      for (int id : reg.strokes) draw_widened(own, set.strokes[index_of.at(id)], work.tl());
      cv::Mat eye(work.size(), CV_8U, cv::Scalar(0));
      cv::circle(eye, {cx, cy}, std::max(1, static_cast<int>(std::lround(0.7 * inner))),
                 cv::Scalar(255), cv::FILLED);
      const double area_eye = cv::countNonZero(eye);
      const double inked = cv::countNonZero(eye & ink & ~own);
      if (area_eye > 0 && inked > max_eye_ink * area_eye) continue;
    }
    for (int id : reg.strokes) {
      out.ring[index_of.at(id)] = 1;
      out.whirl[index_of.at(id)] = whirls;
    }
    ++whirls;
  }
  for (std::size_t k = 0; k < set.strokes.size(); ++k)
    if (out.ring[k]) draw_widened(out.ink, set.strokes[k], work.tl());
  return out;
}

/// Whether s is a line an orientation can be read from: long, thin and
/// straight enough (the shape tests of the water strokes).
bool is_line(const SkeletalStroke& s, const WaterStrokeOptions& o) {
  if (s.net_arc || s.skeleton.size() < 2 || s.length < o.min_length) return false;
  if (s.mean_width <= 0 || s.length / s.mean_width < o.min_aspect) return false;
  return distance(s.skeleton.front(), s.skeleton.back()) >= o.min_straightness * s.length;
}

/// Whether the set's net arcs (SkeletalStroke::net_arc) are longer in all
/// than its lines (is_line): a net painted with a few incidental lines (a
/// trunk, a post, a mast), whose orientation is not the water's.
bool net_outweighs_lines(const StrokeSet& set, const WaterStrokeOptions& o) {
  double net = 0, lines = 0;
  for (const SkeletalStroke& s : set.strokes) {
    if (s.net_arc)
      net += s.length;
    else if (is_line(s, o))
      lines += s.length;
  }
  return net > lines;
}

/// The orientation holding the most line length (unit axis, x >= 0; zero
/// when there are no lines or a net outweighs them): the peak of a length-weighted histogram of the
/// lines' principal axes in 5-degree bins, each bin summing the lines within
/// aligned_deg of its centre, refined by the doubled-angle mean of those.
Vec2 dominant_lines(const StrokeSet& set, const WaterStrokeOptions& o) {
  if (net_outweighs_lines(set, o)) return {0, 0};
  std::vector<std::pair<double, double>> lines;  // (angle in [0, pi), length)
  for (const SkeletalStroke& s : set.strokes) {
    if (!is_line(s, o)) continue;
    const Vec2 a = principal_axis(s.skeleton);
    double t = std::atan2(a.y, a.x);
    if (t < 0) t += M_PI;
    if (t >= M_PI) t -= M_PI;
    lines.emplace_back(t, s.length);
  }
  if (lines.empty()) return {0, 0};
  const double reach = o.aligned_deg * M_PI / 180.0;
  auto gap = [](double a, double b) {
    const double d = std::abs(a - b);
    return std::min(d, M_PI - d);
  };
  double best = 0, best_sum = -1;
  for (int bin = 0; bin < 36; ++bin) {
    const double c = bin * M_PI / 36;
    double sum = 0;
    for (const auto& [t, len] : lines)
      if (gap(t, c) <= reach) sum += len;
    if (sum > best_sum) best_sum = sum, best = c;
  }
  double c2 = 0, s2 = 0;
  for (const auto& [t, len] : lines)
    if (gap(t, best) <= reach) c2 += len * std::cos(2 * t), s2 += len * std::sin(2 * t);
  const double m = 0.5 * std::atan2(s2, c2);
  Vec2 axis(std::cos(m), std::sin(m));
  if (axis.x < 0 || (axis.x == 0 && axis.y < 0)) axis = axis * -1.0;
  return axis;
}

/// The flow direction given, or the painted lines' orientation when it
/// differs by more than min_direction_correction (see WaterStrokeOptions)
/// and no net outweighs them; unit, with the given sense.
Vec2 painted_direction(const StrokeSet& set, const Vec2& given, bool perpendicular,
                       const WaterStrokeOptions& o) {
  const Vec2 flow = normalized(given);
  if (o.min_direction_correction >= 90 || net_outweighs_lines(set, o)) return flow;
  const Vec2 typed = perpendicular ? perp(flow) : flow;  // the lines' orientation typed
  const double cos_aligned = std::cos(o.aligned_deg * M_PI / 180.0);
  // The lines within aligned_deg of the estimate; their mean axis is the
  // next estimate (three rounds: which lines count depends on it).
  Vec2 along = typed;
  for (int round = 0; round < 3; ++round) {
    double c2 = 0, s2 = 0;
    for (const SkeletalStroke& s : set.strokes) {
      if (!is_line(s, o)) continue;
      const Vec2 axis = principal_axis(s.skeleton);
      if (std::abs(dot(axis, along)) < cos_aligned) continue;
      const double a = 2 * std::atan2(axis.y, axis.x);
      c2 += s.length * std::cos(a);
      s2 += s.length * std::sin(a);
    }
    if (c2 == 0 && s2 == 0) break;
    const double m = 0.5 * std::atan2(s2, c2);
    const Vec2 axis(std::cos(m), std::sin(m));
    along = dot(axis, along) < 0 ? axis * -1.0 : axis;
  }
  // Lines that drifted out of reach of the typed direction do not count.
  if (std::abs(dot(along, typed)) < cos_aligned) return flow;
  const double off = std::acos(std::clamp(dot(along, typed), -1.0, 1.0)) * 180.0 / M_PI;
  if (off <= o.min_direction_correction) return flow;
  // Back from the lines' orientation to the flow (perp(perp(v)) = -v).
  return perpendicular ? perp(along) * -1.0 : along;
}

/// The contrast gain the strokes' density had (set.params "density"
/// gain_used), 1 where the set has none.
double extraction_gain(const StrokeSet& set) {
  const auto it = set.params.find("density");
  if (it == set.params.end() || !it->is_object()) return 1.0;
  const double g = it->value("gain_used", 1.0);
  return g >= 1 && g <= 2 ? g : 1.0;
}

/// Options of type T the strokes were extracted with: set.params[key] (its
/// option keys only; the figures extraction adds beside them, such as
/// gain_used or low_used, aside), with their lengths times params "scale" as
/// extract_strokes ran them (ExtractOptions::effective); the defaults where
/// the set has none or they do not read.
template <class T>
T extraction_options(const StrokeSet& set, const char* key) {
  T o;
  const auto it = set.params.find(key);
  if (it != set.params.end() && it->is_object()) {
    const nlohmann::json keys = options_to_json(o);
    nlohmann::json own = nlohmann::json::object();
    for (const auto& [k, v] : it->items())
      if (keys.contains(k)) own[k] = v;
    try {
      o = options_from_json(own, std::string("strokes.json params ") + key, o);
    } catch (const InputError&) {
      o = {};
    }
  }
  const auto sc = set.params.find("scale");
  const double s = sc != set.params.end() && sc->is_number() ? sc->get<double>() : 1.0;
  return s > 0 && s != 1 ? scaled_lengths(o, s) : o;
}

/// The segmentation the strokes were extracted with (extraction_options) and
/// its thresholds as used (set.params "segmentation" low_used / high_used),
/// so that the water's ink is the ink the strokes came from.
InkSegmentationOptions extraction_segmentation(const StrokeSet& set) {
  InkSegmentationOptions o = extraction_options<InkSegmentationOptions>(set, "segmentation");
  const auto it = set.params.find("segmentation");
  if (it == set.params.end() || !it->is_object()) return o;
  const double low = it->value("low_used", 0.0), high = it->value("high_used", 0.0);
  if (low > 0 && low < 1 && high > 0 && high < 1) o.low = low, o.high = high;
  return o;
}

/// A stroke rebuilt from its skeleton samples [a, b] (inclusive), with the
/// extraction's fit options.
SkeletalStroke stroke_piece(const SkeletalStroke& s, std::size_t a, std::size_t b, int id, int W,
                            int H, const SkeletalStrokeOptions& fit) {
  const Polyline skel(s.skeleton.begin() + a, s.skeleton.begin() + b + 1);
  const std::vector<double> width(s.width.begin() + a, s.width.begin() + b + 1);
  const std::vector<double> ink(s.ink.begin() + a, s.ink.begin() + b + 1);
  SkeletalStroke piece = fit_skeletal_stroke(skel, width, ink, s.dry_brush_ratio, W, H, fit);
  piece.id = id;
  return piece;
}

/// The traces the strokes were cut from: extraction cuts a trace where a
/// second stroke begins (split_at_steps), and the cut sample ends one piece
/// and starts the next, so pieces of one trace share an end point exactly.
/// Families over the strokes' indices, one per trace.
Families traces_of(const std::vector<SkeletalStroke>& strokes) {
  Families traces(strokes.size());
  std::map<std::pair<double, double>, int> ends;
  for (std::size_t k = 0; k < strokes.size(); ++k) {
    if (strokes[k].skeleton.empty()) continue;
    for (const Vec2& p : {strokes[k].skeleton.front(), strokes[k].skeleton.back()}) {
      const auto [it, added] =
          ends.emplace(std::pair<double, double>{p.x, p.y}, static_cast<int>(k));
      if (!added) traces.join(static_cast<int>(k), it->second);
    }
  }
  return traces;
}

}  // namespace

bool is_shape_mark(const SkeletalStroke& s, const WaterStrokeOptions& o) {
  const double aspect = s.mean_width > 0 ? s.length / s.mean_width : 0;
  const double straightness = s.length > 0 && !s.skeleton.empty()
                                  ? distance(s.skeleton.front(), s.skeleton.back()) / s.length
                                  : 0;
  return s.net_arc || s.length < o.min_length || aspect < o.min_aspect ||
         straightness < o.min_straightness;
}

WaterIdentification identify_water_strokes(const cv::Mat& painting, const cv::Mat& region,
                                           StrokeSet& set, const Vec2& given, bool perpendicular,
                                           const WaterStrokeOptions& o,
                                           const cv::Mat& water_override) {
  INKFLOW_CHECK_EQ(painting.type(), CV_8UC3);
  INKFLOW_CHECK(region.type() == CV_8UC1 && region.size() == painting.size());
  INKFLOW_CHECK(water_override.empty() ||
                (water_override.type() == CV_8UC1 && water_override.size() == painting.size()));
  const int W = painting.cols, H = painting.rows;
  WaterIdentification out;
  out.water = cv::Mat::zeros(H, W, CV_8U);
  out.ink = cv::Mat::zeros(H, W, CV_8U);
  out.features.resize(set.strokes.size());
  const Vec2 direction = painted_direction(set, given, perpendicular, o);
  out.direction = direction;
  out.lines = dominant_lines(set, o);
  const cv::Rect rb = cv::boundingRect(region);
  if (rb.empty()) return out;
  // Ink and its roughness in a crop round the region (with context for the paper).
  constexpr int kPad = 32;
  const cv::Rect work =
      cv::Rect(rb.x - kPad, rb.y - kPad, rb.width + 2 * kPad, rb.height + 2 * kPad) &
      cv::Rect(0, 0, W, H);
  InkDensity ink =
      compute_ink_density(painting(work), extraction_options<InkDensityOptions>(set, "density"));
  apply_contrast_gain(ink, extraction_gain(set));
  const InkSegmentation seg = segment_ink(ink.density, ink.noise, extraction_segmentation(set));
  seg.mask.copyTo(out.ink(work));
  cv::Mat masses(work.size(), CV_8U, cv::Scalar(0));
  for (const InkMass& m : set.obstacles) fill_polygon(masses, m.outline, 255, -work.tl());
  const cv::Mat reg = region(work);
  // A whirl's rings run across the flow and stand across it like objects,
  // but they are its water: neither rough ink nor objects.
  const WhirlRings rings = whirl_rings(set, work, masses, seg.mask, direction, o.max_eye_ink);
  cv::Mat rough = rough_ink(ink.density, seg.mask, direction, perpendicular, o.mask);
  rough.setTo(0, rings.ink);
  if (water_override.empty()) {
    cv::Mat est = estimate_water_mask(painting(work), ink.density, rough, masses, reg, o.mask);
    // Objects standing in the water (stakes, posts, trees, figures): ink
    // blobs not drawn along the flow are land, with a margin.
    const Vec2 t = normalized(perpendicular ? perp(direction) : direction);
    cv::Mat labels, stats, centroids;
    // (The whirl's rings taken out first: a stream line touching a ring is
    // not an object either.)
    const cv::Mat blobs = seg.mask & est & ~rings.ink;
    const int nb = cv::connectedComponentsWithStats(blobs, labels, stats, centroids, 8, CV_32S);
    const std::vector<Vec2> extent = component_extents(labels, nb, t);
    // (A net of touching arcs is one blob as tall as the water: it is the
    // water's texture, not an object, when most of the skeleton traced in it
    // is the net's arcs.)
    std::vector<int> net_px(nb, 0), line_px(nb, 0);
    for (const SkeletalStroke& s : set.strokes)
      for (const Vec2& p : s.skeleton) {
        const cv::Point q(cvRound(p.x) - work.x, cvRound(p.y) - work.y);
        if (q.x < 0 || q.y < 0 || q.x >= labels.cols || q.y >= labels.rows) continue;
        const int l = labels.at<int>(q);
        if (l > 0) ++(s.net_arc ? net_px : line_px)[l];
      }
    std::vector<uchar> object(nb, 0);
    for (int l = 1; l < nb; ++l)
      object[l] = stats.at<int>(l, cv::CC_STAT_AREA) >= o.object_min_area &&
                  extent[l].y >= o.object_across * extent[l].x && net_px[l] <= line_px[l];
    cv::Mat objects = kept_components(labels, object);
    const int m = static_cast<int>(std::lround(o.object_margin));
    cv::dilate(objects, objects,
               cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * m + 1, 2 * m + 1}));
    est.setTo(0, objects);
    est.copyTo(out.water(work));

  } else {
    out.water = water_override & region;
  }
  const cv::Mat water = out.water(work);
  cv::Mat lab;  // CIELAB, L in [0, 100]
  painting(work).convertTo(lab, CV_32FC3, 1.0 / 255);
  cv::GaussianBlur(lab, lab, {0, 0}, 1.5);
  cv::cvtColor(lab, lab, cv::COLOR_BGR2Lab);
  cv::Mat rough_off_masses = rough.clone();
  rough_off_masses.setTo(0, masses);
  const Vec2 flow = normalized(direction);
  const Vec2 along = perpendicular ? perp(flow) : flow;
  const double cos_aligned = std::cos(o.aligned_deg * M_PI / 180.0);
  const double cos_family = std::cos(o.family_deg * M_PI / 180.0);
  // Shape and place of every stroke (in the work crop's frame).
  const std::size_t n = set.strokes.size();
  std::vector<Sampled> samples(n);
  std::vector<char> candidate(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const SkeletalStroke& s = set.strokes[k];
    WaterStrokeFeatures& f = out.features[k];
    Polyline local = s.skeleton;
    for (Vec2& p : local) p -= Vec2(work.x, work.y);
    samples[k] = sample(local);
    const Sampled& sm = samples[k];
    f.length = s.length;
    f.aspect = s.mean_width > 0 ? s.length / s.mean_width : 0;
    f.straightness = s.length > 0 ? distance(s.skeleton.front(), s.skeleton.back()) / s.length : 0;
    int in = 0;
    for (const Vec2& p : sm.points) in += at_clamped(water, p) != 0;
    f.in_water = sm.points.empty() ? 0 : static_cast<double>(in) / sm.points.size();
    f.alignment = sm.points.size() >= 2 ? std::abs(dot(principal_axis(sm.points), along)) : 0;
    // (A broad wash band has a mass beside it as its land side, next rule:
    // the mass's ink is not clutter round it.)
    const bool wash = o.wash_width > 0 && s.mean_width >= o.wash_width;
    f.clutter = band_mean(wash ? rough_off_masses : rough, local, s.mean_width);
    // Water on both sides: a line with land (or the region's edge) close on
    // one side is a shore, roof or bank outline. A broad wash band laid
    // along a rock's foot has the rock on one side: for it the one side that
    // runs along an ink mass for at least half its length counts as water.
    {
      int left = 0, right = 0, left_mass = 0, right_mass = 0, total = 0;
      for (std::size_t i = 0; i < sm.points.size(); ++i) {
        const Vec2 nrm = perp(sm.tangents[i]);
        for (double d : {0.5 * s.mean_width + 5.0, 0.5 * s.mean_width + o.side_distance}) {
          const Vec2 l = sm.points[i] + nrm * d, r = sm.points[i] - nrm * d;
          const bool lw = at_clamped(water, l) != 0, rw = at_clamped(water, r) != 0;
          left += lw, right += rw;
          left_mass += !lw && at_clamped(masses, l) != 0;
          right_mass += !rw && at_clamped(masses, r) != 0;
          ++total;
        }
      }
      // (One side only: a band with the mass on both sides lies inside it.)
      if (wash && left_mass >= right_mass && 2 * left_mass >= total)
        left += left_mass;
      else if (wash && 2 * right_mass >= total)
        right += right_mass;
      // A band broader than the side test's reach is the water's own surface:
      // its better side decides.
      const bool broad = o.broad_band_width > 0 && s.mean_width >= o.broad_band_width;
      f.sides =
          total > 0
              ? static_cast<double>(broad ? std::max(left, right) : std::min(left, right)) / total
              : 0;
    }
    f.side_contrast = side_contrast(lab, seg.mask, sm, s.mean_width, o.side_distance);
    if (rings.ring[k]) {
      // A whirl's ring: its family is the other rings round the centre; it
      // curls and runs across the flow by nature.
      if (f.in_water < o.min_in_water) f.reason = "off the water";
    } else if (s.net_arc)
      f.reason = "an arc of a net (the net moves as a texture)";
    else if (f.length < o.min_length)
      f.reason = "short";
    else if (f.aspect < o.min_aspect)
      f.reason = "not elongated";
    else if (f.straightness < o.min_straightness)
      f.reason = "curled";
    else if (f.in_water < o.min_in_water)
      f.reason = "off the water";
    else if (f.clutter > o.max_clutter)
      f.reason = "in clutter";
    else if (f.sides < o.min_sides)
      f.reason = "a shore (land on one side)";
    else if (o.max_side_contrast > 0 && f.side_contrast > o.max_side_contrast)
      f.reason = "a boundary (unlike paper on its two sides)";
    candidate[k] = f.reason.empty();
  }
  // Families: near-parallel neighbours among the candidates (a grid of samples).
  const double cell = o.family_distance;
  const int gx = static_cast<int>(std::ceil(work.width / cell)) + 1;
  const int gy = static_cast<int>(std::ceil(work.height / cell)) + 1;
  std::vector<std::vector<std::pair<int, int>>> grid(static_cast<std::size_t>(gx) * gy);
  auto cell_of = [&](const Vec2& p) {
    const int cx = std::clamp(static_cast<int>(p.x / cell), 0, gx - 1);
    const int cy = std::clamp(static_cast<int>(p.y / cell), 0, gy - 1);
    return std::pair<int, int>{cx, cy};
  };
  for (std::size_t k = 0; k < n; ++k)
    if (candidate[k])
      for (std::size_t i = 0; i < samples[k].points.size(); ++i) {
        const auto [cx, cy] = cell_of(samples[k].points[i]);
        grid[static_cast<std::size_t>(cy) * gx + cx].emplace_back(static_cast<int>(k),
                                                                  static_cast<int>(i));
      }
  // Pieces of one cut trace are one line: no family of each other, and
  // judged together (below).
  Families traces = traces_of(set.strokes);
  std::vector<int> trace(n);
  for (std::size_t k = 0; k < n; ++k) trace[k] = traces.root(static_cast<int>(k));
  std::vector<std::pair<int, int>> backing;  // (stroke, the neighbour that backs it)
  std::vector<int> backed_samples(n, 0);
  for (std::size_t k = 0; k < n; ++k) {
    if (!candidate[k]) continue;
    const SkeletalStroke& s = set.strokes[k];
    const Sampled& sm = samples[k];
    const double reach = std::max(o.family_distance, o.family_widths * s.mean_width);
    const int rc = static_cast<int>(std::ceil(reach / cell));
    int backed = 0;
    for (std::size_t i = 0; i < sm.points.size(); ++i) {
      const Vec2 p = sm.points[i];
      const auto [cx, cy] = cell_of(p);
      bool found = false;
      for (int yy = std::max(0, cy - rc); yy <= std::min(gy - 1, cy + rc) && !found; ++yy)
        for (int xx = std::max(0, cx - rc); xx <= std::min(gx - 1, cx + rc) && !found; ++xx)
          for (const auto& [t, j] : grid[static_cast<std::size_t>(yy) * gx + xx]) {
            if (t == static_cast<int>(k) || trace[t] == trace[k]) continue;
            const Vec2 q = samples[t].points[j];
            const double d = distance(p, q);
            const double apart = 0.25 * (s.mean_width + set.strokes[t].mean_width);
            if (d > reach || d < apart) continue;
            // Beside it, not ahead in line with it (a broken line's pieces).
            const Vec2 off = q - p;
            const double across = std::abs(off.x * sm.tangents[i].y - off.y * sm.tangents[i].x);
            if (across < 0.5 * (s.mean_width + set.strokes[t].mean_width)) continue;
            if (std::abs(dot(sm.tangents[i], samples[t].tangents[j])) < cos_family) continue;
            found = true;
            if (backing.empty() || backing.back() != std::pair<int, int>(static_cast<int>(k), t))
              backing.emplace_back(static_cast<int>(k), t);
            break;
          }
      backed += found;
    }
    backed_samples[k] = backed;
  }
  // The pieces of one cut trace are judged as the line they were: their
  // family is the share of all their (candidates') samples that neighbours back.
  std::vector<double> trace_backed(n, 0), trace_samples(n, 0);
  for (std::size_t k = 0; k < n; ++k)
    if (candidate[k]) {
      trace_backed[trace[k]] += backed_samples[k];
      trace_samples[trace[k]] += samples[k].points.size();
    }
  for (std::size_t k = 0; k < n; ++k) {
    if (!candidate[k]) continue;
    const int r = trace[k];
    WaterStrokeFeatures& f = out.features[k];
    f.family = trace_samples[r] > 0 ? trace_backed[r] / trace_samples[r] : 0;
    if (rings.ring[k]) continue;  // the other rings are its family
    if (f.family < o.min_family)
      f.reason = "isolated";
    else if (f.alignment < cos_aligned && f.family < o.min_family_unaligned)
      f.reason = "across the flow";
  }
  // A family of one is none: a stroke backed only by neighbours that are
  // not water themselves (a spit's edge beside its shore lines) stays still.
  {
    std::vector<int> mates(n, 0);
    for (const auto& [a, b] : backing)
      if (out.features[a].reason.empty() && out.features[b].reason.empty()) ++mates[a], ++mates[b];
    for (std::size_t k = 0; k < n; ++k)
      if (out.features[k].reason.empty() && !rings.ring[k] && mates[k] == 0)
        out.features[k].reason = "isolated (its family is not water)";
  }
  auto water_now = [&](int k) { return out.features[k].reason.empty(); };
  // Water left blank takes no families from the land (blank_min_family):
  // the families are the water strokes linked by backing (union-find).
  {
    const NetStructure net = net_structure(painting(work), water, seg.mask, direction,
                                           perpendicular, o.net_sigma, o.net_margin);
    const double water_px = cv::countNonZero(water);
    const double ink_px = cv::countNonZero(seg.mask & water);
    const bool inked = water_px > 0 && ink_px > 0.02 * water_px;
    out.net = net.mean;
    out.ink_fraction = water_px > 0 ? ink_px / water_px : 0;
    // The ink (length x mean width x the share in the water) of the water
    // strokes, and of the lines the line tests turned down: long, elongated
    // and straight enough, but isolated, a shore, a boundary, across the
    // flow, in clutter or mostly off the water. A net's short marks and arcs
    // count for neither.
    double carried = 0, refused = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const WaterStrokeFeatures& f = out.features[k];
      const double ink = set.strokes[k].length * set.strokes[k].mean_width * f.in_water;
      if (f.reason.empty())
        carried += ink;
      else if (!set.strokes[k].net_arc && f.length >= o.min_length && f.aspect >= o.min_aspect &&
               f.straightness >= o.min_straightness)
        refused += ink;
    }
    out.stroke_cover = carried + refused > 0 ? carried / (carried + refused) : 1;
    // Much ink, and little of it the water's strokes: a marsh's strata.
    const bool strata =
        o.strata_ink > 0 && out.ink_fraction > o.strata_ink && out.stroke_cover < o.strata_cover;
    // The net round the strokes: a misty sky the estimate joins to the lake
    // dilutes the whole water's mean.
    out.net_near_strokes = net.mean;
    if (o.net_local_sigma > 0 && !net.structure.empty()) {
      const cv::Mat local = local_net_structure(net, o.net_local_sigma);
      double sum = 0;
      std::size_t count = 0;
      for (std::size_t k = 0; k < n; ++k) {
        double own = 0;
        for (const Vec2& p : samples[k].points) own += at_clamped<float>(local, p);
        if (!samples[k].points.empty()) out.features[k].net_local = own / samples[k].points.size();
        if (out.features[k].reason.empty()) sum += own, count += samples[k].points.size();
      }
      if (count > 0) out.net_near_strokes = sum / count;
    }
    out.painted =
        inked && !strata && (net.mean >= o.net_structure || out.net_near_strokes >= o.net_near_min);
    // On a net too faint to split, the few lines told water among many
    // refused are a bank's strata and reed lines, not its ripples.
    if (out.painted && o.net_line_cover > 0 && out.ink_fraction <= o.strata_ink &&
        out.stroke_cover < o.net_line_cover)
      for (std::size_t k = 0; k < n; ++k)
        if (water_now(static_cast<int>(k)) && !rings.ring[k])
          out.features[k].reason = "a bank's strata on a faint net (the net moves as a texture)";
    if (!out.painted && std::max(o.blank_min_family, o.blank_min_rings) > 1) {
      Families fam(n);
      for (const auto& [a, b] : backing)
        if (water_now(a) && water_now(b)) fam.join(a, b);
      std::vector<int> first_ring;  // a whirl's rings are one family
      for (std::size_t k = 0; k < n; ++k) {
        const int w = rings.whirl[k];
        if (w < 0 || !water_now(static_cast<int>(k))) continue;
        if (w >= static_cast<int>(first_ring.size())) first_ring.resize(w + 1, -1);
        if (first_ring[w] < 0)
          first_ring[w] = static_cast<int>(k);
        else
          fam.join(static_cast<int>(k), first_ring[w]);
      }
      // Its size, and whether a line of it reaches the land (a sandbar's or
      // bank's edge runs on into it): the region's ground that is not water,
      // not the region's edge, where the user's rectangle cuts the water.
      cv::Mat land_distance;
      const cv::Mat land = reg & ~water;
      cv::distanceTransform(~land, land_distance, cv::DIST_L2, cv::DIST_MASK_5);
      std::vector<int> size(n, 0), ring_count(n, 0);
      std::vector<char> ashore(n, 0);
      std::set<std::pair<int, int>> counted;  // (family, trace): a cut line counts once
      for (std::size_t k = 0; k < n; ++k) {
        if (!water_now(static_cast<int>(k))) continue;
        const int r = fam.root(static_cast<int>(k));
        size[r] += counted.emplace(r, trace[k]).second;
        ring_count[r] += rings.ring[k];
        for (const Vec2& p : samples[k].points)
          if (at_clamped<float>(land_distance, p) <= o.blank_reach) ashore[r] = 1;
      }
      for (std::size_t k = 0; k < n; ++k) {
        const int r = fam.root(static_cast<int>(k));
        if (!water_now(static_cast<int>(k))) continue;
        if (rings.ring[k] ? ring_count[r] < o.blank_min_rings
                          : ashore[r] && size[r] < o.blank_min_family)
          out.features[k].reason = rings.ring[k] ? "a whirl of too few rings on water left blank"
                                                 : "a family reaching the land on water left blank";
      }
    }
  }
  // A boat's lines are no ripples (boat_max_family): a small family that
  // reaches an island in the water (a boat's cabin or figures).
  if (o.boat_max_family > 0) {
    const Vec2 t = normalized(perpendicular ? perp(direction) : direction);
    cv::Mat islands = water_islands(reg, water, masses, t, o.boat_island_radius, o.object_across);
    if (cv::countNonZero(islands) > 0) {
      cv::Mat island_distance;
      cv::distanceTransform(~islands, island_distance, cv::DIST_L2, cv::DIST_MASK_5);
      Families fam(n);
      for (const auto& [a, b] : backing)
        if (water_now(a) && water_now(b)) fam.join(a, b);
      std::vector<int> size(n, 0);
      std::vector<char> reaches(n, 0);
      std::set<std::pair<int, int>> counted;  // (family, trace): a cut line counts once
      for (std::size_t k = 0; k < n; ++k) {
        if (!water_now(static_cast<int>(k)) || rings.ring[k]) continue;
        const int r = fam.root(static_cast<int>(k));
        size[r] += counted.emplace(r, trace[k]).second;
        for (const Vec2& p : samples[k].points)
          if (at_clamped<float>(island_distance, p) <= o.boat_reach) reaches[r] = 1;
      }
      for (std::size_t k = 0; k < n; ++k) {
        if (!water_now(static_cast<int>(k)) || rings.ring[k]) continue;
        const int r = fam.root(static_cast<int>(k));
        if (reaches[r] && size[r] <= o.boat_max_family)
          out.features[k].reason = "a boat's lines (a small family reaching an island)";
      }
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    WaterStrokeFeatures& f = out.features[k];
    f.water = f.reason.empty();
    set.strokes[k].water = f.water;
    out.water_strokes += f.water;
  }
  // Only the water moves: a water stroke's ends out of the water (farther
  // than its half width and trim_margin from it) are cut off and stay still.
  if (o.trim_margin >= 0) {
    cv::Mat outside;  // distance from the water, work frame
    cv::distanceTransform(~water, outside, cv::DIST_L2, cv::DIST_MASK_5);
    SkeletalStrokeOptions fit;
    if (set.params.contains("fit")) {
      try {  // as extracted; a file from another version falls back to the defaults
        fit = options_from_json<SkeletalStrokeOptions>(set.params["fit"], "strokes: params.fit");
        if (set.params.contains("scale") && set.params["scale"].is_number())
          fit = scaled_lengths(fit, set.params["scale"].get<double>());
      } catch (const InputError&) {
      }
    }
    int next_id = 0;
    for (const auto& s : set.strokes) next_id = std::max(next_id, s.id + 1);
    for (std::size_t k = 0; k < n; ++k) {
      if (!set.strokes[k].water || rings.ring[k]) continue;
      const SkeletalStroke s = set.strokes[k];
      const std::size_t m = s.skeleton.size();
      if (m < 3 || s.width.size() != m || s.ink.size() != m) continue;
      const double reach = 0.5 * s.mean_width + o.trim_margin;
      auto out_of_water = [&](std::size_t i) {
        return at_clamped<float>(outside, s.skeleton[i] - Vec2(work.x, work.y)) > reach;
      };
      std::size_t a = 0, b = m - 1;
      while (a < m && out_of_water(a)) ++a;
      while (b > a && out_of_water(b)) --b;
      if (a >= b) continue;
      std::vector<double> arc(m, 0.0);
      for (std::size_t i = 1; i < m; ++i)
        arc[i] = arc[i - 1] + distance(s.skeleton[i - 1], s.skeleton[i]);
      const bool cut_head = a > 0 && arc[a] >= o.trim_min_length;
      const bool cut_tail = b + 1 < m && arc[m - 1] - arc[b] >= o.trim_min_length;
      if (!cut_head && !cut_tail) continue;
      const std::size_t lo = cut_head ? a : 0, hi = cut_tail ? b : m - 1;
      if (arc[hi] - arc[lo] < o.min_length) continue;  // too little water left: leave it
      SkeletalStroke kept = stroke_piece(s, lo, hi, s.id, W, H, fit);
      kept.water = true;
      set.strokes[k] = std::move(kept);
      for (const auto& [from, to] : {std::pair{std::size_t{0}, lo}, std::pair{hi, m - 1}}) {
        if (to <= from) continue;
        SkeletalStroke end = stroke_piece(s, from, to, next_id++, W, H, fit);
        end.water = false;
        set.strokes.push_back(std::move(end));
        WaterStrokeFeatures ef;
        ef.length = set.strokes.back().length;
        ef.reason = "out of the water (cut off a water stroke)";
        out.features.push_back(ef);
      }
    }
  }
  return out;
}

}  // namespace inkflow
