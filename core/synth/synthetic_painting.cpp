#include "core/synth/synthetic_painting.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "core/error.h"
#include "core/json_io.h"
#include "core/polygon_mask.h"
#include "core/random_stream.h"

namespace inkflow {

std::string to_string(StrokeStyle s) {
  switch (s) {
    case StrokeStyle::kPingPo:
      return "ping-po";
    case StrokeStyle::kWanJin:
      return "wan-jin";
    case StrokeStyle::kChiuJe:
      return "chiu-je";
  }
  return "unknown";
}

SynthOptions SynthOptions::dense_aged(std::uint64_t seed) {
  SynthOptions o;
  o.seed = seed;
  o.strokes = 64;
  o.dense = true;
  o.faded = 0.5;
  o.stains = 4;
  o.uneven_lighting = 0.7;
  o.bleeding = 0.8;
  o.jpeg_quality = 60;
  o.dry_brush = 0.45;
  return o;
}

namespace {

constexpr double kPi = 3.14159265358979323846;

/// The generator's stream: seeded with the options' seed directly (so the
/// paintings stay as they were), numbers mapped by hand (core/random_stream.h).
using Rng = RandomStream;

/// Smooth noise in [-1, 1]: a coarse random grid, bicubically enlarged.
cv::Mat smooth_noise(int w, int h, double cell, Rng& rng) {
  const int gw = std::max(2, static_cast<int>(w / cell) + 3);
  const int gh = std::max(2, static_cast<int>(h / cell) + 3);
  cv::Mat grid(gh, gw, CV_32F);
  for (int y = 0; y < gh; ++y)
    for (int x = 0; x < gw; ++x) grid.at<float>(y, x) = static_cast<float>(rng.uniform(-1.0, 1.0));
  cv::Mat big;
  cv::resize(grid, big, cv::Size(static_cast<int>(gw * cell), static_cast<int>(gh * cell)), 0, 0,
             cv::INTER_CUBIC);
  return big(cv::Rect(static_cast<int>(cell), static_cast<int>(cell), w, h)).clone();
}

Polyline blob_outline(const Vec2& c, double r, Rng& rng, double roughness) {
  double amp[6], phase[6];
  for (int k = 0; k < 6; ++k) {
    amp[k] = rng.uniform(0.0, roughness) / (k + 1);
    phase[k] = rng.uniform(0.0, 2 * kPi);
  }
  Polyline out;
  const int n = 72;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    double rr = 1.0;
    for (int k = 0; k < 6; ++k) rr += amp[k] * std::sin((k + 2) * a + phase[k]);
    out.push_back(c + Vec2{std::cos(a), std::sin(a)} * (r * rr));
  }
  return out;
}

struct Scene {
  int w = 0, h = 0;
  SyntheticFlow flow;
  cv::Mat obstacle;   // CV_8U
  cv::Mat clearance;  // CV_32F distance to the nearest obstacle pixel
  double scale = 1.0;

