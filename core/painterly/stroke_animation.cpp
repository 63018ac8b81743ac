#include "core/painterly/stroke_animation.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <unordered_set>

#include "core/error.h"
#include "core/random_stream.h"

namespace inkflow {

namespace {

constexpr std::uint64_t kAnim = 0x616e696dULL;  // "anim"

Vec2 sample_dense(const cv::Mat& f, const Vec2& p) {
  const double x = std::clamp(p.x - 0.5, 0.0, f.cols - 1.0);
  const double y = std::clamp(p.y - 0.5, 0.0, f.rows - 1.0);
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const int x1 = std::min(x0 + 1, f.cols - 1), y1 = std::min(y0 + 1, f.rows - 1);
  const double fx = x - x0, fy = y - y0;
  const cv::Vec2f a = f.at<cv::Vec2f>(y0, x0), b = f.at<cv::Vec2f>(y0, x1);
  const cv::Vec2f c = f.at<cv::Vec2f>(y1, x0), d = f.at<cv::Vec2f>(y1, x1);
  Vec2 out;
  out.x = (1 - fy) * ((1 - fx) * a[0] + fx * b[0]) + fy * ((1 - fx) * c[0] + fx * d[0]);
  out.y = (1 - fy) * ((1 - fx) * a[1] + fx * b[1]) + fy * ((1 - fx) * c[1] + fx * d[1]);
  return out;
}

int label_at(const cv::Mat& labels, const Vec2& p) {
  const int x = std::clamp(static_cast<int>(p.x), 0, labels.cols - 1);
  const int y = std::clamp(static_cast<int>(p.y), 0, labels.rows - 1);
  return labels.at<int>(y, x);
}

bool on_image(const cv::Mat& m, const Vec2& p) {
  return p.x >= 0 && p.y >= 0 && p.x < m.cols && p.y < m.rows;
}

/// n points along p at equal arc length (p has at least 2 points).
Polyline resample(const Polyline& p, int n) {
  std::vector<double> acc(p.size(), 0.0);
  for (std::size_t k = 1; k < p.size(); ++k) acc[k] = acc[k - 1] + norm(p[k] - p[k - 1]);
  Polyline out;
  std::size_t seg = 1;
  for (int i = 0; i < n; ++i) {
    const double t = acc.back() * i / (n - 1);
    while (seg + 1 < p.size() && acc[seg] < t) ++seg;
    const double len = acc[seg] - acc[seg - 1];
    const double f = len > 1e-12 ? (t - acc[seg - 1]) / len : 0.0;
    out.push_back(p[seg - 1] + f * (p[seg] - p[seg - 1]));
  }
  return out;
}

}  // namespace

Polyline relax_spine(const Polyline& old_spine, const Polyline& traced, double rate) {
  if (rate >= 1.0 || old_spine.size() < 2 || traced.size() < 2) return traced;
  const int n = static_cast<int>(std::max(old_spine.size(), traced.size()));
  Polyline a = resample(old_spine, n), b = resample(traced, n);
  // The spines may run either way along the stroke: pair the nearer ends.
  if (norm(a.front() - b.front()) + norm(a.back() - b.back()) >
      norm(a.front() - b.back()) + norm(a.back() - b.front()))
    std::reverse(b.begin(), b.end());
  for (int i = 0; i < n; ++i) a[i] = a[i] + rate * (b[i] - a[i]);
  return a;
}

Vec2 RegionMotion::at(const Vec2& p) const {
  if (grid.size() > 0) return grid.sample(p);
  if (!dense.empty()) return sample_dense(dense, p);
  return {0, 0};
}

StrokeAnimation::StrokeAnimation(std::vector<BrushStroke> strokes,
                                 const StrokeAnimationOptions& options, std::uint64_t seed)
    : o_(options), seed_(seed) {
  strokes_.reserve(strokes.size());
  for (BrushStroke& s : strokes) {
    AnimatedStroke a;
    a.base = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      a.base[k] = s.colour[k] - static_cast<float>(s.d_intensity) - s.d_colour[k];
    s.alpha = 1.0;
    a.stroke = std::move(s);
    a.id = next_id_++;
    strokes_.push_back(std::move(a));
  }
}

void StrokeAnimation::set_state(State st) {
  strokes_ = std::move(st.strokes);
  frame_ = st.frame;
  next_id_ = st.next_id;
}

std::vector<Vec2> StrokeAnimation::live_centres() const {
  std::vector<Vec2> out;
  for (const AnimatedStroke& a : strokes_)
    if (a.fade >= 0) out.push_back(a.stroke.centre);
  return out;
}

AnimatedStroke StrokeAnimation::new_stroke(const Vec2& centre, int region, const StrokeFrame& f,
                                           const cv::Vec3f& base) {
  AnimatedStroke a;
  a.id = next_id_++;
  RandomStream rng(stream_key(seed_, kAnim, a.id));
  a.stroke = draw_stroke(centre, region, f.styles[region], rng);
  a.base = base;
  set_base_colour(a.stroke, base);
  a.stroke.alpha = 0;  // raised to 1/K at the end of the frame
  a.stroke.age = 0;
  a.fade = +1;
  return a;
}

void StrokeAnimation::settle(const StrokeFrame& f) {
  const int regions = static_cast<int>(f.styles.size());
  for (int round = 0; round < o_.density.max_rounds; ++round) {
    std::vector<Vec2> centres;
    std::vector<double> ages;
    for (const AnimatedStroke& a : strokes_) centres.push_back(a.stroke.centre), ages.push_back(0);
    const DensityEdit edit = density_control(centres, ages, f.image.size(), o_.density);
    if (edit.removed.empty() && edit.inserted.empty()) return;
    std::vector<unsigned char> drop(strokes_.size(), 0);
    for (int r : edit.removed) drop[r] = 1;
    std::vector<AnimatedStroke> kept;
    for (std::size_t k = 0; k < strokes_.size(); ++k)
      if (!drop[k]) kept.push_back(std::move(strokes_[k]));
    RandomStream rng(stream_key(seed_, kAnim, 0x73746c65ULL /* "stle" */, round));
    strokes_ = std::move(kept);
    for (const Vec2& c : edit.inserted) {
      const int region = label_at(f.labels, c);
      if (region < 0 || region >= regions || f.fields[region].size() == 0) continue;
      AnimatedStroke a = new_stroke(c, region, f, image_colour(f.image, c));
      a.stroke.alpha = 1;
      a.fade = 0;
      a.stroke.spine = trace_spine(c, a.stroke.length, f.fields[region], f.labels, region,
                                   f.cleaned, f.styles[region], a.stroke.d_angle);
      const auto at = static_cast<std::size_t>(rng.integer(0, static_cast<int>(strokes_.size())));
      strokes_.insert(strokes_.begin() + static_cast<std::ptrdiff_t>(at), std::move(a));
    }
  }
}

StrokeFrameReport StrokeAnimation::step(const StrokeFrame& f) {
  INKFLOW_CHECK(f.image.type() == CV_8UC3 && f.labels.type() == CV_32SC1 &&
                f.cleaned.type() == CV_32FC1 && f.labels.size() == f.image.size() &&
                f.cleaned.size() == f.image.size());
  const std::size_t regions = f.styles.size();
  INKFLOW_CHECK(f.fields.size() == regions && f.motion.size() == regions &&
                f.recolour_ssd.size() == regions);
  ++frame_;
  StrokeFrameReport report;
  const double step_alpha = 1.0 / o_.fade_frames;

  // 1. Advection (RK2 midpoint, at most max_speed a frame); spines of strokes
  // that are not re-traced move with their centres.
  std::vector<unsigned char> moved(strokes_.size(), 0);
  cv::parallel_for_(cv::Range(0, static_cast<int>(strokes_.size())), [&](const cv::Range& r) {
    for (int k = r.start; k < r.end; ++k) {
      BrushStroke& s = strokes_[k].stroke;
      if (s.region < 0 || s.region >= static_cast<int>(regions)) continue;
      const RegionMotion& m = f.motion[s.region];
      if (!m.moving() || !on_image(f.image, s.centre)) continue;
      const Vec2 v1 = m.at(s.centre);
      Vec2 d = m.at(s.centre + 0.5 * v1);
      const double len = norm(d);
      if (len > o_.max_speed) d = d * (o_.max_speed / len);
      if (len < 1e-12) continue;
      s.centre = s.centre + d;
      for (Vec2& p : s.spine) p = p + d;
      moved[k] = 1;
    }
  });
  report.advected = static_cast<int>(std::count(moved.begin(), moved.end(), 1));
  std::unordered_set<std::uint64_t> moved_ids;
  for (std::size_t k = 0; k < strokes_.size(); ++k)
    if (moved[k]) moved_ids.insert(strokes_[k].id);

  // An unmoving region (a still's, with still_clip) was settled on the first
  // frame: it keeps its strokes, and none is born in it.
  auto held = [&](int region) { return o_.still_clip && !f.motion[region].moving(); };

  // 2. Off the image: fade out. Into another region: fade out, and a stroke
  // with the new region's values fades in at the same place, drawn right
  // after it.
  std::vector<AnimatedStroke> next;
  next.reserve(strokes_.size() + strokes_.size() / 16 + 16);
  std::vector<unsigned char> fresh;  // per next: made this frame
  fresh.reserve(next.capacity());
  for (AnimatedStroke& a : strokes_) {
    const bool alive = a.fade >= 0;
    if (alive && !on_image(f.image, a.stroke.centre)) {
      a.fade = -1;
      ++report.faded_out;
    }
    const int now = label_at(f.labels, a.stroke.centre);
    const bool crossed =
        a.fade >= 0 && now != a.stroke.region && now >= 0 && now < static_cast<int>(regions);
    if (crossed) {
      a.fade = -1;
      ++report.crossed;
    }
    next.push_back(std::move(a));
    fresh.push_back(0);
    if (crossed && !held(now)) {
      const Vec2 c = next.back().stroke.centre;
      next.push_back(new_stroke(c, now, f, image_colour(f.image, c)));
      fresh.push_back(1);
    }
  }

  // 3. Density control over the strokes that stay (drawing order = index order).
  std::vector<int> live;
  std::vector<Vec2> centres;
  std::vector<double> ages;
  for (std::size_t k = 0; k < next.size(); ++k)
    if (next[k].fade >= 0) {
      live.push_back(static_cast<int>(k));
      centres.push_back(next[k].stroke.centre);
      // A stroke whose region does not move counts as the oldest: of a
      // close pair it stays, so still regions keep their strokes.
      const int r = next[k].stroke.region;
      const bool still = r < 0 || r >= static_cast<int>(regions) || !f.motion[r].moving();
      ages.push_back(next[k].stroke.age + (still ? 1e9 : 0.0));
    }
  const DensityEdit edit = density_control(centres, ages, f.image.size(), o_.density);
  std::vector<unsigned char> drop(next.size(), 0);
  for (int r : edit.removed) {
    const int k = live[r];
    if (fresh[k])
      drop[k] = 1;  // never shown
    else
      next[k].fade = -1;
  }
  report.removed = static_cast<int>(edit.removed.size());
  std::vector<AnimatedStroke> born;
  born.reserve(edit.inserted.size());
  for (std::size_t i = 0; i < edit.inserted.size(); ++i) {
    const Vec2 c = edit.inserted[i];
    int region = label_at(f.labels, c);
    if (region < 0 || region >= static_cast<int>(regions)) continue;
    if (held(region)) continue;
    cv::Vec3f base = image_colour(f.image, c);
    if (o_.mode == "warp") {
      // Fluid warping: the mean of the triangle's strokes' colours.
      cv::Vec3f sum(0, 0, 0);
      int n = 0;
      for (int t : edit.from[i])
        if (t >= 0) sum += next[live[t]].base, ++n;
      if (n > 0) base = sum * (1.0f / n);
    }
    born.push_back(new_stroke(c, region, f, base));
  }
  report.inserted = static_cast<int>(born.size());

  // New strokes go to seeded places in the drawing order.
  {
    std::vector<AnimatedStroke> kept;
    std::vector<unsigned char> kept_fresh;
    kept.reserve(next.size());
    for (std::size_t k = 0; k < next.size(); ++k)
      if (!drop[k]) kept.push_back(std::move(next[k])), kept_fresh.push_back(fresh[k]);
    RandomStream rng(stream_key(seed_, kAnim, 0x706c6163ULL /* "plac" */, frame_));
    std::vector<std::pair<std::size_t, std::size_t>> at;  // (place, born index)
    for (std::size_t i = 0; i < born.size(); ++i)
      at.push_back({static_cast<std::size_t>(rng.integer(0, static_cast<int>(kept.size()))), i});
    std::stable_sort(at.begin(), at.end());
    next.clear();
    fresh.clear();
    std::size_t b = 0;
    for (std::size_t k = 0; k <= kept.size(); ++k) {
      while (b < at.size() && at[b].first == k) {
        next.push_back(std::move(born[at[b].second]));
        fresh.push_back(1);
        ++b;
      }
      if (k < kept.size()) next.push_back(std::move(kept[k])), fresh.push_back(kept_fresh[k]);
    }
  }

  // 4. Colour coherence, 5. spines (of the strokes that moved), 6. fades and ages.
  std::vector<unsigned char> recoloured(next.size(), 0), moved_now(next.size(), 0);
  for (std::size_t k = 0; k < next.size(); ++k) moved_now[k] = moved_ids.count(next[k].id) ? 1 : 0;
  cv::parallel_for_(cv::Range(0, static_cast<int>(next.size())), [&](const cv::Range& r) {
    for (int k = r.start; k < r.end; ++k) {
      AnimatedStroke& a = next[k];
      BrushStroke& s = a.stroke;
      const bool alive = a.fade >= 0;
      if (alive && !fresh[k]) {
        const double thr = f.recolour_ssd[s.region];
        if (thr > 0) {
          const cv::Vec3f img = image_colour(f.image, s.centre);
          const cv::Vec3f d = a.base - img;
          if (d.dot(d) > thr) {
            a.base = img;
            set_base_colour(s, img);
            recoloured[k] = 1;
          }
        }
      }
      const bool has_field =
          s.region >= 0 && s.region < static_cast<int>(regions) && f.fields[s.region].size() > 0;
      if (alive && has_field && (fresh[k] || (moved_now[k] && o_.retrace))) {
        Polyline traced = trace_spine(s.centre, s.length, f.fields[s.region], f.labels, s.region,
                                      f.cleaned, f.styles[s.region], s.d_angle);
        s.spine = fresh[k] ? std::move(traced) : relax_spine(s.spine, traced, o_.spine_relax);
      }
      if (fresh[k]) {
        s.alpha = std::min(1.0, step_alpha);
        if (s.alpha >= 1.0) a.fade = 0;
      } else if (a.fade > 0) {
        s.alpha = std::min(1.0, s.alpha + step_alpha);
        if (s.alpha >= 1.0) a.fade = 0;
      } else if (a.fade < 0) {
        s.alpha = std::max(0.0, s.alpha - step_alpha);
      }
      if (!fresh[k]) s.age += 1;
    }
  });
  report.recoloured = static_cast<int>(std::count(recoloured.begin(), recoloured.end(), 1));
  strokes_.clear();
  for (AnimatedStroke& a : next)
    if (a.stroke.alpha > 0) strokes_.push_back(std::move(a));
  return report;
}

cv::Mat warp_along_flow(const cv::Mat& image, const cv::Mat& flow) {
  INKFLOW_CHECK(flow.type() == CV_32FC2 && flow.size() == image.size());
  cv::Mat map(flow.size(), CV_32FC2);
  for (int y = 0; y < flow.rows; ++y) {
    const cv::Vec2f* fr = flow.ptr<cv::Vec2f>(y);
    cv::Vec2f* m = map.ptr<cv::Vec2f>(y);
    for (int x = 0; x < flow.cols; ++x) m[x] = {x - fr[x][0], y - fr[x][1]};
  }
  cv::Mat out;
  cv::remap(image, out, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return out;
}

cv::Mat dense_flow(const cv::Mat& labels, const std::vector<const FlowGrid*>& grids) {
  INKFLOW_CHECK(labels.type() == CV_32SC1);
  cv::Mat out(labels.size(), CV_32FC2, cv::Scalar(0, 0));
  cv::parallel_for_(cv::Range(0, labels.rows), [&](const cv::Range& r) {
    for (int y = r.start; y < r.end; ++y) {
      const int* l = labels.ptr<int>(y);
      cv::Vec2f* o = out.ptr<cv::Vec2f>(y);
      for (int x = 0; x < labels.cols; ++x) {
        const int k = l[x];
        if (k < 0 || k >= static_cast<int>(grids.size()) || !grids[k] || grids[k]->size() == 0)
          continue;
        const Vec2 v = grids[k]->sample({x + 0.5, y + 0.5});
        o[x] = {static_cast<float>(v.x), static_cast<float>(v.y)};
      }
    }
  });
  return out;
}

}  // namespace inkflow
