#include "core/animation/stroke_timeline.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "core/animation/snake_advection.h"
#include "core/error.h"
#include "core/random_stream.h"
#include "core/skeletal_deform.h"

namespace inkflow {

namespace {

/// The flow path with its control points replaced (same knots and degree).
Polyline flow_polyline(const BSpline& path, const Polyline& control) {
  BSpline b = path;
  b.control_points = control;
  return b.sample(std::max<int>(8, static_cast<int>(control.size()) * 8));
}

/// Purposes of the timeline's random streams (core/random_stream.h).
enum StreamPurpose : std::uint64_t {
  kGroupClock = 1,
  kDecorationJitter = 2,
  kStrokePhase = 3,
  kRipplePhase = 4,
  kWhirlSwap = 5,
  kWhirlSwapDirection = 6,
};

/// A deterministic uniform number in [0, 1) of the stream (seed, purpose, ids...).
template <class... Ids>
double hash01(std::uint64_t seed, StreamPurpose purpose, Ids... ids) {
  return key_uniform(stream_key(seed, purpose, static_cast<std::uint64_t>(ids)...));
}

/// A period fitted to the loop: the loop holds a whole number of them.
double fit_to_loop(double period, int loop) {
  if (loop <= 0) return period;
  return loop / std::max(1.0, std::floor(loop / period));
}

/// The gain on the alpha: a * (1 + (g - 1) * a), clamped to 1; faint ink
/// (where a stroke appears) is not boosted, so appearing never jumps.
double boosted(double a, double g) {
  return std::min(1.0, a * (1.0 + (g - 1.0) * a));
}

double smoothstep(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3 - 2 * u);
}

}  // namespace

double StrokeTimeline::Ripples::radius_at(double age) const {
  if (age <= 0) return 0;
  const auto it = std::upper_bound(time.begin(), time.end(), age);
  if (it == time.end()) return static_cast<double>(time.size() - 1);
  const std::size_t r = static_cast<std::size_t>(it - time.begin()) - 1;
  const double span = time[r + 1] - time[r];
  return r + (span > 0 ? (age - time[r]) / span : 0.0);
}