  double clear_at(const Vec2& p) const {
    const int x = std::clamp(cvRound(p.x), 0, w - 1), y = std::clamp(cvRound(p.y), 0, h - 1);
    return clearance.at<float>(y, x);
  }
  bool inside(const Vec2& p, double margin) const {
    return p.x >= margin && p.y >= margin && p.x <= w - 1 - margin && p.y <= h - 1 - margin;
  }
};

/// Traces a streamline of the direction field from p0 for up to len pixels (sign: +1 / -1).
Polyline trace_streamline(const Scene& sc, const Vec2& p0, double len, double sign, double margin) {
  Polyline out{p0};
  Vec2 p = p0;
  for (double s = 0.0; s < len; s += 1.0) {
    const Vec2 v1 = normalized(sc.flow.velocity(p));
    if (norm(v1) == 0.0) break;
    const Vec2 mid = p + v1 * (0.5 * sign);
    const Vec2 v2 = normalized(sc.flow.velocity(mid));
    if (norm(v2) == 0.0) break;
    const Vec2 q = p + v2 * sign;
    if (!sc.inside(q, 6.0) || sc.clear_at(q) < margin) break;
    if (out.size() > 2 && dot(q - p, p - out[out.size() - 2]) < 0.5) break;  // reversal
    out.push_back(q);
    p = q;
  }
  return out;
}

/// Normals of a polyline by central differences (unit, perp of the tangent).
std::vector<Vec2> normals_of(const Polyline& line) {
  std::vector<Vec2> n(line.size());
  for (std::size_t i = 0; i < line.size(); ++i) {
    const Vec2 a = line[i == 0 ? 0 : i - 1];
    const Vec2 b = line[std::min(line.size() - 1, i + 1)];
    n[i] = perp(normalized(b - a));
  }
  return n;
}

struct Candidate {
  StrokeStyle style;
  Polyline line;
  std::vector<double> width;
};

std::vector<double> brush_widths(std::size_t n, double wmax, Rng& rng) {
  std::vector<double> w(n);
  const double press = rng.uniform(0.1, 0.3);  // where the brush presses hardest
  const double bulge = rng.uniform(0.0, 0.15);
  const double ph = rng.uniform(0.0, 2 * kPi);
  for (std::size_t i = 0; i < n; ++i) {
    const double u = n > 1 ? static_cast<double>(i) / (n - 1) : 0.5;
    // Fast rise at the press point, long taper to the tail.
    const double rise = std::min(1.0, std::sqrt(std::max(0.0, u / press)));
    const double fall =
        u <= press ? 1.0 : std::pow(std::max(0.0, 1.0 - (u - press) / (1.0 - press)), 0.45);
    double f = std::max(0.3, rise * fall) * (1.0 + bulge * std::sin(6.0 * u + ph));
    w[i] = std::max(1.3, wmax * std::min(1.0, f));
  }
  return w;
}

std::optional<Candidate> make_streaming(const Scene& sc, const SynthOptions& o, Rng& rng,
                                        bool long_stroke) {
  const double s = sc.scale;
  const double target = long_stroke ? rng.uniform(110, 240) * s : rng.uniform(30, 70) * s;
  const double wmax = long_stroke ? rng.uniform(0.35, 0.7) * o.max_stroke_width
                                  : rng.uniform(0.6, 1.0) * o.max_stroke_width;
  const Vec2 p0{rng.uniform(10, sc.w - 10), rng.uniform(10, sc.h - 10)};
  const double margin = wmax / 2 + 4;
  if (sc.clear_at(p0) < margin + 2) return std::nullopt;
  if (sc.flow.whirl && distance(p0, sc.flow.whirl->centre) < 3.0 * sc.flow.whirl->core_radius)
    return std::nullopt;
  Polyline back = trace_streamline(sc, p0, target / 2, -1.0, margin);
  Polyline fwd = trace_streamline(sc, p0, target / 2, 1.0, margin);
  Polyline base(back.rbegin(), back.rend());
  base.insert(base.end(), fwd.begin() + 1, fwd.end());
  if (polyline_length(base) < std::max(24.0 * s, 0.6 * target)) return std::nullopt;
  base = resample_polyline(base, 1.0);
  // Oscillate about the streamline: one wave (Ping-po) or several (Wan-jin).
  const double len = polyline_length(base);
  const double waves = long_stroke ? rng.uniform(1.5, 3.5) : 1.0;
  const double amp = long_stroke ? rng.uniform(2.0, 6.0) * s : rng.uniform(1.5, 4.0) * s;
  const double ph = long_stroke ? rng.uniform(0, 2 * kPi) : 0.0;
  const auto nrm = normals_of(base);
  const auto arc = cumulative_arc_length(base);
  Polyline line(base.size());
  for (std::size_t i = 0; i < base.size(); ++i)
    line[i] = base[i] + nrm[i] * (amp * std::sin(2 * kPi * waves * arc[i] / len + ph));
  line = resample_polyline(line, 1.0);
  for (const auto& p : line)
    if (!sc.inside(p, 6.0) || sc.clear_at(p) < margin - 1) return std::nullopt;
  Candidate c{long_stroke ? StrokeStyle::kWanJin : StrokeStyle::kPingPo, line, {}};
  c.width = brush_widths(line.size(), wmax, rng);
  return c;
}

std::optional<Candidate> make_whirl_arc(const Scene& sc, const SynthOptions& o, Rng& rng) {
  const auto& w = *sc.flow.whirl;
  const double r = rng.uniform(1.3, 3.4) * w.core_radius;
  const double span = rng.uniform(70.0, 200.0) * kPi / 180.0;
  const double a0 = rng.uniform(0, 2 * kPi);
  const double wob = rng.uniform(0.0, 0.05);
  const double ph = rng.uniform(0, 2 * kPi);
  const double wmax = rng.uniform(0.35, 0.6) * o.max_stroke_width;
  Polyline line;
  const int n = std::max(8, static_cast<int>(span * r));
  for (int i = 0; i <= n; ++i) {
    const double a = a0 + span * i / n;
    const double rr = r * (1.0 + wob * std::sin(3 * a + ph));
    line.push_back(w.centre + Vec2{std::cos(a), std::sin(a)} * rr);
  }
  line = resample_polyline(line, 1.0);
  if (polyline_length(line) < 30.0) return std::nullopt;
  for (const auto& p : line)
    if (!sc.inside(p, 6.0) || sc.clear_at(p) < wmax / 2 + 3) return std::nullopt;
  Candidate c{StrokeStyle::kChiuJe, line, {}};
  c.width = brush_widths(line.size(), wmax, rng);
  return c;
}

/// Sparse paintings keep strokes apart; dense ones let them cross and touch,
/// but never run along each other (then no painter's truth would separate them).
bool placement_ok(const Candidate& c, const cv::Mat& occ_far, const cv::Mat& occ_near, bool dense,
                  double max_w) {
  int run = 0, worst_run = 0, hits = 0;
  for (const auto& p : c.line) {
    const int x = cvRound(p.x), y = cvRound(p.y);
    if (!dense) {
      if (occ_far.at<uchar>(y, x)) return false;
      continue;
    }
    if (occ_near.at<uchar>(y, x)) {
      ++hits;
      worst_run = std::max(worst_run, ++run);
    } else {
      run = 0;
    }
  }
  if (!dense) return true;
  return worst_run <= 2.0 * max_w + 10 && hits <= 0.2 * c.line.size();
}

struct StrokeRaster {
  double dry_ratio = 0.0;
};

/// Paints one stroke into the ink layer (CV_32F absorbance in [0, 1]).
StrokeRaster paint_stroke(cv::Mat& ink, const SynthStroke& st, bool dry, Rng& rng) {
  const int W = ink.cols, H = ink.rows;
  double wmax = 0;
  for (double v : st.width) wmax = std::max(wmax, v);
  double minx = 1e9, miny = 1e9, maxx = -1e9, maxy = -1e9;
  for (const auto& p : st.centreline) {
    minx = std::min(minx, p.x);
    miny = std::min(miny, p.y);
    maxx = std::max(maxx, p.x);
    maxy = std::max(maxy, p.y);
  }
  const int pad = static_cast<int>(wmax / 2 + 3);
  const int x0 = std::max(0, static_cast<int>(minx) - pad),
            y0 = std::max(0, static_cast<int>(miny) - pad);
  const int x1 = std::min(W - 1, static_cast<int>(maxx) + pad + 1),
            y1 = std::min(H - 1, static_cast<int>(maxy) + pad + 1);
  const int bw = x1 - x0 + 1, bh = y1 - y0 + 1;
  cv::Mat best_d(bh, bw, CV_32F, cv::Scalar(1e9)), best_u(bh, bw, CV_32F), best_t(bh, bw, CV_32F),
      best_w(bh, bw, CV_32F);
  const auto arc = cumulative_arc_length(st.centreline);
  const double len = std::max(1.0, arc.back());
  for (std::size_t i = 0; i + 1 < st.centreline.size(); ++i) {
    const Vec2 a = st.centreline[i], b = st.centreline[i + 1];
    const double r = std::max(st.width[i], st.width[i + 1]) / 2 + 2;
    const int sx0 = std::max(x0, static_cast<int>(std::min(a.x, b.x) - r));
    const int sx1 = std::min(x1, static_cast<int>(std::max(a.x, b.x) + r + 1));
    const int sy0 = std::max(y0, static_cast<int>(std::min(a.y, b.y) - r));
    const int sy1 = std::min(y1, static_cast<int>(std::max(a.y, b.y) + r + 1));
    for (int y = sy0; y <= sy1; ++y) {
      for (int x = sx0; x <= sx1; ++x) {
        double t = 0;
        const Vec2 q{static_cast<double>(x), static_cast<double>(y)};
        const double d = point_segment_distance(q, a, b, &t);
        float& bd = best_d.at<float>(y - y0, x - x0);
        if (d < bd) {
          bd = static_cast<float>(d);
          best_u.at<float>(y - y0, x - x0) =
              static_cast<float>((arc[i] + t * (arc[i + 1] - arc[i])) / len);
          best_t.at<float>(y - y0, x - x0) = static_cast<float>(cross(b - a, q - a) >= 0 ? d : -d);
          best_w.at<float>(y - y0, x - x0) =
              static_cast<float>(st.width[i] + t * (st.width[i + 1] - st.width[i]));
        }
      }
    }
  }
  // Dry brush: bristles run dry one by one toward the tail; sometimes a full skip.
  const int bristles = std::max(3, static_cast<int>(std::round(wmax / 1.1)));
  std::vector<double> dry_from(bristles, 2.0);
  const double dry_start = rng.uniform(0.45, 0.75);
  if (dry) {
    for (int b = 0; b < bristles; ++b) {
      const bool centre = std::abs(b - (bristles - 1) / 2.0) < 0.6;
      if (!centre && rng.chance(0.55)) dry_from[b] = rng.uniform(dry_start, 1.0);
    }
  }
  const bool skip = dry && rng.chance(0.3);
  const double skip_u = rng.uniform(0.35, 0.75);
  const double skip_len = rng.uniform(2.0, 4.0) / len;
  const double fade_end = rng.uniform(0.1, 0.3);  // ink runs out toward the tail
  int footprint = 0, unpainted = 0;
  for (int y = 0; y < bh; ++y) {
    for (int x = 0; x < bw; ++x) {
      const float d = best_d.at<float>(y, x);
      if (d > 1e8) continue;
      const double wv = best_w.at<float>(y, x);
      const double cov = std::clamp(wv / 2 - d + 0.5, 0.0, 1.0);
      if (cov <= 0.0) continue;
      const double u = best_u.at<float>(y, x);
      const double tn = std::clamp(best_t.at<float>(y, x) / std::max(0.5, wv / 2), -1.0, 1.0);
      const int b = std::clamp(static_cast<int>((tn + 1.0) / 2.0 * bristles), 0, bristles - 1);
      double m = 1.0;
      if (u > dry_from[b]) m = 0.08;
      if (skip && u > skip_u && u < skip_u + skip_len) m = 0.0;
      if (cov > 0.5) {
        ++footprint;
        if (m < 0.5) ++unpainted;
      }
      const double dens = st.ink_density * (1.0 - fade_end * u);
      const double a = dens * cov * m;
      float& px = ink.at<float>(y + y0, x + x0);
      px = static_cast<float>(1.0 - (1.0 - px) * (1.0 - a));
    }
  }
  StrokeRaster r;
  r.dry_ratio = footprint > 0 ? static_cast<double>(unpainted) / footprint : 0.0;
  return r;
}

}  // namespace

