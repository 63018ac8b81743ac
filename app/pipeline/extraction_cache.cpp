#include "app/pipeline/extraction_cache.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "core/stage_cache.h"

namespace inkflow::pipeline {

namespace {

// The entry: a stroke set's every field in native binary (doubles to the
// bit; strokes.json rounds), packed into one CV_8U row for StageCache.
class Packer {
 public:
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const unsigned char*>(&v);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  template <class T>
  void pods(const std::vector<T>& v) {
    pod(static_cast<std::uint64_t>(v.size()));
    for (const T& x : v) pod(x);
  }
  void text(const std::string& s) {
    pod(static_cast<std::uint64_t>(s.size()));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  void spline(const BSpline& s) {
    pod(s.degree);
    pods(s.knots);
    pods(s.control_points);
  }
  /// The bytes in rows of kRow (StageCache keeps matrices of up to 2^20
  /// rows and columns), after their count; the last row padded with zeros.
  cv::Mat mat() const {
    const std::uint64_t n = bytes_.size();
    const std::size_t total = sizeof(n) + bytes_.size();
    cv::Mat m = cv::Mat::zeros(static_cast<int>((total + kRow - 1) / kRow), kRow, CV_8UC1);
    std::memcpy(m.data, &n, sizeof(n));
    if (n > 0) std::memcpy(m.data + sizeof(n), bytes_.data(), bytes_.size());
    return m;
  }
  static constexpr int kRow = 4096;

 private:
  std::vector<unsigned char> bytes_;
};

class Unpacker {
 public:
  /// m: Packer::mat's matrix.
  explicit Unpacker(const cv::Mat& m) : p_(m.ptr()), end_(m.ptr() + m.total() * m.elemSize()) {
    const std::size_t n = count(1);  // the packed bytes, then the padding
    end_ = p_ + n;
  }
  template <class T>
  T pod() {
    T v;
    take(&v, sizeof(T));
    return v;
  }
  template <class T>
  std::vector<T> pods() {
    const auto n = count(sizeof(T));
    std::vector<T> v(n);
    if (n > 0) take(v.data(), n * sizeof(T));
    return v;
  }
  std::string text() {
    std::string s(count(1), '\0');
    if (!s.empty()) take(s.data(), s.size());
    return s;
  }
  BSpline spline() {
    BSpline s;
    s.degree = pod<int>();
    s.knots = pods<double>();
    s.control_points = pods<Vec2>();
    return s;
  }
  /// A count of items, each at least one byte: never more than the bytes left.
  std::size_t items() { return count(1); }
  bool done() const { return p_ == end_; }