StrokeTimeline::StrokeTimeline(const std::vector<SkeletalStroke>& strokes,
                               const PatternGroups& groups, const FlowGrid& field,
                               const std::vector<unsigned char>& blocked,
                               const std::vector<CirculatingRegion>& regions,
                               const TimelineOptions& o)
    : strokes_(strokes), o_(o), state_(strokes.size()) {
  INKFLOW_CHECK_EQ(groups.group_of.size(), strokes.size());
  INKFLOW_CHECK_GE(o.max_instances, 2);
  destined_ = inkflow::destined_regions(strokes, groups, field, blocked, o.destined);
  auto common = [&](int k, double life) {
    State& st = state_[k];
    const auto& s = strokes[k];
    st.life = fit_to_loop(life, o.loop_frames);
    st.fade_scale = st.life / fade_cycle(s, o.fading);
    st.splits = fading_splits(s, o.fading);
    st.arc = cumulative_arc_length(s.skeleton);
    // The life time at which the middle of the skeleton is at full ink.
    const std::size_t mid = s.skeleton.size() / 2;
    double best = -1;
    for (double t = 0; t < st.life; t += 0.5) {
      const double a = raw_alpha(k, t)[mid];
      if (a > best) best = a, st.centre = t;
    }
  };
  // Streaming strokes: the group's clock, destined regions, tracks.
  for (std::size_t g = 0; g < groups.groups.size(); ++g) {
    const StrokeGroup& grp = groups.groups[g];
    const double clock = hash01(o.seed, kGroupClock, g) * 1000.0;
    const DestinedRegion& dr = destined_[g];
    const DestinedRegion* next = dr.successor >= 0 ? &destined_[dr.successor] : nullptr;
    const auto inside = [&dr, next](const Vec2& p) {
      return dr.contains(p) || (next && next->contains(p));
    };
    for (int k : grp.members()) {
      const auto& s = strokes[k];
      if (s.flow_path.control_points.size() < 2 || s.skeleton.size() < 2) continue;
      State& st = state_[k];
      common(k, std::max(fade_cycle(s, o.fading), fade_cycle(strokes[grp.main], o.fading)));
      // Orientation: the flow path runs downstream; the skeleton follows it.
      Polyline control = s.flow_path.control_points;
      BSpline path = s.flow_path;
      if (orient_downstream(control, field).front() != control.front()) {
        std::reverse(path.control_points.begin(), path.control_points.end());
        std::vector<double> knots(path.knots.size());
        const double a = path.knots.front(), b = path.knots.back();
        for (std::size_t q = 0; q < knots.size(); ++q)
          knots[q] = a + b - path.knots[path.knots.size() - 1 - q];
        path.knots = knots;
        control = path.control_points;
      }
      st.path = path;
      st.skeletal = skeletal_coordinates(s.skeleton, flow_polyline(path, control));
      st.track = build_stroke_track(control, field, blocked, o.track, inside);
      const double span = st.track.t_max() - st.track.t_min();
      if (span < o.min_track_fraction * st.life) continue;  // stays still
      st.motion = StrokeMotion::kStream;
      // Keep the life inside the track where it fits: time along the track is
      // tau = t - centre for life time t in [0, life).
      const double lo = st.life - st.track.t_max(), hi = -st.track.t_min();
      st.centre = lo <= hi ? std::clamp(st.centre, lo, hi) : 0.5 * (lo + hi);
      choose_instances(k);
      // Main and transition strokes run on the group's clock; decorations off it.
      const bool decoration =
          std::find(grp.decoration.begin(), grp.decoration.end(), k) != grp.decoration.end();
      st.phase = clock;
      if (decoration)
        st.phase += o.decoration_jitter * (2 * hash01(o.seed, kDecorationJitter, k) - 1) * st.life /
                    st.instances;
    }
  }
  // Circulating groups: whirls along closed tracks, ripples outward.
  closed_.resize(groups.circulating.size());
  for (std::size_t c = 0; c < groups.circulating.size(); ++c) {
    const CirculatingGroup& cg = groups.circulating[c];
    if (cg.region < 0 || cg.region >= static_cast<int>(regions.size()) || cg.strokes.empty())
      continue;
    const CirculatingRegion& region = regions[cg.region];
    if (!cg.ripples) {
      std::vector<Vec2> through;
      for (int k : cg.strokes)
        if (!strokes[k].skeleton.empty())
          through.push_back(strokes[k].skeleton[strokes[k].skeleton.size() / 2]);
      closed_[c] = whirl_tracks(field, region, o.whirl, through);
      const auto& tracks = closed_[c];
      if (tracks.empty()) continue;
      for (int k : cg.strokes) {
        const auto& s = strokes[k];
        if (s.skeleton.size() < 2) continue;
        State& st = state_[k];
        st.cgroup = static_cast<int>(c);
        double best = 1e30;
        for (std::size_t j = 0; j < tracks.size(); ++j) {
          double d = 0;
          for (const Vec2& p : s.skeleton)
            d += std::abs(distance(p, region.centre) - tracks[j].radius);
          if (d < best) best = d, st.home = static_cast<int>(j);
        }
        const ClosedTrack& home = tracks[st.home];
        const double sa = home.project(s.skeleton.front()), sb = home.project(s.skeleton.back());
        const double ahead = wrap_into_period(sb - sa, home.length);
        const bool forward = ahead <= 0.5 * home.length;
        const Vec2 head = forward ? s.skeleton.back() : s.skeleton.front();
        st.section = std::max(2.0, forward ? ahead : home.length - ahead);
        st.head_on.resize(tracks.size());
        for (std::size_t j = 0; j < tracks.size(); ++j) st.head_on[j] = tracks[j].project(head);
        st.section_points = std::max<int>(8, static_cast<int>(s.skeleton.size()));
        st.skeletal = skeletal_coordinates(
            s.skeleton, home.section(st.head_on[st.home], st.section, st.section_points));
        // Only strokes that lie along their track circulate: a stroke far off
        // it, or longer than half of it, stays where it was painted.
        double off = 0;
        for (const Vec2& c : st.skeletal) off += std::abs(c.y);
        off /= st.skeletal.size();
        if (off > o.whirl.max_offset || st.section > 0.5 * home.length) {
          st.cgroup = -1, st.home = -1;
          continue;
        }
        common(k, fade_cycle(s, o.fading));
        st.motion = StrokeMotion::kWhirl;
        choose_instances(k);
        st.phase = hash01(o.seed, kStrokePhase, k) * st.life;
      }
      continue;
    }
    // Ripples: radial travel time from the centre.
    Ripples rp;
    rp.centre = region.centre;
    for (int k : cg.strokes) {
      if (strokes[k].skeleton.empty()) continue;
      double r = 0;
      for (const Vec2& p : strokes[k].skeleton) r += distance(p, region.centre);
      rp.strokes.push_back(k);
      rp.radii.push_back(r / strokes[k].skeleton.size());
    }
    if (rp.strokes.empty()) continue;
    const double outer = std::max(region.radius, rp.radii.back());
    const int rmax = static_cast<int>(std::ceil(2 * outer)) + 2;
    rp.time.assign(1, 0.0);
    for (int r = 0; r < rmax; ++r) {
      double v = 0;
      for (int d = 0; d < 16; ++d) {
        const Vec2 e{std::cos(d * M_PI / 8), std::sin(d * M_PI / 8)};
        v += std::max(0.0, dot(field.sample(rp.centre + e * (r + 0.5)), e));
      }
      rp.time.push_back(rp.time.back() + 1.0 / std::max(0.02, v / 16));
    }
    auto time_at = [&rp](double r) {
      const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(r), rp.time.size() - 2);
      return rp.time[i] + (rp.time[i + 1] - rp.time[i]) * (r - i);
    };
    // Stages at least ripple_fade_frames apart in time, so no blend pops.
    Ripples stages = rp;
    stages.strokes = {rp.strokes[0]}, stages.radii = {rp.radii[0]};
    for (std::size_t i = 1; i < rp.strokes.size(); ++i)
      if (time_at(rp.radii[i]) - time_at(stages.radii.back()) >= o.ripple_fade_frames)
        stages.strokes.push_back(rp.strokes[i]), stages.radii.push_back(rp.radii[i]);
    const double t0 = time_at(stages.radii.front()), t1 = time_at(stages.radii.back());
    stages.fade_in = std::max(o.ripple_fade_frames, t0);
    stages.fade_out_start = std::max(t1, stages.fade_in);
    stages.life = std::max(time_at(outer), stages.fade_out_start + o.ripple_fade_frames);
    const std::size_t n = stages.strokes.size();
    stages.spacing = std::max(4.0, n >= 2 ? (t1 - t0) / (n - 1) : 0.5 * stages.life);
    stages.spacing = fit_to_loop(stages.spacing, o.loop_frames);
    stages.phase = hash01(o.seed, kRipplePhase, c) * stages.spacing;
    for (std::size_t i = 0; i < rp.strokes.size(); ++i) {
      State& st = state_[rp.strokes[i]];
      st.motion = StrokeMotion::kRipple;
      st.cgroup = static_cast<int>(ripples_.size());
      st.rank = static_cast<int>(i);
      st.radius = rp.radii[i];
      st.life = stages.life;
      st.centre = time_at(rp.radii[i]);
    }
    ripples_.push_back(std::move(stages));
  }
}