SynthPainting generate_synthetic_painting(const SynthOptions& o) {
  validate_options(o, "synthetic painting options");
  Rng rng(o.seed * 0x9E3779B97F4A7C15ull + 12345);
  const int W = o.width, H = o.height;
  Scene sc;
  sc.w = W;
  sc.h = H;
  sc.scale = std::min(W, H) / 480.0;
  SynthPainting out;
  SynthTruth& truth = out.truth;
  truth.options = o;
  truth.flow_region = {0, 0, W, H};

  // Flow: a stream roughly along the bank, rocks parting it, a whirl behind a rock.
  double angle = rng.uniform(-20.0, 20.0) * kPi / 180.0;
  if (rng.chance(0.5)) angle += kPi;
  sc.flow.direction = {std::cos(angle), std::sin(angle)};
  sc.flow.speed = 1.0;
  sc.obstacle = cv::Mat::zeros(H, W, CV_8U);

  double water_top = 0, water_bottom = H;
  if (o.bank) {
    const bool bottom = rng.chance(0.5);
    const double bank_h = rng.uniform(0.09, 0.14) * H;
    cv::Mat edge = smooth_noise(W, 1, 60.0 * sc.scale, rng);
    Polyline poly;
    for (int x = 0; x < W; x += 4) {
      const double off = bank_h * (1.0 + 0.35 * edge.at<float>(0, x));
      poly.push_back({static_cast<double>(x), bottom ? H - off : off});
    }
    poly.push_back({static_cast<double>(W - 1), poly.back().y});
    if (bottom) {
      poly.push_back({static_cast<double>(W + 2), static_cast<double>(H + 2)});
      poly.push_back({-2.0, static_cast<double>(H + 2)});
      water_bottom = H - 1.4 * bank_h;
    } else {
      poly.push_back({static_cast<double>(W + 2), -2.0});
      poly.push_back({-2.0, -2.0});
      water_top = 1.4 * bank_h;
    }
    fill_polygon(sc.obstacle, poly);
    truth.obstacles.push_back({"bank", poly});
  }
  for (int k = 0; k < o.rocks; ++k) {
    for (int attempt = 0; attempt < 200; ++attempt) {
      const double r = rng.uniform(24.0, 40.0) * sc.scale;
      const Vec2 c{rng.uniform(0.15 * W, 0.85 * W),
                   rng.uniform(water_top + r + 25, water_bottom - r - 25)};
      if (water_bottom - water_top < 2 * r + 50) break;
      bool ok = true;
      for (const auto& other : sc.flow.rocks)
        if (distance(c, other.centre) < r + other.radius + 90 * sc.scale) ok = false;
      if (!ok) continue;
      sc.flow.rocks.push_back({c, r});
      Polyline outline = blob_outline(c, r * 1.04, rng, 0.16);
      fill_polygon(sc.obstacle, outline);
      cv::circle(sc.obstacle, cv::Point(cvRound(c.x), cvRound(c.y)), cvRound(r), cv::Scalar(255),
                 cv::FILLED);
      truth.obstacles.push_back({"rock", outline});
      break;
    }
  }
  if (o.whirl) {
    const double rc = rng.uniform(12.0, 18.0) * sc.scale;
    for (int attempt = 0; attempt < 50 && !sc.flow.whirl; ++attempt) {
      Vec2 c, toward_stream;
      const Vec2 n = perp(sc.flow.direction);
      const double side = rng.chance(0.5) ? 1.0 : -1.0;
      if (!sc.flow.rocks.empty()) {
        const auto& rock = sc.flow.rocks[attempt % sc.flow.rocks.size()];
        c = rock.centre + sc.flow.direction * (rock.radius + rng.uniform(2.6, 3.4) * rc) +
            n * (side * 0.45 * rock.radius);
        toward_stream = n * side;  // away from the wake axis
      } else {
        c = {rng.uniform(0.25 * W, 0.75 * W),
             rng.uniform(water_top + 4 * rc, water_bottom - 4 * rc)};
        toward_stream = n * side;
      }
      if (c.x < 4 * rc || c.x > W - 4 * rc || c.y < water_top + 3.6 * rc ||
          c.y > water_bottom - 3.6 * rc)
        continue;
      SynthWhirl w;
      w.centre = c;
      w.core_radius = rc;
      w.strength = rng.uniform(1.8, 2.4);
      // The side next to the main stream moves with the stream.
      w.spin = dot(perp(toward_stream), sc.flow.direction) >= 0 ? 1 : -1;
      sc.flow.whirl = w;
    }
  }
  truth.flow = sc.flow;
  cv::Mat free_space;
  cv::bitwise_not(sc.obstacle, free_space);
  cv::distanceTransform(free_space, sc.clearance, cv::DIST_L2, cv::DIST_MASK_PRECISE);

  // Strokes.
  cv::Mat ink = cv::Mat::zeros(H, W, CV_32F);
  cv::Mat occ_far = cv::Mat::zeros(H, W, CV_8U), occ_near = cv::Mat::zeros(H, W, CV_8U);
  const int n_arcs = sc.flow.whirl ? std::max(3, o.strokes / 7) : 0;
  int made = 0, arcs = 0;
  for (int attempt = 0; attempt < o.strokes * 60 && made < o.strokes; ++attempt) {
    std::optional<Candidate> c;
    if (arcs < n_arcs && attempt % 3 == 0) {
      c = make_whirl_arc(sc, o, rng);
    } else {
      c = make_streaming(sc, o, rng, rng.chance(0.5));
    }
    if (!c || !placement_ok(*c, occ_far, occ_near, o.dense, o.max_stroke_width)) continue;
    if (c->style == StrokeStyle::kChiuJe) ++arcs;
    SynthStroke st;
    st.id = made++;
    st.style = c->style;
    st.centreline = c->line;
    st.width = c->width;
    st.ink_density = rng.uniform(0.55, 0.9);
    truth.strokes.push_back(st);
    for (std::size_t i = 0; i + 1 < c->line.size(); ++i) {
      const cv::Point a(cvRound(c->line[i].x), cvRound(c->line[i].y));
      const cv::Point b(cvRound(c->line[i + 1].x), cvRound(c->line[i + 1].y));
      const double w = c->width[i];
      cv::line(occ_far, a, b, cv::Scalar(255), std::max(1, cvRound(w + 10 + o.max_stroke_width)));
      cv::line(occ_near, a, b, cv::Scalar(255), std::max(1, cvRound(w + 2 + o.max_stroke_width)));
    }
  }
  for (auto& st : truth.strokes) {
    const auto r = paint_stroke(ink, st, rng.chance(o.dry_brush), rng);
    st.dry_brush_ratio = r.dry_ratio;
  }

  // Rocks and banks: dense ink masses with texture and soft edges.
  {
    cv::Mat mass;
    sc.obstacle.convertTo(mass, CV_32F, 1.0 / 255.0);
    cv::GaussianBlur(mass, mass, cv::Size(0, 0), 1.0);
    cv::Mat tex = smooth_noise(W, H, 6.0, rng), tex2 = smooth_noise(W, H, 25.0, rng);
    const double dens = rng.uniform(0.72, 0.88);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const double m = mass.at<float>(y, x);
        if (m <= 0) continue;
        const double a =
            m * dens *
            std::clamp(0.85 + 0.12 * tex.at<float>(y, x) + 0.1 * tex2.at<float>(y, x), 0.4, 1.0);
        float& px = ink.at<float>(y, x);
        px = static_cast<float>(1.0 - (1.0 - px) * (1.0 - a));
      }
  }
  if (o.faded > 0) ink *= (1.0 - 0.55 * o.faded);
  if (o.bleeding > 0) {
    cv::Mat blurred;
    cv::GaussianBlur(ink, blurred, cv::Size(0, 0), o.bleeding);
    ink = 0.35 * ink + 0.65 * blurred;
  }

  // Rice paper: warm tone, slow mottling, fibres, grain.
  cv::Mat fibre = cv::Mat::zeros(H, W, CV_32F);
  const int n_fibres = W * H / 500;
  for (int i = 0; i < n_fibres; ++i) {
    Vec2 p{rng.uniform(0, W), rng.uniform(0, H)};
    double a = rng.uniform(0, 2 * kPi);
    std::vector<cv::Point> pts{cv::Point(cvRound(p.x), cvRound(p.y))};
    const int segs = rng.integer(2, 4);
    for (int k = 0; k < segs; ++k) {
      a += rng.uniform(-0.6, 0.6);
      p += Vec2{std::cos(a), std::sin(a)} * rng.uniform(3.0, 8.0);
      pts.emplace_back(cvRound(p.x), cvRound(p.y));
    }
    const double v = rng.chance(0.7) ? rng.uniform(0.015, 0.04) : -rng.uniform(0.01, 0.025);
    cv::polylines(fibre, std::vector<std::vector<cv::Point>>{pts}, false, cv::Scalar(v), 1,
                  cv::LINE_AA);
  }
  cv::Mat mottle = smooth_noise(W, H, 40.0, rng);
  cv::Mat stain = cv::Mat::zeros(H, W, CV_32F);
  for (int i = 0; i < o.stains; ++i) {
    const Vec2 c{rng.uniform(0, W), rng.uniform(0, H)};
    const double r = rng.uniform(30.0, 100.0) * sc.scale;
    cv::Mat blob = cv::Mat::zeros(H, W, CV_32F);
    fill_polygon(blob, blob_outline(c, r, rng, 0.3), 1.0);
    cv::Mat ring;
    cv::GaussianBlur(blob, blob, cv::Size(0, 0), 6.0);
    ring = blob.mul(1.0 - blob) * 4.0;  // darker tide-line at the edge
    stain += rng.uniform(0.06, 0.14) * blob + 0.04 * ring;
  }
  cv::Mat light(H, W, CV_32F, cv::Scalar(1.0));
  if (o.uneven_lighting > 0) {
    const double ga = rng.uniform(0, 2 * kPi);
    const Vec2 gd{std::cos(ga), std::sin(ga)};
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const double gx = (dot(Vec2(x - W / 2.0, y - H / 2.0), gd) / std::max(W, H)) + 0.5;
        const double rx = (x - W / 2.0) / (W / 2.0), ry = (y - H / 2.0) / (H / 2.0);
        light.at<float>(y, x) = static_cast<float>(
            1.0 - o.uneven_lighting * (0.28 * gx + 0.18 * (rx * rx + ry * ry) / 2));
      }
  }
  const double paper[3] = {rng.uniform(188, 204), rng.uniform(212, 224),
                           rng.uniform(226, 236)};  // BGR
  const double stain_tint[3] = {0.9, 0.55, 0.3};
  const double ink_col[3] = {24, 22, 26};
  cv::Mat img(H, W, CV_8UC3);
  // Paper grain: own normal numbers, identical on every standard library.
  RandomStream grain_rng(o.seed + 77);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const double a =
          std::clamp(static_cast<double>(ink.at<float>(y, x)) + fibre.at<float>(y, x), 0.0, 1.0);
      const double l = light.at<float>(y, x);
      const double m = 3.0 * mottle.at<float>(y, x);
      const double s = stain.at<float>(y, x);
      const double g = grain_rng.normal(0.0, 1.6);
      cv::Vec3b& px = img.at<cv::Vec3b>(y, x);
      for (int ch = 0; ch < 3; ++ch) {
        const double pap = (paper[ch] + m) * (1.0 - s * stain_tint[ch]);
        const double v = (pap * (1.0 - a) + ink_col[ch] * a) * l + g;
        px[ch] = cv::saturate_cast<uchar>(v);
      }
    }
  if (o.jpeg_quality > 0) {
    std::vector<uchar> buf;
    cv::imencode(".jpg", img, buf, {cv::IMWRITE_JPEG_QUALITY, o.jpeg_quality});
    img = cv::imdecode(buf, cv::IMREAD_COLOR);
  }
  out.image = img;
  out.obstacle_mask = sc.obstacle;
  return out;
}

