#include "app/pipeline/extraction_cache.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/stage_cache.h"

namespace inkflow::pipeline {

namespace {

// The entry: a stroke set's every field in native binary (doubles to the
// bit; strokes.json rounds), in rows of kRow bytes after the count (StageCache
// keeps matrices of up to 2^20 rows and columns). One field list, fields(),
// serves both directions: Packer writes what Unpacker reads back.
constexpr int kRow = 4096;

class Packer {
 public:
  template <class T>
  void io(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const unsigned char*>(&v);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  void io(const bool& b) { io(static_cast<unsigned char>(b)); }
  template <class T>
  void io(const std::vector<T>& v) {
    io(static_cast<std::uint64_t>(v.size()));
    for (const T& x : v) io(x);
  }
  void io(const std::string& s) {
    io(static_cast<std::uint64_t>(s.size()));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  void io(const nlohmann::json& j) { io(j.dump()); }
  /// A CV_8UC1 mask (or none): its size and the bytes of the box round its
  /// non-zero pixels (a water mask is a small part of a large scan).
  void io(const cv::Mat& m) {
    INKFLOW_CHECK(m.empty() || m.type() == CV_8UC1);
    const cv::Rect b = m.empty() ? cv::Rect() : cv::boundingRect(m);
    for (int v : {m.rows, m.cols, b.x, b.y, b.width, b.height}) io(static_cast<std::int32_t>(v));
    for (int y = b.y; y < b.y + b.height; ++y)
      bytes_.insert(bytes_.end(), m.ptr<uchar>(y) + b.x, m.ptr<uchar>(y) + b.x + b.width);
  }
  /// A list of structures, each through f.
  template <class T, class F>
  void items(const std::vector<T>& v, F&& f) {
    io(static_cast<std::uint64_t>(v.size()));
    for (const T& x : v) f(x);
  }
  cv::Mat mat() const {
    const std::uint64_t n = bytes_.size();
    const std::size_t total = sizeof(n) + bytes_.size();
    cv::Mat m = cv::Mat::zeros(static_cast<int>((total + kRow - 1) / kRow), kRow, CV_8UC1);
    std::memcpy(m.data, &n, sizeof(n));
    if (n > 0) std::memcpy(m.data + sizeof(n), bytes_.data(), bytes_.size());
    return m;
  }

 private:
  std::vector<unsigned char> bytes_;
};

class Unpacker {
 public:
  /// m: Packer::mat's matrix; throws on a short or malformed one.
  explicit Unpacker(const cv::Mat& m) : p_(m.ptr()), end_(m.ptr() + m.total() * m.elemSize()) {
    if (m.type() != CV_8UC1 || !m.isContinuous()) throw std::runtime_error("not an entry");
    const std::size_t n = count(1);  // the packed bytes, then the padding
    end_ = p_ + n;
  }
  template <class T>
  void io(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    take(&v, sizeof(T));
  }
  void io(bool& b) {
    unsigned char c = 0;
    io(c);
    b = c != 0;
  }
  template <class T>
  void io(std::vector<T>& v) {
    v.resize(count(sizeof(T)));
    for (T& x : v) io(x);
  }
  void io(std::string& s) {
    s.assign(count(1), '\0');
    if (!s.empty()) take(s.data(), s.size());
  }
  void io(nlohmann::json& j) {
    std::string text;
    io(text);
    j = nlohmann::json::parse(text);  // throws on a bad entry
  }
  void io(cv::Mat& m) {
    std::int32_t v[6];
    for (std::int32_t& x : v) io(x);
    const auto [rows, cols, x0, y0, w, h] = v;
    constexpr std::int32_t kMax = 1 << 20;
    if (rows < 0 || cols < 0 || rows > kMax || cols > kMax || x0 < 0 || y0 < 0 || w < 0 || h < 0 ||
        x0 + w > cols || y0 + h > rows)
      throw std::runtime_error("bad mask");
    if (rows == 0 || cols == 0) {
      m = cv::Mat();
      return;
    }
    m = cv::Mat::zeros(rows, cols, CV_8UC1);
    for (int y = y0; y < y0 + h; ++y) take(m.ptr<uchar>(y) + x0, static_cast<std::size_t>(w));
  }
  template <class T, class F>
  void items(std::vector<T>& v, F&& f) {
    v.resize(count(1));  // each at least one byte: never more than the bytes left
    for (T& x : v) f(x);
  }
  bool done() const { return p_ == end_; }

 private:
  std::size_t count(std::size_t item) {
    std::uint64_t n = 0;
    take(&n, sizeof(n));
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

/// Every field of a stroke set, in one order, through io (a Packer with a
/// const set, an Unpacker with one to fill).
template <class IO, class Set>
void fields(IO& io, Set& set) {
  io.io(set.image_width);
  io.io(set.image_height);
  io.io(set.painting);
  io.io(set.regions);
  io.items(set.polygons, [&](auto& p) { io.io(p); });
  io.items(set.strokes, [&](auto& s) {
    io.io(s.id);
    io.io(s.skeleton);
    io.io(s.width);
    io.io(s.ink);
    io.io(s.connection_points);
    for (auto* b : {&s.skeleton_path, &s.flow_path}) {
      io.io(b->degree);
      io.io(b->knots);
      io.io(b->control_points);
    }
    io.io(s.flesh.vertices);
    io.io(s.flesh.uv);
    io.io(s.flesh.skeletal);
    io.io(s.flesh.triangles);
    for (auto* v : {&s.length, &s.mean_width, &s.ink_density, &s.dry_brush_ratio,
                    &s.oscillation.frequency, &s.oscillation.magnitude, &s.oscillation.waves})
      io.io(*v);
    io.io(s.water);
    io.io(s.net_arc);
  });
  io.items(set.obstacles, [&](auto& o) {
    io.io(o.id);
    io.io(o.outline);
    io.io(o.area);
    io.io(o.max_width);
    io.io(o.bounds);
  });
  io.io(set.params);
}

/// A water entry's fields, in one order.
template <class IO, class Water>
void water_fields(IO& io, Water& w) {
  fields(io, w.strokes);
  io.io(w.water);
  io.io(w.ink);
  io.io(w.facts);
}

/// v's entry through its field list (fields or water_fields).
template <class T, class Fields>
cv::Mat pack_by(const T& v, Fields&& each) {
  Packer w;
  each(w, v);
  return w.mat();
}

/// The value of an entry, through the same field list; throws on a short or
/// malformed one.
template <class T, class Fields>
T unpack_by(const cv::Mat& m, Fields&& each) {
  Unpacker r(m);
  T v;
  each(r, v);
  if (!r.done()) throw std::runtime_error("long entry");
  return v;
}

constexpr auto kStrokeFields = [](auto& io, auto& set) { fields(io, set); };
constexpr auto kWaterFields = [](auto& io, auto& w) { water_fields(io, w); };

}  // namespace

CacheKey extraction_key(const std::string& stage, const cv::Mat& painting,
                        const FlowRegions& regions, const ExtractOptions& options) {
  CacheKey key(stage);
  key.add(std::string(extraction_source_hash())).add(painting);
  key.add(std::string("rects"));
  for (const Rect& r : regions.rects) key.add(&r, sizeof(r));
  key.add(std::string("polygons"));
  for (const Polyline& p : regions.polygons) key.add(p.data(), p.size() * sizeof(Vec2));
  key.add(options.to_json().dump());
  return key;
}

cv::Mat pack_water(const PackedWater& w) {
  return pack_by(w, kWaterFields);
}

PackedWater unpack_water(const cv::Mat& m) {
  return unpack_by<PackedWater>(m, kWaterFields);
}

StrokeSet cached_extract_strokes(const cv::Mat& painting, const FlowRegions& regions,
                                 const ExtractOptions& options, ProgressSink* progress) {
  if (!stage_cache().enabled()) return extract_strokes(painting, regions, options, progress);
  const CacheKey key = extraction_key("strokes-v1", painting, regions, options);
  if (const auto entry = stage_cache().get(key)) {
    try {
      StrokeSet set = unpack_by<StrokeSet>(*entry, kStrokeFields);
      if (progress) progress->report("strokes from the cache", 1.0);
      return set;
    } catch (const std::exception&) {
      // A malformed entry is a miss: extract again and overwrite it.
    }
  }
  StrokeSet set = extract_strokes(painting, regions, options, progress);
  stage_cache().put(key, pack_by(set, kStrokeFields));
  return set;
}

}  // namespace inkflow::pipeline