std::vector<double> StrokeTimeline::raw_alpha(int k, double t) const {
  const State& st = state_[k];
  return stroke_alpha(strokes_[k], t / st.fade_scale, st.splits, st.arc, o_.fading);
}

double StrokeTimeline::edge(const State& st, double tau) const {
  if (st.motion != StrokeMotion::kStream || o_.edge_frames <= 0) return 1.0;
  return std::clamp(std::min(st.track.t_max() - tau, tau - st.track.t_min()) / o_.edge_frames, 0.0,
                    1.0);
}

void StrokeTimeline::choose_instances(int k) {
  State& st = state_[k];
  // Alpha (before the gain) at sampled life times.
  const int samples = std::clamp(static_cast<int>(st.life), 24, 160);
  std::vector<std::vector<double>> a(samples);
  std::vector<double> e(samples);
  for (int i = 0; i < samples; ++i) {
    const double t = (i + 0.5) * st.life / samples;
    a[i] = raw_alpha(k, t);
    e[i] = edge(st, t - st.centre);
  }
  // Mean summed alpha of n activations in flight with gain g (1 = the painting's ink).
  auto ink = [&](int n, double g) {
    double sum = 0;
    for (int i = 0; i < samples; ++i) {
      double m = 0;
      for (double v : a[i]) m += boosted(v, g);
      sum += e[i] * m / std::max<std::size_t>(1, a[i].size());
    }
    return n * sum / samples;
  };
  st.instances = o_.max_instances;
  st.gain = o_.max_gain;
  for (int n = 2; n <= o_.max_instances; ++n) {
    if (ink(n, o_.max_gain) < 1.0) continue;
    double lo = 0, hi = o_.max_gain;
    for (int it = 0; it < 40; ++it) {
      const double mid = 0.5 * (lo + hi);
      (ink(n, mid) < 1.0 ? lo : hi) = mid;
    }
    st.instances = n, st.gain = hi;
    break;
  }
  if (o_.loop_frames > 0) {
    // The activation spacing must divide the loop too.
    const double spacing = fit_to_loop(st.life / st.instances, o_.loop_frames);
    st.instances = std::max(2, static_cast<int>(std::lround(st.life / spacing)));
  }
}

