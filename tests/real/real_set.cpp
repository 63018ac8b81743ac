#include "tests/real/real_set.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "core/polygon_mask.h"
#include "core/project.h"
#include "stroke_extraction/ink_density.h"

namespace inkflow::test {

namespace fs = std::filesystem;

std::string real_set_dir() {
  return std::string(INKFLOW_SOURCE_DIR) + "/tests/data/real";
}

std::vector<std::string> real_set_names() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(real_set_dir()))
    if (e.path().extension() == ".json") out.push_back(e.path().stem().string());
  std::sort(out.begin(), out.end());
  return out;
}

namespace {
cv::Mat fill(const nlohmann::json& polys, cv::Size size, const std::string& src) {
  std::vector<Polyline> list;
  for (std::size_t i = 0; i < polys.size(); ++i)
    list.push_back(json_points(polys[i], src + " " + std::to_string(i)));
  return polygons_mask(list, size);
}
/// Ink weight of a painting: its density above the paper's noise, else 0.
/// The ruler the scores are taken with is fixed here, as it was when the set
/// was labelled (the extraction's defaults then), so that a change to the
/// extraction's density does not move the ruler too.
cv::Mat ink_weight(const cv::Mat& painting) {
  InkDensityOptions ruler;
  ruler.block = 32;
  ruler.paper_percentile = 0.9;
  ruler.paper_tolerance = 0.9;
  ruler.denoise_sigma = 0;
  ruler.local_paper_radius = 0;
  const InkDensity d = compute_ink_density(painting, ruler);
  const double floor = std::max(0.06, 3 * d.noise);
  cv::Mat ink = d.density.clone();
  ink.setTo(0.f, d.density < floor);
  return ink;
}
}  // namespace

void use_rectangle(RealPainting& p, const Rect& rect) {
  const cv::Rect image(0, 0, p.painting.cols, p.painting.rows);
  cv::Mat old_rect(p.painting.size(), CV_8U, cv::Scalar(0)), new_rect = old_rect.clone();
  old_rect(cv::Rect(p.rect.x, p.rect.y, p.rect.width, p.rect.height) & image).setTo(255);
  const cv::Rect r = cv::Rect(rect.x, rect.y, rect.width, rect.height) & image;
  new_rect(r).setTo(255);
  const cv::Mat dont_care = old_rect & ~p.water & ~p.land;
  p.rect = {r.x, r.y, r.width, r.height};
  p.water &= new_rect;
  p.land = new_rect & ~p.water & ~dont_care;
}

Rect grown_rectangle(const RealPainting& p, int by) {
  const int x0 = std::max(0, p.rect.x - by), y0 = std::max(0, p.rect.y - by);
  const int x1 = std::min(p.painting.cols, p.rect.x + p.rect.width + by);
  const int y1 = std::min(p.painting.rows, p.rect.y + p.rect.height + by);
  return {x0, y0, std::max(1, x1 - x0), std::max(1, y1 - y0)};
}

void rescale(RealPainting& p, double scale) {
  INKFLOW_CHECK(scale > 0);
  const cv::Size size(std::max(1, cvRound(p.painting.cols * scale)),
                      std::max(1, cvRound(p.painting.rows * scale)));
  cv::Mat painting;
  cv::resize(p.painting, painting, size, 0, 0, scale < 1 ? cv::INTER_AREA : cv::INTER_CUBIC);
  cv::Mat water, land;
  cv::resize(p.water, water, size, 0, 0, cv::INTER_NEAREST);
  cv::resize(p.land, land, size, 0, 0, cv::INTER_NEAREST);
  p.painting = painting;
  p.water = water;
  p.land = land;
  p.rect = {cvRound(p.rect.x * scale), cvRound(p.rect.y * scale), cvRound(p.rect.width * scale),
            cvRound(p.rect.height * scale)};
  p.rect.width = std::min(p.rect.width, size.width - p.rect.x);
  p.rect.height = std::min(p.rect.height, size.height - p.rect.y);
  p.ink = ink_weight(p.painting);
  for (Polyline& line : p.water_strokes)
    for (Vec2& v : line) v = v * scale;
}

