#include "core/animation/stroke_timeline.h"

#include <algorithm>
#include <cmath>

#include "core/animation/snake_advection.h"
#include "core/error.h"
#include "core/skeletal_deform.h"

namespace inkflow {

nlohmann::json TimelineOptions::to_json() const {
  return {{"fading", fading.to_json()},
          {"track", {{"max_frames", track.max_frames}, {"min_speed", track.min_speed}}},
          {"hold_frames", hold_frames},
          {"edge_frames", edge_frames},
          {"loop_frames", loop_frames}};
}

namespace {

/// The flow path with its control points replaced (same knots and degree).
Polyline flow_polyline(const BSpline& path, const Polyline& control) {
  BSpline b = path;
  b.control_points = control;
  return b.sample(std::max<int>(8, static_cast<int>(control.size()) * 8));
}

}  // namespace

StrokeTimeline::StrokeTimeline(const std::vector<SkeletalStroke>& strokes,
                               const PatternGroups& groups, const FlowGrid& field,
                               const std::vector<unsigned char>& blocked, const TimelineOptions& o)
    : strokes_(strokes), o_(o), state_(strokes.size()) {
  INKFLOW_CHECK_EQ(groups.group_of.size(), strokes.size());
  for (std::size_t k = 0; k < strokes.size(); ++k) {
    const int g = groups.group_of[k];
    const auto& s = strokes[k];
    if (g < 0 || s.flow_path.control_points.size() < 2 || s.skeleton.size() < 2) continue;
    State& st = state_[k];
    st.animated = true;
    // The group moves as one: members take the main stroke's cycle.
    const auto& main = strokes[groups.groups[g].main];
    const double natural = fade_cycle(s, o.fading);
    double period = std::max(natural, fade_cycle(main, o.fading));
    if (o.loop_frames > 0)
      period = o.loop_frames / std::max(1.0, std::floor(o.loop_frames / period));
    st.period = period;
    st.fade_scale = period / natural;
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
    st.track = build_stroke_track(control, field, blocked, o.track);
    st.splits = fading_splits(s, o.fading);
    st.arc = cumulative_arc_length(s.skeleton);
    // The phase at which the middle of the skeleton is at full ink.
    const std::size_t mid = s.skeleton.size() / 2;
    double best = -1;
    for (double t = 0; t < natural; t += 0.5) {
      const double a = stroke_alpha(s, t, st.splits, st.arc, o.fading)[mid];
      if (a > best) best = a, st.t_mid = t * st.fade_scale;
    }
  }
}

StrokeInstance StrokeTimeline::make(int k, double phase, double hold, bool suppressed) const {
  const State& st = state_[k];
  const auto& s = strokes_[k];
  StrokeInstance in;
  in.stroke = k;
  const double tau = phase - st.t_mid;  // time along the track (0 = painted place)
  const Polyline control = st.track.at(tau);
  in.skeleton = deform_along(st.skeletal, flow_polyline(st.path, control));
  in.alpha = stroke_alpha(s, phase / st.fade_scale, st.splits, st.arc, o_.fading);
  // Fade near the ends of the track (obstacles, the region's edge).
  const double e =
      o_.edge_frames > 0
          ? std::clamp(std::min(st.track.t_max() - tau, tau - st.track.t_min()) / o_.edge_frames,
                       0.0, 1.0)
          : 1.0;
  for (auto& a : in.alpha) a = suppressed ? 0.0 : std::max(a * e, hold);
  return in;
}

std::vector<StrokeInstance> StrokeTimeline::at(double frame) const {
  std::vector<StrokeInstance> out;
  for (std::size_t k = 0; k < state_.size(); ++k) {
    const State& st = state_[k];
    if (!st.animated) continue;
    const bool first_cycle = o_.loop_frames <= 0 && frame < st.period;
    for (int inst = 0; inst < 2; ++inst) {
      const double offset = st.t_mid + inst * 0.5 * st.period;
      const double phase = std::fmod(frame + offset, st.period);
      double hold = 0;
      const bool suppressed = false;
      if (first_cycle && inst == 0)
        hold = o_.hold_frames > 0 ? std::clamp(1.0 - frame / o_.hold_frames, 0.0, 1.0) : 0.0;
      // Instance B was not painted: it fades in while A's hold fades out, so
      // frame 0 is the painting and the ink density holds from the start.
      double b_weight = 1.0;
      if (first_cycle && inst == 1 && o_.hold_frames > 0)
        b_weight = std::clamp(frame / o_.hold_frames, 0.0, 1.0);
      StrokeInstance in = make(static_cast<int>(k), phase, hold, suppressed);
      if (b_weight < 1.0)
        for (auto& a : in.alpha) a *= b_weight;
      bool visible = false;
      for (double a : in.alpha) visible |= a > 1e-6;
      if (visible) out.push_back(std::move(in));
    }
  }
  return out;
}

}  // namespace inkflow
