#include "stroke_extraction/stroke_tracing.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.h"

namespace inkflow {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec2 to_vec(const cv::Point& p) {
  return {static_cast<double>(p.x), static_cast<double>(p.y)};
}

struct End {
  int branch = -1;
  int side = 0;  // 0 = first pixel, 1 = last pixel
  Vec2 pos;
  Vec2 dir;  // unit, pointing out of the branch at this end
  double width = 0;
  double ink = 0;  // mean density along the arm near this end
};

End make_end(const SkeletonBranch& b, int bi, int side, const cv::Mat& density, const cv::Mat& dist,
             double len, double skip) {
  End e;
  e.branch = bi;
  e.side = side;
  const auto& px = b.pixels;
  const int n = static_cast<int>(px.size());
  const int i0 = side == 0 ? 0 : n - 1;
  const int step = side == 0 ? 1 : -1;
  e.pos = to_vec(px[i0]);
  // Walk inward: skip the part bent by the junction, then measure over len.
  double acc = 0, ink = 0;
  int i = i0, cnt = 0, i_near = i0;
  while (i + step >= 0 && i + step < n && acc < skip + len) {
    acc += distance(to_vec(px[i]), to_vec(px[i + step]));
    i += step;
    if (acc <= skip) i_near = i;
    ink += density.at<float>(px[i]);
    ++cnt;
  }
  e.ink = cnt > 0 ? ink / cnt : density.at<float>(px[i0]);
  const Vec2 inner = to_vec(px[i]);
  e.dir = normalized(to_vec(px[i_near]) - inner);
  if (norm(e.dir) == 0) e.dir = normalized(e.pos - inner);
  const cv::Point c = px[i0];
  e.width =
      2.0 * dist.at<float>(std::clamp(c.y, 0, dist.rows - 1), std::clamp(c.x, 0, dist.cols - 1));
  return e;
}

double angle_between(const Vec2& a, const Vec2& b) {
  return std::acos(std::clamp(dot(normalized(a), normalized(b)), -1.0, 1.0));
}

}  // namespace

