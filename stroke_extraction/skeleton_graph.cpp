#include "stroke_extraction/skeleton_graph.h"

#include <algorithm>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

#include "core/error.h"

namespace inkflow {
namespace {

// 8-neighbourhood in circular order (for the crossing number) starting east.
const int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
const int kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};

int crossing_number(const cv::Mat& s, int x, int y) {
  int t = 0;
  for (int k = 0; k < 8; ++k) {
    const int x0 = x + kDx[k], y0 = y + kDy[k];
    const int x1 = x + kDx[(k + 1) % 8], y1 = y + kDy[(k + 1) % 8];
    const bool a = s.at<uchar>(y0, x0) != 0, b = s.at<uchar>(y1, x1) != 0;
    if (!a && b) ++t;
  }
  return t;
}

struct UnionFind {
  std::vector<int> p;
  explicit UnionFind(int n) : p(n) { std::iota(p.begin(), p.end(), 0); }
  int find(int a) { return p[a] == a ? a : p[a] = find(p[a]); }
  void unite(int a, int b) { p[find(a)] = find(b); }
};

double branch_length(const std::vector<cv::Point>& px) {
  double l = 0;
  for (std::size_t i = 1; i < px.size(); ++i)
    l += std::hypot(px[i].x - px[i - 1].x, px[i].y - px[i - 1].y);
  return l;
}

/// Orders the pixels of one branch component into a path (greedy walk, 4-neighbours first).
std::vector<cv::Point> order_branch(const std::vector<cv::Point>& comp, const cv::Mat& label_img,
                                    int label, bool* closed) {
  auto is_member = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < label_img.cols && y < label_img.rows &&
           label_img.at<int>(y, x) == label;
  };
  auto degree = [&](const cv::Point& p) {
    int d = 0;
    for (int k = 0; k < 8; ++k) d += is_member(p.x + kDx[k], p.y + kDy[k]);
    return d;
  };
  cv::Point start = comp[0];
  int best_deg = 9;
  for (const auto& p : comp) {
    const int d = degree(p);
    if (d < best_deg) {
      best_deg = d;
      start = p;
    }
  }
  *closed = best_deg >= 2;
  std::vector<cv::Point> path{start};
  // Visited marks within the branch's box (a big scan has thousands of
  // branches: a full-size mask each was a sweep of the image per branch).
  const cv::Rect box = cv::boundingRect(comp);
  cv::Mat visited = cv::Mat::zeros(box.size(), CV_8U);
  const auto seen = [&](const cv::Point& p) -> uchar& { return visited.at<uchar>(p - box.tl()); };
  seen(start) = 1;
  cv::Point cur = start;
  for (;;) {
    bool moved = false;
    for (int pass = 0; pass < 2 && !moved; ++pass) {
      for (int k = 0; k < 8; ++k) {
        const bool four = kDx[k] == 0 || kDy[k] == 0;
        if ((pass == 0) != four) continue;
        const cv::Point q(cur.x + kDx[k], cur.y + kDy[k]);
        if (is_member(q.x, q.y) && !seen(q)) {
          seen(q) = 1;
          path.push_back(q);
          cur = q;
          moved = true;
          break;
        }
      }
    }
    if (!moved) break;
  }
  return path;
}

/// Guo-Hall thinning of a 0/255 mask (zero on its 1-px border), one 8-connected
/// component at a time within its box: a pixel's thinning sees only its 3 x 3
/// neighbours, all of its own component, so this is cv::ximgproc::thinning of
/// the whole mask, without sweeping the whole image once per iteration until
/// its thickest blob is thin (most of a big scan's extraction).
cv::Mat thinned(const cv::Mat& mask) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  cv::Mat skel = cv::Mat::zeros(mask.size(), CV_8U);
  const cv::Rect image(0, 0, mask.cols, mask.rows);
  for (int i = 1; i < n; ++i) {
    const cv::Rect box =
        cv::Rect(stats.at<int>(i, cv::CC_STAT_LEFT) - 1, stats.at<int>(i, cv::CC_STAT_TOP) - 1,
                 stats.at<int>(i, cv::CC_STAT_WIDTH) + 2,
                 stats.at<int>(i, cv::CC_STAT_HEIGHT) + 2) &
        image;
    const cv::Mat comp = labels(box) == i;
    cv::Mat thin;
    cv::ximgproc::thinning(comp, thin, cv::ximgproc::THINNING_GUOHALL);
    skel(box) |= thin;
  }
  return skel;
}

}  // namespace

