#include "stroke_extraction/stroke_splitting.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace inkflow {

namespace {

double median_of(std::vector<double> v) {
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m), v.end());
  return v[m];
}

/// Median of values[from, from + n) and whether that window is steady (the
/// mean absolute deviation from the median at most `steadiness` of it: one
/// sample off the level in a short window already breaks it).
struct Level {
  double median = 0;
  bool steady = false;
};

Level level(const std::vector<double>& values, int from, int n, double steadiness) {
  std::vector<double> w(values.begin() + from, values.begin() + from + n);
  Level l;
  l.median = median_of(w);
  double dev = 0;
  for (double x : w) dev += std::abs(x - l.median);
  l.steady = l.median > 0 && dev / n <= steadiness * l.median;
  return l;
}

/// log(max/min) of two positive levels over log(ratio): >= 1 is a step.
double step(const Level& a, const Level& b, double ratio) {
  if (ratio <= 1 || a.median <= 0 || b.median <= 0) return 0;
  return std::abs(std::log(b.median / a.median)) / std::log(ratio);
}

StrokeProfile piece(const StrokeProfile& p, int from, int to) {  // samples [from, to]
  StrokeProfile out;
  out.centre.assign(p.centre.begin() + from, p.centre.begin() + to + 1);
  out.width.assign(p.width.begin() + from, p.width.begin() + to + 1);
  out.ink.assign(p.ink.begin() + from, p.ink.begin() + to + 1);
  out.dry_brush_ratio = p.dry_brush_ratio;
  return out;
}

}  // namespace

std::vector<StrokeProfile> split_at_steps(const StrokeProfile& profile, double spacing,
                                          const StrokeSplitOptions& o) {
  INKFLOW_CHECK(spacing > 0);
  INKFLOW_CHECK(profile.width.size() == profile.centre.size() &&
                profile.ink.size() == profile.centre.size());
  const int n = static_cast<int>(profile.centre.size());
  const auto samples = [&](double px) { return static_cast<int>(std::lround(px / spacing)); };
  const int L = std::max(2, samples(o.window));
  const int G = samples(o.gap);
  const int margin = samples(o.end_margin);
  const int min_piece = std::max(L, samples(o.min_piece));
  if ((o.ink_ratio <= 1 && o.width_ratio <= 1) || n < 2 * (L + margin) + G + 1) return {profile};
  // Step strength at each sample i: the windows [i - L, i) and [i + G, i + G + L).
  std::vector<double> score(n, 0.0);
  for (int i = L + margin; i + G + L + margin < n; ++i) {
    const Level ia = level(profile.ink, i - L, L, o.steadiness);
    const Level ib = level(profile.ink, i + G, L, o.steadiness);
    if (!ia.steady || !ib.steady) continue;  // a drying or pressed brush, not a new stroke
    double s = step(ia, ib, o.ink_ratio);
    const Level wa = level(profile.width, i - L, L, o.steadiness);
    const Level wb = level(profile.width, i + G, L, o.steadiness);
    if (wa.steady && wb.steady) s = std::max(s, step(wa, wb, o.width_ratio));
    if (s >= 1) score[i] = s;
  }
  // One cut per run of steps: in the middle of the gap, at the middle of the
  // samples where the step is (within 5 %) at its strongest.
  std::vector<int> cuts;
  for (int i = 0; i < n;) {
    if (score[i] <= 0) {
      ++i;
      continue;
    }
    int j = i;
    double top = 0;
    for (; j < n && score[j] > 0; ++j) top = std::max(top, score[j]);
    int first = -1, last = -1;
    for (int k = i; k < j; ++k)
      if (score[k] >= 0.95 * top) last = k, first = first < 0 ? k : first;
    cuts.push_back((first + last) / 2 + G / 2);
    i = j;
  }
  std::vector<StrokeProfile> out;
  int from = 0;
  for (int c : cuts)
    if (c - from >= min_piece && n - c >= min_piece) {
      out.push_back(piece(profile, from, c));
      from = c;
    }
  if (out.empty()) return {profile};
  out.push_back(piece(profile, from, n - 1));
  return out;
}

}  // namespace inkflow