Polyline StrokeTimeline::skeleton_at(int k, double tau, int track) const {
  const State& st = state_[k];
  if (st.motion == StrokeMotion::kStream)
    return deform_along(st.skeletal, flow_polyline(st.path, st.track.at(tau)));
  INKFLOW_CHECK(st.motion == StrokeMotion::kWhirl);
  const ClosedTrack& tr = closed_[st.cgroup][track];
  const double head = tr.arc_at_time(tr.time_at_arc(st.head_on[track]) + tau);
  return deform_along(st.skeletal, tr.section(head, st.section, st.section_points));
}

double StrokeTimeline::signed_offset(double frame) const {
  if (o_.loop_frames <= 0) return frame;
  const double x = wrap_into_period(frame, o_.loop_frames);
  return x > 0.5 * o_.loop_frames ? x - o_.loop_frames : x;
}

double StrokeTimeline::eased(double d) const {
  const double H = o_.hold_frames;
  if (H <= 0) return d;
  const double u = std::min(1.0, std::abs(d) / H);
  const double tau = H * (u * u * u - 0.5 * u * u * u * u) + std::max(0.0, std::abs(d) - H);
  return d < 0 ? -tau : tau;
}

double StrokeTimeline::hold(double frame) const {
  const double d = std::abs(signed_offset(frame));
  if (o_.loop_frames <= 0 && frame < 0) return 0.0;
  if (o_.hold_frames <= 0) return d < 0.5 ? 1.0 : 0.0;
  return std::clamp(1.0 - d / o_.hold_frames, 0.0, 1.0);
}

void StrokeTimeline::add_ripple_instances(const Ripples& r, double age, double weight,
                                          std::vector<StrokeInstance>& out) const {
  if (age < 0 || age >= r.life) return;
  const double radius = r.radius_at(age);
  double a = weight * std::clamp(age / r.fade_in, 0.0, 1.0);
  if (age > r.fade_out_start)
    a *= std::clamp(1.0 - (age - r.fade_out_start) / (r.life - r.fade_out_start), 0.0, 1.0);
  auto emit = [&](std::size_t i, double alpha) {
    if (alpha <= 1e-6) return;
    const int k = r.strokes[i];
    const double scale = std::max(0.15, radius / std::max(1e-6, r.radii[i]));
    StrokeInstance in;
    in.stroke = k;
    for (const Vec2& p : strokes_[k].skeleton)
      in.skeleton.push_back(r.centre + (p - r.centre) * scale);
    in.alpha.assign(in.skeleton.size(), std::min(1.0, alpha));
    out.push_back(std::move(in));
  };
  const std::size_t n = r.strokes.size();
  std::size_t i = 0;
  while (i + 1 < n && r.radii[i + 1] <= radius) ++i;
  if (radius < r.radii[0] || i + 1 == n) {
    emit(i, a);
    return;
  }
  const double w = smoothstep((radius - r.radii[i]) / (r.radii[i + 1] - r.radii[i]));
  emit(i, a * (1 - w));
  emit(i + 1, a * w);
}