SkeletonGraph build_skeleton_graph(const cv::Mat& mask, const cv::Mat& dist,
                                   const SkeletonGraphOptions& o) {
  INKFLOW_CHECK_EQ(mask.type(), CV_8U);
  SkeletonGraph g;
  cv::Mat padded_mask;
  cv::copyMakeBorder(mask, padded_mask, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  const cv::Mat skel = thinned(padded_mask);
  const int W = skel.cols, H = skel.rows;
  auto dist_at = [&](const cv::Point& p) {  // p in padded frame
    const int x = std::clamp(p.x - 1, 0, dist.cols - 1), y = std::clamp(p.y - 1, 0, dist.rows - 1);
    return static_cast<double>(dist.at<float>(y, x));
  };
  // Junction pixels: crossing number >= 3.
  cv::Mat junction_px = cv::Mat::zeros(skel.size(), CV_8U);
  for (int y = 1; y < H - 1; ++y)
    for (int x = 1; x < W - 1; ++x)
      if (skel.at<uchar>(y, x) && crossing_number(skel, x, y) >= 3)
        junction_px.at<uchar>(y, x) = 255;
  // Junction regions: the junction pixels with their skeleton neighbours.
  cv::Mat jregion;
  cv::dilate(junction_px, jregion, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
  jregion &= skel;
  cv::Mat jlabels;
  const int nj = cv::connectedComponents(jregion, jlabels, 8, CV_32S);
  std::vector<Vec2> jsum(nj, Vec2{0, 0});
  std::vector<int> jcount(nj, 0);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const int l = jlabels.at<int>(y, x);
      if (l > 0) {
        jsum[l] += Vec2(x - 1.0, y - 1.0);
        ++jcount[l];
      }
    }
  // Branches: the skeleton without junction regions.
  cv::Mat rest = skel & ~jregion;
  cv::Mat blabels;
  const int nb = cv::connectedComponents(rest, blabels, 8, CV_32S);
  std::vector<std::vector<cv::Point>> comps(nb);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const int l = blabels.at<int>(y, x);
      if (l > 0) comps[l].emplace_back(x, y);
    }
  struct RawBranch {
    std::vector<cv::Point> px;
    int j[2];
    bool closed;
  };
  std::vector<RawBranch> raw;
  auto junction_near = [&](const cv::Point& p) {
    for (int k = 0; k < 8; ++k) {
      const int x = p.x + kDx[k], y = p.y + kDy[k];
      if (x >= 0 && y >= 0 && x < W && y < H && jlabels.at<int>(y, x) > 0)
        return jlabels.at<int>(y, x);
    }
    return -1;
  };
  for (int l = 1; l < nb; ++l) {
    bool closed = false;
    RawBranch b;
    b.px = order_branch(comps[l], blabels, l, &closed);
    b.j[0] = junction_near(b.px.front());
    b.j[1] = junction_near(b.px.back());
    b.closed = closed && b.j[0] < 0 && b.j[1] < 0 && b.px.size() > 4;
    raw.push_back(std::move(b));
  }
  // Isolated junction regions adjacent directly to each other are handled by the
  // merge step; merge junctions linked by a short branch (crossings at shallow angles).
  // Shortest links first, and a cluster never spans more than
  // merge_span_factor * width + merge_span_min: in a net of touching arcs every
  // contact is a fork a short branch from the next, and unbounded merging
  // chained the whole net into one junction. Links the bound refused merge
  // after all where neither cluster lies in a mesh (below).
  UnionFind uf(std::max(nj, 1));
  std::vector<cv::Rect> span(std::max(nj, 1));
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      if (const int l = jlabels.at<int>(y, x); l > 0)
        span[l] = span[l].area() ? (span[l] | cv::Rect(x, y, 1, 1)) : cv::Rect(x, y, 1, 1);
  std::vector<char> dead(raw.size(), 0);
  struct Link {
    double length, width;
    std::size_t branch;
  };
  std::vector<Link> links;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const auto& b = raw[i];
    if (b.j[0] > 0 && b.j[1] > 0) {
      const double w = 2.0 * std::max(dist_at(b.px.front()), dist_at(b.px.back()));
      const double len = branch_length(b.px);
      if (len < o.merge_factor * w + 1.0) links.push_back({len, w, i});
    }
  }
  std::stable_sort(links.begin(), links.end(),
                   [](const Link& a, const Link& b) { return a.length < b.length; });
  std::vector<std::size_t> refused;
  for (const Link& k : links) {
    const auto& b = raw[k.branch];
    const int ra = uf.find(b.j[0]), rb = uf.find(b.j[1]);
    if (ra == rb) {
      dead[k.branch] = 1;
      continue;
    }
    const cv::Rect both = span[ra] | span[rb];
    if (std::max(both.width, both.height) > o.merge_span_factor * k.width + o.merge_span_min) {
      refused.push_back(k.branch);
      continue;
    }
    uf.unite(ra, rb);
    span[uf.find(ra)] = both;
    dead[k.branch] = 1;
  }
  // Meshes: per component of the graph of clusters joined by branches, the
  // independent cycles (branches - clusters + 1) and the skeleton length of
  // every branch touching it.
  std::vector<char> mesh(std::max(nj, 1), 0);
  {
    UnionFind comp(std::max(nj, 1));
    for (std::size_t i = 0; i < raw.size(); ++i)
      if (!dead[i] && raw[i].j[0] > 0 && raw[i].j[1] > 0)
        comp.unite(uf.find(raw[i].j[0]), uf.find(raw[i].j[1]));
    std::vector<int> clusters(std::max(nj, 1), 0), edges(std::max(nj, 1), 0);
    std::vector<double> length(std::max(nj, 1), 0);
    for (int l = 1; l < nj; ++l)
      if (uf.find(l) == l) ++clusters[comp.find(l)];
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (dead[i]) continue;
      const int j = raw[i].j[0] > 0 ? raw[i].j[0] : raw[i].j[1];
      if (j <= 0) continue;
      const int c = comp.find(uf.find(j));
      length[c] += static_cast<double>(raw[i].px.size());
      edges[c] += raw[i].j[0] > 0 && raw[i].j[1] > 0;
    }
    for (int l = 1; l < nj; ++l) {
      const int c = comp.find(uf.find(l));
      const int cycles = edges[c] - clusters[c] + 1;
      mesh[l] = cycles >= o.mesh_min_cycles && length[c] <= o.mesh_cycle_length * cycles;
    }
  }
  for (const std::size_t i : refused) {
    const auto& b = raw[i];
    if (mesh[b.j[0]] || mesh[b.j[1]]) continue;
    uf.unite(b.j[0], b.j[1]);
    dead[i] = 1;
  }
  // Spur pruning: short branches from a junction to a free end.
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (dead[i]) continue;
    const auto& b = raw[i];
    const bool one_free = (b.j[0] > 0) != (b.j[1] > 0);
    if (!one_free) continue;
    const cv::Point jp = b.j[0] > 0 ? b.px.front() : b.px.back();
    const double w = 2.0 * dist_at(jp);
    if (branch_length(b.px) < o.spur_factor * w + o.spur_min) dead[i] = 1;
  }
  // A junction left with a single arm after pruning is an end (a blunt stroke
  // tip thins into a fork): free that end so gaps there can be bridged.
  {
    std::vector<int> arms(std::max(nj, 1), 0);
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (dead[i]) continue;
      for (int e = 0; e < 2; ++e)
        if (raw[i].j[e] > 0) ++arms[uf.find(raw[i].j[e])];
    }
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (dead[i]) continue;
      for (int e = 0; e < 2; ++e)
        if (raw[i].j[e] > 0 && arms[uf.find(raw[i].j[e])] == 1) raw[i].j[e] = -1;
    }
  }
  // Renumber merged junctions.
  std::vector<int> jid(std::max(nj, 1), -1);
  for (int l = 1; l < nj; ++l) {
    const int r = uf.find(l);
    if (jid[r] < 0) {
      jid[r] = static_cast<int>(g.junctions.size());
      g.junctions.push_back({});
    }
    jid[l] = jid[r];
  }
  std::vector<Vec2> jc(g.junctions.size(), Vec2{0, 0});
  std::vector<int> jn(g.junctions.size(), 0);
  for (int l = 1; l < nj; ++l) {
    jc[jid[l]] += jsum[l];
    jn[jid[l]] += jcount[l];
    if (mesh[l]) g.junctions[jid[l]].in_mesh = true;
  }
  for (std::size_t k = 0; k < g.junctions.size(); ++k) {
    g.junctions[k].centre = jn[k] > 0 ? jc[k] / jn[k] : Vec2{0, 0};
    const cv::Point c(cvRound(g.junctions[k].centre.x) + 1, cvRound(g.junctions[k].centre.y) + 1);
    g.junctions[k].radius = dist_at(c);
  }
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (dead[i]) continue;
    SkeletonBranch b;
    for (const auto& p : raw[i].px) b.pixels.emplace_back(p.x - 1, p.y - 1);
    for (int e = 0; e < 2; ++e) b.junction[e] = raw[i].j[e] > 0 ? jid[raw[i].j[e]] : -1;
    b.closed = raw[i].closed;
    g.branches.push_back(std::move(b));
  }
  return g;
}

}  // namespace inkflow