std::vector<TracedStroke> trace_strokes(const SkeletonGraph& g, const cv::Mat& density,
                                        const cv::Mat& dist, const StrokeTracingOptions& o) {
  const int nb = static_cast<int>(g.branches.size());
  // link[b][side] = (other branch, other side), or -1; bridge[b][side] = point to insert between.
  std::vector<std::array<int, 2>> link_b(nb, {-1, -1}), link_s(nb, {-1, -1});
  std::vector<std::array<int, 2>> via_junction(nb, {-1, -1});
  std::vector<std::array<Vec2, 2>> end_pos(nb);
  std::vector<End> ends;
  for (int b = 0; b < nb; ++b) {
    if (g.branches[b].pixels.empty()) continue;
    for (int s = 0; s < 2; ++s) {
      // At a junction, skip the part of the arm bent by it and measure further in.
      const int j = g.branches[b].junction[s];
      const double skip = j >= 0 ? g.junctions[j].radius : 0.0;
      const double len =
          j >= 0 ? std::max(o.direction_length, 2.0 * g.junctions[j].radius) : o.direction_length;
      const End e = make_end(g.branches[b], b, s, density, dist, len, skip);
      ends.push_back(e);
      end_pos[b][s] = e.pos;
    }
  }
  auto can_link = [&](const End& a) { return link_b[a.branch][a.side] < 0; };
  auto do_link = [&](const End& a, const End& b, int junction) {
    link_b[a.branch][a.side] = b.branch;
    link_s[a.branch][a.side] = b.side;
    link_b[b.branch][b.side] = a.branch;
    link_s[b.branch][b.side] = a.side;
    via_junction[a.branch][a.side] = junction;
    via_junction[b.branch][b.side] = junction;
  };
  struct Pair {
    double cost;
    int a, b;
    int junction;
  };
  // 1. Junction pairing: smallest deflection first.
  std::vector<std::vector<int>> arms(g.junctions.size());
  for (int k = 0; k < static_cast<int>(ends.size()); ++k) {
    const int j = g.branches[ends[k].branch].junction[ends[k].side];
    if (j >= 0) arms[j].push_back(k);
  }
  std::vector<Pair> pairs;
  const double max_turn = o.max_turn_deg * kPi / 180.0;
  for (int j = 0; j < static_cast<int>(arms.size()); ++j) {
    if (g.junctions[j].in_mesh) continue;  // a net's arcs end at its contacts
    for (std::size_t x = 0; x < arms[j].size(); ++x)
      for (std::size_t y = x + 1; y < arms[j].size(); ++y) {
        const End& a = ends[arms[j][x]];
        const End& b = ends[arms[j][y]];
        if (a.branch == b.branch && !g.branches[a.branch].closed && arms[j].size() > 2) continue;
        const double turn = angle_between(a.dir, -b.dir);
        if (turn > max_turn) continue;
        const double wdiff =
            std::abs(a.width - b.width) / std::max(1.0, std::max(a.width, b.width));
        const double idiff = std::abs(a.ink - b.ink) / std::max(0.05, std::max(a.ink, b.ink));
        pairs.push_back({turn + 0.3 * wdiff + o.ink_weight * idiff, arms[j][x], arms[j][y], j});
      }
  }
  std::sort(pairs.begin(), pairs.end(),
            [](const Pair& p, const Pair& q) { return p.cost < q.cost; });
  for (const auto& p : pairs)
    if (can_link(ends[p.a]) && can_link(ends[p.b])) do_link(ends[p.a], ends[p.b], p.junction);
  // 2. Gap bridging between free ends (dry-brush breaks).
  pairs.clear();
  const double gap_angle = o.gap_max_angle_deg * kPi / 180.0;
  std::vector<int> free_ends;
  for (int k = 0; k < static_cast<int>(ends.size()); ++k)
    if (g.branches[ends[k].branch].junction[ends[k].side] < 0 && !g.branches[ends[k].branch].closed)
      free_ends.push_back(k);
  for (std::size_t x = 0; x < free_ends.size(); ++x)
    for (std::size_t y = x + 1; y < free_ends.size(); ++y) {
      const End& a = ends[free_ends[x]];
      const End& b = ends[free_ends[y]];
      if (a.branch == b.branch) continue;
      const double d = distance(a.pos, b.pos);
      const double w = std::max(a.width, b.width);
      const double tip_gap = d - 0.5 * (a.width + b.width);
      if (tip_gap > o.gap_factor * w + o.gap_min || d < 1e-9) continue;
      const Vec2 ab = b.pos - a.pos;
      const double aa = angle_between(a.dir, ab), ba = angle_between(b.dir, -ab);
      if (d > 2.0 && (aa > gap_angle || ba > gap_angle)) continue;
      if (angle_between(a.dir, -b.dir) > 1.5 * gap_angle) continue;
      if (std::abs(a.ink - b.ink) > o.max_ink_ratio * std::max(a.ink, b.ink)) continue;
      pairs.push_back({d * (1.0 + aa + ba), free_ends[x], free_ends[y], -1});
    }
  std::sort(pairs.begin(), pairs.end(),
            [](const Pair& p, const Pair& q) { return p.cost < q.cost; });
  for (const auto& p : pairs)
    if (can_link(ends[p.a]) && can_link(ends[p.b])) do_link(ends[p.a], ends[p.b], -1);

  // 3. Assemble chains.
  std::vector<char> used(nb, 0);
  std::vector<TracedStroke> out;
  const auto touches_mesh = [&](int b) {
    const SkeletonBranch& br = g.branches[b];
    return (br.junction[0] >= 0 && g.junctions[br.junction[0]].in_mesh) ||
           (br.junction[1] >= 0 && g.junctions[br.junction[1]].in_mesh);
  };
  auto append_branch = [&](Polyline& line, int b, int entry_side) {
    const auto& px = g.branches[b].pixels;
    if (entry_side == 0) {
      for (const auto& p : px) line.push_back(to_vec(p));
    } else {
      for (auto it = px.rbegin(); it != px.rend(); ++it) line.push_back(to_vec(*it));
    }
  };
  auto walk = [&](int start, int start_side) {
    Polyline line;
    bool net_arc = false;
    // An unpaired arm at a junction reaches into the junction centre.
    const int j0 = g.branches[start].junction[start_side];
    if (j0 >= 0 && link_b[start][start_side] < 0) line.push_back(g.junctions[j0].centre);
    int b = start, entry = start_side;
    for (;;) {
      used[b] = 1;
      net_arc = net_arc || touches_mesh(b);
      append_branch(line, b, entry);
      const int exit = 1 - entry;
      const int nb2 = link_b[b][exit];
      if (nb2 < 0 || used[nb2]) {
        const int j = g.branches[b].junction[exit];
        if (j >= 0 && nb2 < 0) line.push_back(g.junctions[j].centre);
        break;
      }
      const int jv = via_junction[b][exit];
      if (jv >= 0) {
        // Through a junction: pass near its centre for a smooth crossing.
        const Vec2 a = end_pos[b][exit], c = end_pos[nb2][link_s[b][exit]];
        const Vec2 mid = (a + c) * 0.5;
        line.push_back(mid * 0.5 + g.junctions[jv].centre * 0.5);
      }
      entry = link_s[b][exit];
      b = nb2;
    }
    out.push_back({std::move(line), net_arc});
  };
  for (int b = 0; b < nb; ++b) {
    if (used[b] || g.branches[b].pixels.empty()) continue;
    for (int s = 0; s < 2; ++s)
      if (!used[b] && link_b[b][s] < 0) walk(b, s);
  }
  // Remaining: cycles of linked branches (closed strokes); cut open at the start.
  for (int b = 0; b < nb; ++b)
    if (!used[b] && !g.branches[b].pixels.empty()) walk(b, 0);
  return out;
}

}  // namespace inkflow