void rotate_quarter(RealPainting& p, int quarters) {
  quarters = ((quarters % 4) + 4) % 4;
  for (int q = 0; q < quarters; ++q) {
    // 90 degrees clockwise (y down): (x, y) -> (H - 1 - y, x).
    const int H = p.painting.rows;
    cv::rotate(p.painting, p.painting, cv::ROTATE_90_CLOCKWISE);
    cv::rotate(p.water, p.water, cv::ROTATE_90_CLOCKWISE);
    cv::rotate(p.land, p.land, cv::ROTATE_90_CLOCKWISE);
    cv::rotate(p.ink, p.ink, cv::ROTATE_90_CLOCKWISE);
    p.rect = {H - (p.rect.y + p.rect.height), p.rect.x, p.rect.height, p.rect.width};
    p.direction = {-p.direction.y, p.direction.x};
    for (Polyline& line : p.water_strokes)
      for (Vec2& v : line) v = {H - 1 - v.y, v.x};
  }
}

void mirror(RealPainting& p) {
  const int W = p.painting.cols;
  cv::flip(p.painting, p.painting, 1);
  cv::flip(p.water, p.water, 1);
  cv::flip(p.land, p.land, 1);
  cv::flip(p.ink, p.ink, 1);
  p.rect.x = W - (p.rect.x + p.rect.width);
  p.direction.x = -p.direction.x;
  for (Polyline& line : p.water_strokes)
    for (Vec2& v : line) v.x = W - 1 - v.x;
}

RealPainting load_real_painting(const std::string& name) {
  const std::string path = real_set_dir() + "/" + name + ".json";
  const nlohmann::json j = read_json_file(path);
  RealPainting p;
  p.name = name;
  p.image = real_set_dir() + "/" + j.at("painting").get<std::string>();
  p.kind = j.value("kind", "");
  p.blank = j.value("blank", false);
  const auto& r = j.at("rect");
  p.rect = {r[0].get<int>(), r[1].get<int>(), r[2].get<int>(), r[3].get<int>()};
  p.direction = {j.at("direction")[0].get<double>(), j.at("direction")[1].get<double>()};
  p.painting = read_image_bgr(p.image);
  const cv::Size size = p.painting.size();
  const cv::Mat water = fill(j.at("water"), size, path + ": water");
  const cv::Mat not_water = fill(j.value("not_water", nlohmann::json::array()), size, path);
  const cv::Mat dont_care = fill(j.value("dont_care", nlohmann::json::array()), size, path);
  cv::Mat rect = cv::Mat::zeros(size, CV_8U);
  rect(cv::Rect(p.rect.x, p.rect.y, p.rect.width, p.rect.height)).setTo(255);
  p.ink = ink_weight(p.painting);
  // Objects (boats, figures): their ink is not water, the paper round it is.
  cv::Mat objects = fill(j.value("objects", nlohmann::json::array()), size, path);
  cv::Mat object_ink = objects & (p.ink > 0);
  cv::dilate(object_ink, object_ink, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));
  object_ink &= objects;
  p.water = water & ~not_water & ~dont_care & ~object_ink & rect;
  const nlohmann::json traced = j.value("water_strokes", nlohmann::json::array());
  for (std::size_t i = 0; i < traced.size(); ++i)
    p.water_strokes.push_back(
        json_points(traced[i], path + ": water_strokes " + std::to_string(i)));
  p.land = rect & ~p.water & ~dont_care;
  return p;
}

void relevel(RealPainting& p, double offset, double gain, double gamma) {
  // out = 255 (offset + gain (in / 255)^gamma): a paler, flatter or darker scan
  // of the same painting (the labels' ink weights stay the original's).
  cv::Mat f;
  p.painting.convertTo(f, CV_32F, 1.0 / 255);
  if (gamma != 1.0) cv::pow(f, gamma, f);
  f.convertTo(f, -1, gain, offset);  // every channel (a MatExpr warns on 3 channels)
  f.convertTo(p.painting, CV_8U, 255.0);
}

