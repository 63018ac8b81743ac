#include "core/transfer/group_transfer.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/animation/background.h"
#include "core/error.h"

namespace inkflow {

GroupTile make_group_tile(int id, const std::vector<SkeletalStroke>& strokes,
                          const cv::Size& source_size, const Vec2& direction,
                          const GroupTransferOptions& o) {
  INKFLOW_CHECK(!strokes.empty() && norm(direction) > 0);
  GroupTile t;
  t.id = id;
  t.strokes = strokes;
  t.direction = normalized(direction);
  const cv::Mat ink = stroke_mask(strokes, source_size, 0);
  t.ink_area = cv::countNonZero(ink);
  cv::Mat omega = group_mask(ink, o.close_radius);
  if (o.paper_margin > 0)
    cv::dilate(omega, omega,
               cv::getStructuringElement(cv::MORPH_ELLIPSE,
                                         {2 * o.paper_margin + 1, 2 * o.paper_margin + 1}));
  t.box = cv::boundingRect(omega);
  INKFLOW_CHECK(t.box.area() > 0);
  t.omega = omega(t.box).clone();
  const cv::Moments m = cv::moments(t.omega, true);
  t.omega_area = m.m00;
  t.centre = {t.box.x + m.m10 / m.m00 + 0.5, t.box.y + m.m01 / m.m00 + 0.5};
  return t;
}

cv::Mat similarity_matrix(const Similarity& t) {
  const Vec2 ex = t.apply_direction({1, 0}), ey = t.apply_direction({0, 1});
  const Vec2 o = t.apply({0, 0});
  cv::Mat m = (cv::Mat_<double>(2, 3) << ex.x, ey.x, o.x, ex.y, ey.y, o.y);
  return m;
}

namespace {

/// M with its input shifted by in (source pixels) and its output by -out.
cv::Mat shifted(const cv::Mat& m, const cv::Point& in, const cv::Point& out) {
  cv::Mat r = m.clone();
  r.at<double>(0, 2) += m.at<double>(0, 0) * in.x + m.at<double>(0, 1) * in.y - out.x;
  r.at<double>(1, 2) += m.at<double>(1, 0) * in.x + m.at<double>(1, 1) * in.y - out.y;
  return r;
}

}  // namespace

std::optional<PlacedOmega> place_omega(const GroupTile& tile, const Similarity& t,
                                       const cv::Size& target) {
  INKFLOW_CHECK(t.scale > 0 && !tile.omega.empty());
  const cv::Mat m = similarity_matrix(t);
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& [cx, cy] :
       {std::pair{0, 0}, std::pair{tile.box.width, 0}, std::pair{0, tile.box.height},
        std::pair{tile.box.width, tile.box.height}}) {
    const double sx = tile.box.x + cx, sy = tile.box.y + cy;
    const double X = m.at<double>(0, 0) * sx + m.at<double>(0, 1) * sy + m.at<double>(0, 2);
    const double Y = m.at<double>(1, 0) * sx + m.at<double>(1, 1) * sy + m.at<double>(1, 2);
    x0 = std::min(x0, X), y0 = std::min(y0, Y), x1 = std::max(x1, X), y1 = std::max(y1, Y);
  }
  // Two pixels of room for the resampling's spread, then the mask's own extent.
  const cv::Rect box(static_cast<int>(std::floor(x0)) - 2, static_cast<int>(std::floor(y0)) - 2,
                     static_cast<int>(std::ceil(x1) - std::floor(x0)) + 5,
                     static_cast<int>(std::ceil(y1) - std::floor(y0)) + 5);
  const cv::Rect image(0, 0, target.width, target.height);
  const cv::Rect clipped = box & image;
  if (clipped.area() == 0) return std::nullopt;
  // Ω is warped whole, not only where the box meets the image: a piece of
  // it beyond the border, apart from the rest (a stroke of the group lying
  // off by itself), must refuse the placement too.
  cv::Mat warped;
  cv::warpAffine(tile.omega, warped, shifted(m, tile.box.tl(), box.tl()), box.size(),
                 cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(0));
  const cv::Mat whole = warped >= 128;
  // Ω must keep one pixel of ∂Ω inside the image on every side.
  const cv::Rect inner(1, 1, target.width - 2, target.height - 2);
  const cv::Rect used = cv::boundingRect(whole);
  if (used.area() == 0) return std::nullopt;
  const cv::Rect in_image(used.x + box.x, used.y + box.y, used.width, used.height);
  if ((in_image & inner) != in_image) return std::nullopt;
  PlacedOmega p;
  p.mask = whole(clipped - box.tl()).clone();
  p.box = clipped;
  return p;
}

GroupTransferResult transfer_groups(const cv::Mat& source, const std::vector<GroupTile>& tiles,
                                    const std::vector<GroupPlacement>& placements,
                                    const cv::Mat& target, const GroupTransferOptions& o) {
  INKFLOW_CHECK(source.type() == CV_8UC3 && target.type() == CV_8UC3);
  GroupTransferResult r;
  r.composite = target.clone();
  r.omega = cv::Mat::zeros(target.size(), CV_8U);
  for (std::size_t k = 0; k < placements.size(); ++k) {
    const GroupPlacement& pl = placements[k];
    INKFLOW_CHECK(pl.tile >= 0 && pl.tile < static_cast<int>(tiles.size()));
    const GroupTile& tile = tiles[pl.tile];
    const std::optional<PlacedOmega> om = place_omega(tile, pl.transform, target.size());
    INKFLOW_CHECK(om.has_value());
    // The source's pixels under the placement, in the placed box.
    cv::Mat src;
    cv::warpAffine(source, src, shifted(similarity_matrix(pl.transform), {0, 0}, om->box.tl()),
                   om->box.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
    cv::Mat dst = r.composite(om->box);
    PoissonBlendReport rep;
    const cv::Mat blended = poisson_blend(src, dst, om->mask, o.blend, &rep);
    blended.copyTo(dst);
    r.omega(om->box) |= om->mask;
    r.blend.iterations = std::max(r.blend.iterations, rep.iterations);
    r.blend.residual = std::max(r.blend.residual, rep.residual);
    r.blend.unknowns += rep.unknowns;
    for (const SkeletalStroke& s : tile.strokes) {
      SkeletalStroke moved = transform_stroke(s, pl.transform, target.size());
      moved.id = static_cast<int>(r.strokes.size());
      moved.water = true;
      r.strokes.push_back(std::move(moved));
      r.placement_of.push_back(static_cast<int>(k));
    }
  }
  return r;
}

}  // namespace inkflow