nlohmann::json SynthTruth::to_json() const {
  nlohmann::json j;
  j["format"] = "inkflow.synth_truth";
  j["version"] = 1;
  j["image"] = {{"width", options.width}, {"height", options.height}};
  j["options"] = options.to_json();
  j["flow"] = flow.to_json();
  j["flow_region"] = {flow_region.x, flow_region.y, flow_region.width, flow_region.height};
  j["strokes"] = nlohmann::json::array();
  for (const auto& s : strokes) {
    nlohmann::json w = nlohmann::json::array();
    for (double v : s.width) w.push_back(std::round(v * 1000) / 1000);
    j["strokes"].push_back({{"id", s.id},
                            {"style", to_string(s.style)},
                            {"centreline", points_to_json(s.centreline)},
                            {"width", w},
                            {"ink_density", s.ink_density * (1.0 - 0.55 * options.faded)},
                            {"dry_brush_ratio", s.dry_brush_ratio}});
  }
  j["obstacles"] = nlohmann::json::array();
  for (const auto& o : obstacles)
    j["obstacles"].push_back({{"kind", o.kind}, {"outline", points_to_json(o.outline)}});
  return j;
}

SynthTruth read_synth_truth(const nlohmann::json& j, const std::string& source) {
  SynthTruth t;
  if (j.contains("options"))
    t.options = options_from_json<SynthOptions>(j["options"], source + ": options");
  t.options.width = json_int(j.at("image"), "width", source + ": image");
  t.options.height = json_int(j.at("image"), "height", source + ": image");
  t.flow = SyntheticFlow::from_json(j.at("flow"), source + ": flow");
  const auto& r = json_array(j, "flow_region", source);
  t.flow_region = {r.at(0).get<int>(), r.at(1).get<int>(), r.at(2).get<int>(), r.at(3).get<int>()};
  for (const auto& s : json_array(j, "strokes", source)) {
    SynthStroke st;
    st.id = json_int(s, "id", source + ": strokes");
    const std::string style = s.value("style", "ping-po");
    if (style == "wan-jin") {
      st.style = StrokeStyle::kWanJin;
    } else if (style == "chiu-je") {
      st.style = StrokeStyle::kChiuJe;
    } else if (style == "ping-po") {
      st.style = StrokeStyle::kPingPo;
    } else {
      throw InputError(source + ": strokes " + std::to_string(st.id) + ": style",
                       "must be ping-po, wan-jin or chiu-je, found \"" + style + "\"");
    }
    st.centreline = json_points(json_array(s, "centreline", source + ": strokes"),
                                source + ": strokes: centreline");
    for (const auto& w : json_array(s, "width", source + ": strokes"))
      st.width.push_back(w.get<double>());
    st.ink_density = json_number(s, "ink_density", source + ": strokes");
    if (s.contains("dry_brush_ratio"))
      st.dry_brush_ratio = json_number(s, "dry_brush_ratio", source + ": strokes");
    t.strokes.push_back(st);
  }
  for (const auto& o : json_array(j, "obstacles", source))
    t.obstacles.push_back(
        {o.value("kind", "rock"), json_points(o.at("outline"), source + ": obstacles")});
  return t;
}

}  // namespace inkflow
