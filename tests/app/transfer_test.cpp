// inkflow transfer as a user runs it (issue 14, "Measured"): groups of a
// synthetic painting with painted water carried onto blank warm paper. The
// composite's paper keeps the target's tone, the ink keeps its mass,
// extraction on the composite finds the transferred strokes again, and the
// target's project animates as every project must (frame 0 is the
// composite, no pops, the ink density held, nothing moves outside the
// region); --fill tiles a water polygon.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

#include "app/pipeline/animation_pipeline.h"
#include "app/pipeline/frame_renderer.h"
#include "app/pipeline/transfer_pipeline.h"
#include "core/animation/background.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "core/regions.h"
#include "core/stroke_io.h"
#include "stroke_extraction/extract_strokes.h"
#include "tests/core/animation/pop_check.h"
#include "tests/fixtures/synthetic_project.h"
#include "tests/stroke_extraction/extraction_scoring.h"

namespace inkflow {
namespace {

namespace fs = std::filesystem;

cv::Mat grey64(const cv::Mat& bgr) {
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  g.convertTo(g, CV_64F);
  return g;
}

/// Warm, unevenly lit blank paper with a little grain (the target).
cv::Mat blank_paper(cv::Size size) {
  cv::Mat img(size, CV_8UC3);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x)
      img.at<cv::Vec3b>(y, x) =
          cv::Vec3b(static_cast<uchar>(168 + x / 40), static_cast<uchar>(190 + y / 50),
                    static_cast<uchar>(212 + x / 80));
  cv::Mat grain(size, CV_8UC3);
  cv::theRNG().state = 7;
  cv::randn(grain, cv::Scalar::all(0), cv::Scalar::all(1.5));
  cv::add(img, grain, img, cv::noArray(), CV_8UC3);
  return img;
}

struct Transferred {
  test::SyntheticProject source;
  std::string folder, target, project;
  pipeline::TransferSummary summary;
};

/// The source project (a synthetic painting, its strokes extracted) and a
/// blank target in a temporary folder; the transfer run on them.
Transferred run(const std::string& name,
                const std::function<void(pipeline::TransferRequest&)>& set) {
  Transferred t;
  SynthOptions o;
  o.seed = 23;
  o.strokes = 40;
  o.rocks = 0;
  t.source = test::write_synthetic_project(o, "inkflow_transfer_src_" + name);
  t.folder = (fs::temp_directory_path() / ("inkflow_transfer_" + name)).string();
  fs::remove_all(t.folder);
  fs::create_directories(t.folder);
  t.target = t.folder + "/blank.png";
  write_image(t.target, blank_paper({720, 540}));
  pipeline::TransferRequest rq;
  rq.from = t.source.file;
  rq.to = t.target;
  rq.out = t.project = t.folder + "/project.json";
  set(rq);
  NullProgress np;
  t.summary = pipeline::run_transfer(rq, np);
  return t;
}

/// Every group of the source, by id.
std::vector<int> all_groups(const test::SyntheticProject& sp) {
  NullProgress np;
  const auto sc = pipeline::prepare_animation(sp.project, sp.file, std::nullopt, std::nullopt, np);
  std::vector<int> ids;
  for (std::size_t k = 0; k < sc->groups.groups.size(); ++k) ids.push_back(static_cast<int>(k));
  return ids;
}

/// The transferred strokes as the extraction tests' truth (centreline, width).
std::vector<SynthStroke> as_truth(const std::vector<SkeletalStroke>& strokes) {
  std::vector<SynthStroke> truth;
  for (const auto& s : strokes) {
    SynthStroke ts;
    ts.id = s.id;
    ts.centreline = resample_polyline(s.skeleton, 1.0);
    const std::vector<double> arc = cumulative_arc_length(s.skeleton);
    for (const Vec2& q : ts.centreline) {
      const PolylineProjection pr = project_onto_polyline(q, s.skeleton, arc);
      ts.width.push_back(s.width[std::min(pr.segment, s.width.size() - 1)]);
    }
    truth.push_back(std::move(ts));
  }
  return truth;
}

TEST(Transfer, PlacedGroupsKeepTheirInkTakeThePapersToneAndExtractAgain) {
  std::vector<int> ids;
  const double place_scale = 0.8;  // the placement's scale: the ink mass scales by its square
  const Transferred t = run("place", [&](pipeline::TransferRequest& rq) {
    SynthOptions o;
    o.seed = 23;
    o.strokes = 40;
    o.rocks = 0;
    ids = all_groups(test::write_synthetic_project(o, "inkflow_transfer_src_ids"));
    // The first four groups, together, shrunk and turned.
    rq.groups.assign(ids.begin(), ids.begin() + std::min<std::size_t>(4, ids.size()));
    rq.places.push_back({{360, 270}, place_scale, 12, "360,270,0.8,12"});
  });
  ASSERT_GE(ids.size(), 4u);
  const Project p = pipeline::read_project_file(t.project);
  const cv::Mat composite = read_image_bgr(p.resolve(p.painting));
  const cv::Mat target = read_image_bgr(t.target);
  const StrokeSet moved = read_strokes_file(p.resolve(p.strokes));
  ASSERT_EQ(static_cast<int>(moved.strokes.size()), t.summary.strokes);
  ASSERT_GE(moved.strokes.size(), 4u);
  // The paper inside Ω (Ω rebuilt as the transfer builds it: the flesh
  // closed and padded), 2 px clear of the flesh: the target's tone.
  const GroupTransferOptions go;
  cv::Mat omega = group_mask(stroke_mask(moved.strokes, target.size(), 0), go.close_radius);
  cv::dilate(omega, omega,
             cv::getStructuringElement(cv::MORPH_ELLIPSE,
                                       {2 * go.paper_margin + 1, 2 * go.paper_margin + 1}));
  const cv::Mat near = omega & ~stroke_mask(moved.strokes, target.size(), 2);
  ASSERT_GT(cv::countNonZero(near), 1000);
  const cv::Mat gc = grey64(composite), gt = grey64(target);
  const double paper_err = cv::mean(cv::abs(gc - gt), near)[0];
  // Ink mass relative to each one's paper, sum of (1 - I / paper) over the
  // strokes (unclamped: the grain cancels): the source's strokes on the
  // synthetic paper (inpainted under them) against the composite's on the target's
  // paper (its grain smoothed away).
  const cv::Mat src = read_image_bgr(t.source.project.resolve(t.source.project.painting));
  const cv::Mat gs = grey64(src);
  NullProgress np;
  double src_mass = 0, out_mass = 0;
  {
    const auto sc = pipeline::prepare_animation(t.source.project, t.source.file, std::nullopt,
                                                std::nullopt, np);
    std::vector<SkeletalStroke> chosen;
    for (int id : p.transfer["groups"].get<std::vector<int>>())
      for (int m : sc->groups.groups[id].members()) chosen.push_back(sc->strokes.strokes[m]);
    const cv::Mat on = stroke_mask(chosen, src.size(), 3);
    // The source's paper under its strokes: the strokes inpainted away, smoothed.
    cv::Mat g8, paper_s;
    cv::cvtColor(src, g8, cv::COLOR_BGR2GRAY);
    cv::inpaint(g8, stroke_mask(sc->strokes.strokes, src.size(), 4), paper_s, 5, cv::INPAINT_TELEA);
    paper_s.convertTo(paper_s, CV_64F);
    cv::GaussianBlur(paper_s, paper_s, {0, 0}, 3);
    for (int y = 0; y < src.rows; ++y)
      for (int x = 0; x < src.cols; ++x)
        if (on.at<uchar>(y, x)) src_mass += 1 - gs.at<double>(y, x) / paper_s.at<double>(y, x);
    src_mass *= place_scale * place_scale;
    const cv::Mat on_target = stroke_mask(moved.strokes, target.size(), 3);
    cv::Mat paper_t;  // the target's paper without its grain
    cv::GaussianBlur(gt, paper_t, {0, 0}, 3);
    for (int y = 0; y < target.rows; ++y)
      for (int x = 0; x < target.cols; ++x)
        if (on_target.at<uchar>(y, x))
          out_mass += 1 - gc.at<double>(y, x) / paper_t.at<double>(y, x);
  }
  // Extraction on the composite, scored as the extraction tests score:
  // the transferred strokes are the truth.
  const std::vector<SynthStroke> truth = as_truth(moved.strokes);
  const StrokeSet found = extract_strokes(composite, {p.regions, p.polygons},
                                          ExtractOptions().with_json(p.extraction, t.project));
  const testing::ExtractionScore sc = testing::score_extraction(truth, found.strokes);
  std::printf(
      "transfer: %d strokes in %d placements; paper in Ω (%d px) off the target by %.2f grey; ink "
      "mass %.1f vs source %.1f (scaled) = %.1f %%; extraction on the composite recovers %d / %d "
      "(%.1f %%), precision %.2f\n",
      t.summary.strokes, t.summary.placements, cv::countNonZero(near), paper_err, out_mass,
      src_mass, 100 * out_mass / src_mass, sc.recovered, sc.true_strokes, 100 * sc.recall,
      sc.precision);
  EXPECT_LE(paper_err, 3.0);
  EXPECT_NEAR(out_mass / src_mass, 1.0, 0.15);
  EXPECT_GE(sc.recall, 0.9);

  // The target's project animates as every project does.
  const auto scene = pipeline::prepare_animation(p, t.project, std::nullopt, 1u, np);
  ASSERT_EQ(scene->strokes.strokes.size(), moved.strokes.size());
  pipeline::FrameRenderer r(*scene, composite.cols, composite.rows);
  const cv::Mat f0 = r.render(0);
  cv::Mat d0;
  cv::absdiff(f0, composite, d0);
  const double mad0 = cv::mean(d0)[0];
  auto ink = [&](const cv::Mat& f) {
    cv::Mat d = cv::max(grey64(scene->background) - grey64(f), 0.0);
    d.setTo(0, scene->region == 0);
    return cv::sum(d)[0];
  };
  const double ink0 = ink(f0);
  double lo = 1e9, hi = 0;
  int outside = 0, moving = 0;
  for (int fr = 0; fr < 1800; fr += 10) {
    const cv::Mat f = r.render(fr);
    const double c = ink(f) / ink0;
    lo = std::min(lo, c), hi = std::max(hi, c);
    cv::Mat d;
    cv::absdiff(f, f0, d);
    cv::cvtColor(d, d, cv::COLOR_BGR2GRAY);
    outside += cv::countNonZero((d > 0) & (scene->region == 0));
    moving += cv::countNonZero((d > 8) & scene->region) > 0;
  }
  std::printf(
      "target animation: frame 0 vs the composite %.4f grey; ink over 60 s %.3f..%.3f of frame "
      "0; pixels changed outside the region %d; frames with moving ink %d / 180\n",
      mad0, lo, hi, outside, moving);
  EXPECT_LE(mad0, 0.5);
  test::expect_no_pops(*scene->timeline, 900);
  EXPECT_GE(lo, 0.8);
  EXPECT_LE(hi, 1.2);
  EXPECT_EQ(outside, 0);
  EXPECT_GE(moving, 150);
}

TEST(Transfer, FillTilesTheWaterPolygonNoDenserThanTheSource) {
  const Transferred t = run("fill", [&](pipeline::TransferRequest& rq) {
    rq.groups = {0, 1, 2};
    const std::string poly = fs::path(rq.to).parent_path().string() + "/water.json";
    write_json_file(poly, nlohmann::json::parse("[[0,150],[720,120],[720,400],[360,430],[0,400]]"));
    rq.fill = poly;
    rq.fill_options.seed = 5;
  });
  const Project p = pipeline::read_project_file(t.project);
  ASSERT_EQ(p.polygons.size(), 1u);
  ASSERT_EQ(p.water_polygons.size(), 1u);
  const cv::Mat composite = read_image_bgr(p.resolve(p.painting));
  const cv::Mat target = read_image_bgr(t.target);
  const cv::Mat region = region_mask({p.regions, p.polygons}, target.cols, target.rows);
  cv::Mat d;
  cv::absdiff(composite, target, d);
  std::printf("fill: %d placements, %d strokes; ink covers %.3f of the polygon (source %.3f)\n",
              t.summary.placements, t.summary.strokes, t.summary.coverage,
              t.summary.source_density);
  EXPECT_GE(t.summary.placements, 5);
  EXPECT_LE(t.summary.coverage, t.summary.source_density * 1.05);
  EXPECT_GE(t.summary.coverage, t.summary.source_density * 0.5);
  EXPECT_EQ(cv::norm(d, cv::NORM_INF, region == 0), 0);  // the composite changed only inside
  // The record holds what repeats the run.
  EXPECT_EQ(p.transfer["fill_options"]["seed"].get<int>(), 5);
  EXPECT_EQ(static_cast<int>(p.transfer["placements"].size()), t.summary.placements);
}

TEST(Transfer, TheBundledBlankLakeIsFilledFromLanYingsRipples) {
  // The README's sample: Lan Ying's lake ripples tiled over Xie Shichen's
  // bare lake (samples/, so it runs in a user's clone).
  const std::string root = INKFLOW_SOURCE_DIR;
  const std::string folder = (fs::temp_directory_path() / "inkflow_transfer_sample").string();
  fs::remove_all(folder);
  fs::create_directories(folder);
  pipeline::TransferRequest rq;
  rq.from = root + "/samples/lanying_lake/project.json";
  rq.to = root + "/samples/xieshichen_lake/xieshichen_lake_01.jpg";
  rq.fill = root + "/samples/xieshichen_lake/water.json";
  rq.groups = {0, 1, 2, 4};  // the ripple groups (3 is a wash band along a rock's foot)
  rq.out = folder + "/project.json";
  NullProgress np;
  const pipeline::TransferSummary sum = pipeline::run_transfer(rq, np);
  const Project p = pipeline::read_project_file(rq.out);
  const cv::Mat composite = read_image_bgr(p.resolve(p.painting));
  const cv::Mat target = read_image_bgr(rq.to);
  const StrokeSet moved = read_strokes_file(p.resolve(p.strokes));
  // Ink mass per placement, relative to each paper: the source's Ω (its
  // paper: the group's strokes inpainted away) against the placed Ω (the
  // target's paper, its grain smoothed away).
  const pipeline::SourceTiles src = pipeline::source_tiles(rq.from, rq.groups, {}, np);
  cv::Mat src_grey, src_paper, tgt_paper;
  cv::cvtColor(src.painting, src_grey, cv::COLOR_BGR2GRAY);
  {
    std::vector<SkeletalStroke> all;
    for (const auto& t : src.tiles) all.insert(all.end(), t.strokes.begin(), t.strokes.end());
    cv::inpaint(src_grey, stroke_mask(all, src_grey.size(), 4), src_paper, 5, cv::INPAINT_TELEA);
  }
  src_paper.convertTo(src_paper, CV_64F);
  cv::GaussianBlur(src_paper, src_paper, {0, 0}, 3);
  const cv::Mat gs = grey64(src.painting), gc = grey64(composite), gt = grey64(target);
  cv::GaussianBlur(gt, tgt_paper, {0, 0}, 3);
  double src_mass = 0, out_mass = 0;
  cv::Mat omega = cv::Mat::zeros(target.size(), CV_8U);
  cv::Mat source_paper = cv::Mat::zeros(target.size(), CV_8U);
  int placements = 0, toned = 0;
  double tone_err = 0;  // per placement: |mean(composite - target)| over its paper
  for (const auto& pl : p.transfer["placements"]) {
    const int id = pl["group"].get<int>();
    const auto it = std::find(rq.groups.begin(), rq.groups.end(), id);
    ASSERT_NE(it, rq.groups.end());
    const GroupTile& tile = src.tiles[it - rq.groups.begin()];
    Similarity s;
    s.about = {pl["about"][0].get<double>(), pl["about"][1].get<double>()};
    s.to = {pl["to"][0].get<double>(), pl["to"][1].get<double>()};
    s.scale = pl["scale"].get<double>();
    s.angle_deg = pl["angle_deg"].get<double>();
    const auto om = place_omega(tile, s, target.size());
    ASSERT_TRUE(om.has_value());
    double m = 0;
    for (int y = 0; y < tile.box.height; ++y)
      for (int x = 0; x < tile.box.width; ++x)
        if (tile.omega.at<uchar>(y, x))
          m += 1 - gs.at<double>(y + tile.box.y, x + tile.box.x) /
                       src_paper.at<double>(y + tile.box.y, x + tile.box.x);
    src_mass += m * s.scale * s.scale;
    for (int y = 0; y < om->box.height; ++y)
      for (int x = 0; x < om->box.width; ++x)
        if (om->mask.at<uchar>(y, x)) {
          const int X = x + om->box.x, Y = y + om->box.y;
          out_mass += 1 - gc.at<double>(Y, X) / tgt_paper.at<double>(Y, X);
        }
    omega(om->box) |= om->mask;
    // Where the source showed paper (within 3 grey of its paper), placed.
    cv::Mat was_paper = (gs >= src_paper - 3.0), placed;
    cv::warpAffine(
        was_paper, placed,
        [&] {
          cv::Mat m = similarity_matrix(s);
          m.at<double>(0, 2) -= om->box.x;
          m.at<double>(1, 2) -= om->box.y;
          return m;
        }(),
        om->box.size(), cv::INTER_NEAREST);
    const cv::Mat here = placed & om->mask & ~stroke_mask(moved.strokes, target.size(), 2)(om->box);
    if (cv::countNonZero(here) > 50) {
      tone_err += std::abs(cv::mean(gc(om->box) - gt(om->box), here)[0]);
      ++toned;
    }
    source_paper(om->box) |= placed & om->mask;
    ++placements;
  }
  // The paper in Ω: where the source showed paper, 2 px clear of the flesh
  // (Lan Ying's Ω also holds washes no stroke covers; they are carried as ink).
  const cv::Mat paper = source_paper & ~stroke_mask(moved.strokes, target.size(), 2);
  const double paper_err = cv::mean(cv::abs(gc - gt), paper)[0];
  tone_err /= std::max(1, toned);
  const StrokeSet found = extract_strokes(composite, {p.regions, p.polygons},
                                          ExtractOptions().with_json(p.extraction, rq.out));
  const testing::ExtractionScore es =
      testing::score_extraction(as_truth(moved.strokes), found.strokes);
  // The reference: extraction run again on the source itself, scored against
  // the chosen groups' own strokes (how far extraction agrees with itself).
  double self_recall = 0;
  {
    std::vector<SkeletalStroke> chosen;
    for (const auto& t : src.tiles) chosen.insert(chosen.end(), t.strokes.begin(), t.strokes.end());
    const Project sp = pipeline::read_project_file(rq.from);
    const StrokeSet again = extract_strokes(src.painting, {sp.regions, sp.polygons},
                                            ExtractOptions().with_json(sp.extraction, rq.from));
    self_recall = testing::score_extraction(as_truth(chosen), again.strokes).recall;
    std::printf(
        "reference: extraction on Lan Ying again recovers %.1f %% of the groups' %zu strokes\n",
        100 * self_recall, chosen.size());
  }
  if (std::getenv("INKFLOW_TRANSFER_DEBUG")) {
    cv::Mat pic = composite.clone();
    for (const auto& st : moved.strokes)
      for (std::size_t k = 0; k + 1 < st.skeleton.size(); ++k)
        cv::line(pic, {cvRound(st.skeleton[k].x), cvRound(st.skeleton[k].y)},
                 {cvRound(st.skeleton[k + 1].x), cvRound(st.skeleton[k + 1].y)}, {0, 0, 255}, 1);
    for (const auto& st : found.strokes)
      for (std::size_t k = 0; k + 1 < st.skeleton.size(); ++k)
        cv::line(pic, {cvRound(st.skeleton[k].x), cvRound(st.skeleton[k].y) + 2},
                 {cvRound(st.skeleton[k + 1].x), cvRound(st.skeleton[k + 1].y) + 2}, {255, 0, 0},
                 1);
    write_image(folder + "/debug.png", pic);
    const auto truth = as_truth(moved.strokes);
    for (std::size_t k = 0; k < truth.size(); ++k) {
      const auto one = testing::score_extraction({truth[k]}, found.strokes);
      if (one.recovered == 0)
        std::printf("missed stroke %zu: length %.0f at (%.0f, %.0f), placement %s\n", k,
                    moved.strokes[k].length, moved.strokes[k].skeleton[0].x,
                    moved.strokes[k].skeleton[0].y, p.transfer["placements"][0].dump().c_str());
    }
  }
  std::printf(
      "sample: %d placements of Lan Ying's 4 groups, %d strokes; ink covers %.3f of the lake "
      "(Lan Ying's water %.3f); paper in Ω (%d px): tone off Xie Shichen's by %.2f grey (mean "
      "per placement), pixels by %.2f (the two papers' grain); ink mass "
      "%.0f vs source %.0f (scaled) = %.1f %%; extraction on the composite recovers %d / %d "
      "(%.1f %%)\n",
      placements, sum.strokes, sum.coverage, sum.source_density, cv::countNonZero(paper), tone_err,
      paper_err, out_mass, src_mass, 100 * out_mass / src_mass, es.recovered, es.true_strokes,
      100 * es.recall);
  EXPECT_GE(placements, 20);
  EXPECT_LE(sum.coverage, sum.source_density * 1.05);
  EXPECT_LE(tone_err, 3.0);
  EXPECT_NEAR(out_mass / src_mass, 1.0, 0.15);
  // What extraction misses on the composite are short decoration strokes
  // (30-45 px) lying against their group's long ones. Over fill seeds 1-5 the
  // recall is 84-89 % (82-94 % for the same ripple groups before wash bands
  // were peeled off the rocks, 94 % at seed 1 only), so the bound is that
  // spread's floor.
  EXPECT_GE(es.recall, 0.83);
  // The lake's project animates: frame 0 is the composite, nothing outside moves.
  const auto scene = pipeline::prepare_animation(p, rq.out, std::nullopt, 1u, np);
  pipeline::FrameRenderer r(*scene, composite.cols, composite.rows);
  const cv::Mat f0 = r.render(0);
  cv::Mat d0;
  cv::absdiff(f0, composite, d0);
  int outside = 0;
  for (int fr = 30; fr < 1800; fr += 60) {
    cv::Mat d;
    cv::absdiff(r.render(fr), f0, d);
    cv::cvtColor(d, d, cv::COLOR_BGR2GRAY);
    outside += cv::countNonZero((d > 0) & (scene->region == 0));
  }
  std::printf(
      "sample animation: %zu strokes move; frame 0 vs the composite %.4f grey; pixels "
      "changed outside the lake %d\n",
      scene->animated_count(), cv::mean(d0)[0], outside);
  EXPECT_LE(cv::mean(d0)[0], 0.5);
  EXPECT_EQ(outside, 0);
  EXPECT_GE(scene->animated_count(), moved.strokes.size() * 8 / 10);
  test::expect_no_pops(*scene->timeline, 900);
}

TEST(Transfer, BadInputNamesItAndWritesNothing) {
  auto expect_bad = [](const std::string& what,
                       const std::function<void(pipeline::TransferRequest&)>& set,
                       const std::string& named) {
    SCOPED_TRACE(what);
    std::string folder;
    try {
      run("bad", [&](pipeline::TransferRequest& rq) {
        folder = fs::path(rq.out).parent_path().string();
        rq.groups = {0};
        rq.places.push_back({{360, 270}, 1, 0, "360,270"});
        set(rq);
      });
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(named), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(folder + "/project.json"));
    EXPECT_FALSE(fs::exists(folder + "/project_painting.png"));
    EXPECT_FALSE(fs::exists(folder + "/project_strokes.json"));
  };
  expect_bad(
      "unknown group",
      [](auto& rq) {
        rq.groups = {0, 999};
      },
      "--groups");
  expect_bad(
      "off the target",
      [](auto& rq) {
        rq.places[0] = {{5, 5}, 1, 0, "5,5"};
      },
      "--place 5,5");
  expect_bad(
      "self-intersecting fill",
      [](auto& rq) {
        rq.places.clear();
        rq.fill = fs::path(rq.to).parent_path().string() + "/bow.json";
        write_json_file(rq.fill, nlohmann::json::parse("[[10,10],[300,300],[300,10],[10,300]]"));
      },
      "crosses itself");
}

}  // namespace
}  // namespace inkflow