 private:
  std::size_t count(std::size_t item) {
    const auto n = pod<std::uint64_t>();
    if (n > static_cast<std::uint64_t>(end_ - p_) / item) throw std::runtime_error("short entry");
    return static_cast<std::size_t>(n);
  }
  void take(void* out, std::size_t n) {
    if (static_cast<std::size_t>(end_ - p_) < n) throw std::runtime_error("short entry");
    std::memcpy(out, p_, n);
    p_ += n;
  }
  const unsigned char* p_;
  const unsigned char* end_;  // of the packed bytes
};

cv::Mat pack(const StrokeSet& set) {
  Packer w;
  w.pod(set.image_width);
  w.pod(set.image_height);
  w.text(set.painting);
  w.pods(set.regions);
  w.pod(static_cast<std::uint64_t>(set.polygons.size()));
  for (const Polyline& p : set.polygons) w.pods(p);
  w.pod(static_cast<std::uint64_t>(set.strokes.size()));
  for (const SkeletalStroke& s : set.strokes) {
    w.pod(s.id);
    w.pods(s.skeleton);
    w.pods(s.width);
    w.pods(s.ink);
    w.pods(s.connection_points);
    w.spline(s.skeleton_path);
    w.spline(s.flow_path);
    w.pods(s.flesh.vertices);
    w.pods(s.flesh.uv);
    w.pods(s.flesh.skeletal);
    w.pods(s.flesh.triangles);
    for (double v : {s.length, s.mean_width, s.ink_density, s.dry_brush_ratio,
                     s.oscillation.frequency, s.oscillation.magnitude, s.oscillation.waves})
      w.pod(v);
    w.pod(static_cast<unsigned char>(s.water));
    w.pod(static_cast<unsigned char>(s.net_arc));
  }
  w.pod(static_cast<std::uint64_t>(set.obstacles.size()));
  for (const InkMass& o : set.obstacles) {
    w.pod(o.id);
    w.pods(o.outline);
    w.pod(o.area);
    w.pod(o.max_width);
    w.pod(o.bounds);
  }
  w.text(set.params.dump());
  return w.mat();
}

/// The stroke set of an entry; throws on a short or malformed one.
StrokeSet unpack(const cv::Mat& m) {
  if (m.type() != CV_8UC1 || !m.isContinuous()) throw std::runtime_error("not an entry");
  Unpacker r(m);
  StrokeSet set;
  set.image_width = r.pod<int>();
  set.image_height = r.pod<int>();
  set.painting = r.text();
  set.regions = r.pods<Rect>();
  set.polygons.resize(r.items());
  for (Polyline& p : set.polygons) p = r.pods<Vec2>();
  set.strokes.resize(r.items());
  for (SkeletalStroke& s : set.strokes) {
    s.id = r.pod<int>();
    s.skeleton = r.pods<Vec2>();
    s.width = r.pods<double>();
    s.ink = r.pods<double>();
    s.connection_points = r.pods<int>();
    s.skeleton_path = r.spline();
    s.flow_path = r.spline();
    s.flesh.vertices = r.pods<Vec2>();
    s.flesh.uv = r.pods<Vec2>();
    s.flesh.skeletal = r.pods<Vec2>();
    s.flesh.triangles = r.pods<std::array<int, 3>>();
    for (double* v : {&s.length, &s.mean_width, &s.ink_density, &s.dry_brush_ratio,
                      &s.oscillation.frequency, &s.oscillation.magnitude, &s.oscillation.waves})
      *v = r.pod<double>();
    s.water = r.pod<unsigned char>() != 0;
    s.net_arc = r.pod<unsigned char>() != 0;
  }
  set.obstacles.resize(r.items());
  for (InkMass& o : set.obstacles) {
    o.id = r.pod<int>();
    o.outline = r.pods<Vec2>();
    o.area = r.pod<double>();
    o.max_width = r.pod<double>();
    o.bounds = r.pod<Rect>();
  }
  set.params = nlohmann::json::parse(r.text());  // throws on a bad entry
  if (!r.done()) throw std::runtime_error("long entry");
  return set;
}

}  // namespace

StrokeSet cached_extract_strokes(const cv::Mat& painting, const FlowRegions& regions,
                                 const ExtractOptions& options, ProgressSink* progress) {
  if (!stage_cache().enabled()) return extract_strokes(painting, regions, options, progress);
  CacheKey key("strokes-v1");
  key.add(std::string(extraction_source_hash())).add(painting);
  key.add(std::string("rects"));
  for (const Rect& r : regions.rects) key.add(&r, sizeof(r));
  key.add(std::string("polygons"));
  for (const Polyline& p : regions.polygons) key.add(p.data(), p.size() * sizeof(Vec2));
  key.add(options.to_json().dump());
  if (const auto entry = stage_cache().get(key)) {
    try {
      StrokeSet set = unpack(*entry);
      if (progress) progress->report("strokes from the cache", 1.0);
      return set;
    } catch (const std::exception&) {
      // A malformed entry is a miss: extract again and overwrite it.
    }
  }
  StrokeSet set = extract_strokes(painting, regions, options, progress);
  stage_cache().put(key, pack(set));
  return set;
}

}  // namespace inkflow::pipeline
