#include "core/edit_session.h"

#include <opencv2/imgproc.hpp>

#include <chrono>

#include "core/brush_mask.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/polygon_mask.h"
#include "core/regions.h"

namespace inkflow {

EditSession::EditSession(EditInputs inputs, Project project, std::string path)
    : inputs_(std::move(inputs)), history_(std::move(project)), path_(std::move(path)) {
  INKFLOW_CHECK(!inputs_.painting.empty());
}

EditView EditSession::view(const Project& p, bool warm, int max_steps) {
  const auto t0 = std::chrono::steady_clock::now();
  const cv::Mat& painting = inputs_.painting;
  const cv::Size size = painting.size();
  const nlohmann::json j = p.to_json();
  // The regions and their strokes.
  const std::string strokes_key = nlohmann::json{j["regions"], j["polygons"]}.dump();
  if (strokes_key != strokes_key_) {
    const FlowRegions regions{p.regions, p.polygons};
    region_ = (p.regions.empty() && p.polygons.empty())
                  ? cv::Mat(size, CV_8U, cv::Scalar(255))
                  : region_mask(regions, size.width, size.height);
    const cv::Rect b = cv::boundingRect(region_);
    field_rect_ =
        b.empty() ? Rect{0, 0, size.width, size.height} : Rect{b.x, b.y, b.width, b.height};
    strokes_ = inputs_.strokes ? inputs_.strokes(regions) : StrokeSet{};
    strokes_key_ = strokes_key;
    water_key_.clear();
  }
  // The water (drawn or estimated, then brushed) and the strokes that move in it.
  const std::string water_key = nlohmann::json{j["water"], j["direction"], j["relation"]}.dump();
  if (water_key != water_key_) {
    IdentifiedWater id;
    cv::Mat drawn;
    if (!p.water_polygons.empty()) drawn = polygons_mask(p.water_polygons, size) & region_;
    if (inputs_.identify) {
      if (!p.water_brush.empty() && drawn.empty())
        drawn = inputs_.identify(strokes_, region_, {}).water.clone();
      if (!p.water_brush.empty()) {
        paint_brush(drawn, p.water_brush);
        drawn &= region_;
      }
      id = inputs_.identify(strokes_, region_, drawn);
    } else {
      id.strokes = strokes_;
      id.water = drawn.empty() ? region_.clone() : drawn;
      if (!p.water_brush.empty()) paint_brush(id.water, p.water_brush);
    }
    water_ = id.water.empty() ? cv::Mat::zeros(size, CV_8U) : id.water & region_;
    moving_ = id.strokes;
    moving_.strokes.clear();
    for (const auto& s : id.strokes.strokes)
      if (s.water) moving_.strokes.push_back(s);
    moving_count_ = static_cast<int>(moving_.strokes.size());
    water_key_ = water_key;
    obstacle_key_.clear();
  }
  // The obstacles: the mask file, polygons, the extracted ink masses, the brush.
  const std::string obstacle_key = j["obstacles"].dump();
  if (obstacle_key != obstacle_key_) {
    obstacles_ = cv::Mat::zeros(size, CV_8U);
    if (!p.obstacle_mask.empty()) {
      const cv::Mat m = read_image_gray(p.resolve(p.obstacle_mask));
      if (m.size() != size)
        throw InputError(p.resolve(p.obstacle_mask), "is not the painting's size");
      obstacles_ |= m > 0;
    }
    for (const auto& poly : p.obstacle_polygons) fill_polygon(obstacles_, poly);
    if (p.extracted_obstacles && strokes_.image_width > 0 && strokes_.image_height > 0)
      obstacles_ |= obstacle_mask_from_strokes(strokes_);
    paint_brush(obstacles_, p.obstacle_brush);
    obstacle_key_ = obstacle_key;
    builder_key_.clear();
  }
  // The field: stage 1 once per strokes, obstacles and stage-1 options.
  NullProgress np;
  const std::string builder_key = strokes_key_ + water_key_ + obstacle_key_;
  if (!builder_ || builder_key != builder_key_ || !builder_->compatible(p.field)) {
    builder_ = std::make_unique<FieldBuilder>(moving_, field_rect_, obstacles_, p.field, np);
    builder_key_ = builder_key;
    warm = false;
  }
  EditView v;
  v.region = region_;
  v.water = water_;
  v.obstacles = obstacles_;
  v.field_rect = field_rect_;
  const FieldEdits edits = project_field_edits(p, size);
  v.freeze = edits.freeze;
  v.field = builder_->build(edits, p.field, np, warm, max_steps);
  v.water_strokes = moving_count_;
  v.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return v;
}

}  // namespace inkflow
