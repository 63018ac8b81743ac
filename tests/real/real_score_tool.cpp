// Development tool (not a test): extraction + water identification on the
// labelled real set, ink-level scores per painting, and overlays
// (water strokes blue, still strokes red, estimated water tinted) into a folder.
//   real_score OUT [NAME x,y,w,h | NAME k]: with NAME and a rectangle, only
//   that painting, scored with that rectangle instead of its label's, or with
//   the label's grown by k pixels on every side (shrunk when negative): how
//   much the result depends on the rectangle a user types. REAL_SCALE,
//   REAL_DIRECTION and REAL_GROW vary every painting (test::apply_variations);
//   REAL_EXTRACT is the extraction section (JSON), e.g. {"scale": 2}.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/animation/background.h"
#include "core/polygon_mask.h"
#include "stroke_extraction/extract_strokes.h"
#include "stroke_extraction/water_strokes.h"
#include "tests/real/real_set.h"

using namespace inkflow;

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : "real_score_out";
  std::filesystem::create_directories(out);
  const std::string only = argc > 3 ? argv[2] : "";
  for (const std::string& name : test::real_set_names()) {
    if (!only.empty() && name != only) continue;
    test::RealPainting p = test::load_real_painting(name);
    test::apply_variations(p);
    if (!only.empty()) {
      int x = 0, y = 0, w = 0, h = 0, by = 0;
      char rest = 0;
      if (std::sscanf(argv[3], "%d,%d,%d,%d", &x, &y, &w, &h) == 4 && w > 0 && h > 0) {
        test::use_rectangle(p, {x, y, w, h});
      } else if (std::sscanf(argv[3], "%d%c", &by, &rest) == 1) {
        test::use_rectangle(p, test::grown_rectangle(p, by));
      } else {
        std::fprintf(stderr, "real_score: bad rectangle '%s' (x,y,w,h, or pixels to grow by)\n",
                     argv[3]);
        return 2;
      }
    }
    FlowRegions regions;
    regions.rects.push_back(p.rect);
    // REAL_EXTRACT: the project's extraction section (JSON), e.g. {"scale": 2}.
    ExtractOptions eo;
    if (const char* e = std::getenv("REAL_EXTRACT"))
      eo = eo.with_json(nlohmann::json::parse(e), "REAL_EXTRACT");
    StrokeSet set = extract_strokes(p.painting, regions, eo);
    const cv::Mat region = region_mask(regions, p.painting.cols, p.painting.rows);
    const WaterIdentification id =
        identify_water_strokes(p.painting, region, set, p.direction, false, eo.effective().water);
    std::vector<SkeletalStroke> water;
    for (const auto& s : set.strokes)
      if (s.water) water.push_back(s);
    const cv::Mat moving = stroke_mask(water, p.painting.size(), 0);
    const test::RealScore sc = test::score_moving_ink(p, moving);
    // Estimated water vs labelled water.
    const double lab = cv::countNonZero(p.water), est = cv::countNonZero(id.water);
    const double both = cv::countNonZero(p.water & id.water);
    std::printf(
        "%-18s strokes %3zu water %3d | off-water %.3f  water moving %.3f (water ink %.0f) | mask "
        "P %.2f R %.2f\n",
        name.c_str(), set.strokes.size(), id.water_strokes, sc.off_water_fraction,
        sc.water_moving_fraction, sc.water_ink, est > 0 ? both / est : 0, lab > 0 ? both / lab : 0);
    if (std::getenv("REAL_SCORE_DUMP")) {
      for (std::size_t k = 0; k < set.strokes.size(); ++k) {
        const auto& f = id.features[k];
        const auto& sk = set.strokes[k].skeleton;
        Vec2 c;
        for (const Vec2& v : sk) c += v;
        c = c / static_cast<double>(sk.size());
        const bool lw = p.water.at<uchar>(cvRound(c.y), cvRound(c.x)) != 0;
        std::printf(
            "  %3zu at %4.0f,%4.0f lab %s len %5.1f w %4.1f asp %5.1f str %.2f inw %.2f al %.2f "
            "fam %.2f clut %.3f sid %.2f sc %.1f dens %.2f net %.2f -> %s\n",
            k, c.x, c.y, lw ? "W" : "-", f.length, set.strokes[k].mean_width, f.aspect,
            f.straightness, f.in_water, f.alignment, f.family, f.clutter, f.sides, f.side_contrast,
            set.strokes[k].ink_density, f.net_local, f.water ? "WATER" : f.reason.c_str());
      }
    }
    cv::Mat ov = p.painting.clone();
    cv::Mat tint(ov.size(), CV_8UC3, cv::Scalar(255, 200, 0));
    cv::Mat blend;
    cv::addWeighted(ov, 0.75, tint, 0.25, 0, blend);
    blend.copyTo(ov, id.water);
    for (std::size_t k = 0; k < set.strokes.size(); ++k) {
      std::vector<cv::Point> pts;
      for (const Vec2& v : set.strokes[k].skeleton) pts.emplace_back(cvRound(v.x), cvRound(v.y));
      cv::polylines(ov, pts, false,
                    set.strokes[k].water ? cv::Scalar(255, 0, 0) : cv::Scalar(0, 0, 255), 2);
      if (!id.features[k].water)
        cv::putText(ov, id.features[k].reason.substr(0, 3), pts.front(), cv::FONT_HERSHEY_PLAIN,
                    0.7, cv::Scalar(0, 0, 160));
    }
    cv::rectangle(ov, cv::Rect(p.rect.x, p.rect.y, p.rect.width, p.rect.height),
                  cv::Scalar(0, 200, 0), 1);
    cv::imwrite(out + "/" + name + ".png", ov);
    // The estimated water (white), the labelled water's outline (green) and
    // the ink masses (red), for checking the mask.
    cv::Mat m;
    cv::cvtColor(id.water, m, cv::COLOR_GRAY2BGR);
    m /= 2;
    cv::Mat masses(p.painting.size(), CV_8U, cv::Scalar(0));
    for (const InkMass& mass : set.obstacles) fill_polygon(masses, mass.outline, 255);
    m.setTo(cv::Scalar(0, 0, 200), masses & ~id.water);
    m.setTo(cv::Scalar(80, 80, 255), masses & id.water);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(p.water.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    cv::drawContours(m, contours, -1, cv::Scalar(0, 220, 0), 2);
    cv::imwrite(out + "/" + name + "_mask.png", m);
  }
  return 0;
}