void apply_variations(RealPainting& p) {
  if (const char* l = std::getenv("REAL_LEVELS")) {
    double offset = 0, gain = 1, gamma = 1;
    std::sscanf(l, "%lf,%lf,%lf", &offset, &gain, &gamma);
    relevel(p, offset, gain, gamma);
  }
  if (const char* k = std::getenv("REAL_SCALE")) rescale(p, std::atof(k));
  if (const char* d = std::getenv("REAL_DIRECTION"))
    std::sscanf(d, "%lf,%lf", &p.direction.x, &p.direction.y);
  if (const char* g = std::getenv("REAL_GROW")) use_rectangle(p, grown_rectangle(p, std::atoi(g)));
  if (const char* f = std::getenv("REAL_FLIP"); f && std::atoi(f)) mirror(p);
  if (const char* q = std::getenv("REAL_ROTATE")) rotate_quarter(p, std::atoi(q) / 90);
  if (const char* q = std::getenv("REAL_JPEG"); q && std::atoi(q) > 0) {
    std::vector<uchar> bytes;
    cv::imencode(".jpg", p.painting, bytes, {cv::IMWRITE_JPEG_QUALITY, std::atoi(q)});
    p.painting = cv::imdecode(bytes, cv::IMREAD_COLOR);
  }
}

double traced_strokes_moving(const RealPainting& p, const cv::Mat& moving, double reach) {
  cv::Mat near;
  const int r = static_cast<int>(std::ceil(reach));
  cv::dilate(moving != 0, near,
             cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * r + 1, 2 * r + 1}));
  double all = 0, hit = 0;
  for (const Polyline& line : p.water_strokes)
    for (const Vec2& v : resample_polyline(line, 1.0)) {
      const int x = std::clamp(cvRound(v.x), 0, near.cols - 1);
      const int y = std::clamp(cvRound(v.y), 0, near.rows - 1);
      all += 1;
      hit += near.at<uchar>(y, x) != 0;
    }
  return all > 0 ? hit / all : 0;
}

std::string write_real_project(const RealPainting& r, const std::string& tag,
                               const nlohmann::json& extraction) {
  const fs::path dir = fs::temp_directory_path() / ("inkflow_" + tag + "_" + r.name);
  fs::create_directories(dir);
  write_image((dir / "painting.png").string(), r.painting);
  Project p;
  p.painting = "painting.png";
  p.regions = {r.rect};
  p.field.direction = r.direction;
  p.extraction = extraction;
  if (const char* e = std::getenv("REAL_EXTRACT")) p.extraction = nlohmann::json::parse(e);
  const std::string file = (dir / "project.json").string();
  write_project(file, p);
  // REAL_ANIMATE: a JSON merge patch on the project's "animation" section.
  if (const char* a = std::getenv("REAL_ANIMATE")) {
    nlohmann::json j = read_json_file(file);
    j["animation"].merge_patch(nlohmann::json::parse(a));
    write_json_file(file, j);
  }
  return file;
}

double ink_over(const cv::Mat& ink, const cv::Mat& mask) {
  cv::Mat m;
  cv::Mat(mask != 0).convertTo(m, CV_32F, 1.0 / 255);
  return cv::sum(ink.mul(m))[0];
}

RealScore score_moving_ink(const RealPainting& p, const cv::Mat& moving) {
  INKFLOW_CHECK(moving.type() == CV_8UC1 && moving.size() == p.painting.size());
  RealScore s;
  const double on_land = ink_over(p.ink, moving & p.land);
  const double on_water = ink_over(p.ink, moving & p.water);
  s.moving_ink = on_land + on_water;
  s.off_water_fraction = s.moving_ink > 1 ? on_land / s.moving_ink : 0;
  s.water_ink = ink_over(p.ink, p.water);
  s.water_moving_fraction = s.water_ink > 0 ? on_water / s.water_ink : 0;
  return s;
}

}  // namespace inkflow::test