std::vector<StrokeInstance> StrokeTimeline::at(double frame) const {
  std::vector<StrokeInstance> out;
  const double h = hold(frame), w = 1.0 - h;
  // Painted instances ease out of (and, looping, into) their places: their
  // speed along the track ramps from 0 at frame 0 to the field's by the end
  // of the hold (smoothstep), so they start still and never outrun the flow.
  const double d = eased(signed_offset(frame));
  auto visible = [](const StrokeInstance& in) {
    for (double a : in.alpha)
      if (a > 1e-6) return true;
    return false;
  };
  // Strokes are independent: evaluated in parallel, gathered in stroke order.
  auto one = [&](int k, std::vector<StrokeInstance>& out) {
    const State& st = state_[k];
    if (st.motion == StrokeMotion::kStill) return;
    // The painted instance: in its place at frame 0, moving on as it fades.
    if (h > 0) {
      StrokeInstance in;
      in.stroke = k;
      if (st.motion == StrokeMotion::kRipple) {
        const Ripples& r = ripples_[st.cgroup];
        const double scale = r.radius_at(st.centre + d) / std::max(1e-6, st.radius);
        for (const Vec2& p : strokes_[k].skeleton)
          in.skeleton.push_back(r.centre + (p - r.centre) * (d == 0 ? 1.0 : scale));
      } else {
        in.skeleton = d == 0 ? strokes_[k].skeleton : skeleton_at(k, d, st.home);
      }
      in.alpha.assign(in.skeleton.size(), h);
      out.push_back(std::move(in));
    }
    if (w <= 0 || st.motion == StrokeMotion::kRipple) return;
    // The scheduled activations alive at this frame.
    const double spacing = st.life / st.instances;
    const long n_lo = static_cast<long>(std::ceil((frame - st.life - st.phase) / spacing));
    const long n_hi = static_cast<long>(std::floor((frame - st.phase) / spacing));
    const long per_loop =
        o_.loop_frames > 0 ? std::max(1L, std::lround(o_.loop_frames / spacing)) : 0;
    for (long n = n_lo; n <= n_hi; ++n) {
      const double t = frame - (st.phase + n * spacing);
      if (t < 0 || t >= st.life) continue;
      const double tau = t - st.centre;
      int track = st.home;
      if (st.motion == StrokeMotion::kWhirl) {
        const long key = per_loop > 0 ? ((n % per_loop) + per_loop) % per_loop : n;
        const auto& tracks = closed_[st.cgroup];
        if (tracks.size() > 1 && hash01(o_.seed, kWhirlSwap, k, key) < o_.swap_probability) {
          const int step = hash01(o_.seed, kWhirlSwapDirection, k, key) < 0.5 ? -1 : 1;
          track = std::clamp(st.home + step, 0, static_cast<int>(tracks.size()) - 1);
          if (track == st.home) track = st.home - step;
        }
      }
      StrokeInstance in;
      in.stroke = k;
      in.skeleton = skeleton_at(k, tau, track);
      in.alpha = raw_alpha(k, t);
      const double e = edge(st, tau);
      for (double& a : in.alpha) a = w * e * boosted(a, st.gain);
      if (visible(in)) out.push_back(std::move(in));
    }
  };
  std::vector<std::vector<StrokeInstance>> per(state_.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, state_.size(), 8),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t k = r.begin(); k != r.end(); ++k)
                        one(static_cast<int>(k), per[k]);
                    });
  for (auto& v : per)
    for (auto& in : v) out.push_back(std::move(in));
  if (w > 0)
    for (const Ripples& r : ripples_) {
      const long n_lo = static_cast<long>(std::ceil((frame - r.life - r.phase) / r.spacing));
      const long n_hi = static_cast<long>(std::floor((frame - r.phase) / r.spacing));
      for (long n = n_lo; n <= n_hi; ++n)
        add_ripple_instances(r, frame - (r.phase + n * r.spacing), w, out);
    }
  return out;
}

}  // namespace inkflow
