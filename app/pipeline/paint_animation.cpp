#include "app/pipeline/paint_animation.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/pipeline/paint_pipeline.h"
#include "core/error.h"
#include "core/field/gradient_field.h"
#include "core/field/horn_schunck.h"
#include "core/field/hybrid_field.h"
#include "core/field/painterly_fluid.h"
#include "core/image_io.h"
#include "core/painterly/bristle_brush.h"
#include "core/painterly/cleaned_sobel.h"
#include "core/random_stream.h"
#include "core/video_reader.h"
#include "walkthrough/brush_renderer.h"
#include "walkthrough/headless_gl.h"

namespace inkflow::pipeline {

namespace fs = std::filesystem;
using json = nlohmann::json;

bool is_video_path(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == ".mp4" || ext == ".m4v" || ext == ".mov" || ext == ".avi" || ext == ".mkv" ||
         ext == ".webm";
}

std::string pattern_path(const std::string& pattern, int index) {
  std::vector<char> buf(pattern.size() + 64);
  std::snprintf(buf.data(), buf.size(), pattern.c_str(), index);
  return buf.data();
}

namespace {

cv::Mat fit(const cv::Mat& image, cv::Size size) {
  if (image.size() == size) return image;
  cv::Mat out;
  cv::resize(image, out, size, 0, 0, cv::INTER_AREA);
  return out;
}

bool printf_pattern(const std::string& path) {
  const auto p = path.find('%');
  return p != std::string::npos && path.find('d', p) != std::string::npos;
}

}  // namespace

// ---------------------------------------------------------------- frames

PaintFrames::PaintFrames(const std::string& path, std::optional<cv::Size> size,
                         std::optional<int> frames)
    : path_(path) {
  if (frames && *frames < 1) throw InputError("--frames", "must be at least 1");
  std::error_code ec;
  const auto bytes = fs::file_size(path, ec);
  identity_ =
      fs::path(path).filename().string() + " (" + (ec ? "?" : std::to_string(bytes)) + " bytes)";
  if (is_video_path(path)) {
    still_ = false;
    video_ = std::make_unique<VideoReader>(path);
    native_ = {video_->width(), video_->height()};
    fps_ = video_->fps() > 0 ? video_->fps() : 24;
    source_count_ = video_->frame_count();
    if (source_count_ <= 0) throw InputError(path, "does not say how many frames it holds");
    count_ = frames ? std::min(*frames, source_count_) : source_count_;
  } else {
    still_image_ = read_image_bgr(path);
    native_ = still_image_.size();
    if (!frames)
      throw InputError("--frames", "a still image is animated for --frames N frames: give N");
    count_ = source_count_ = *frames;
  }
  size_ = size ? *size : native_;
  if (!still_image_.empty()) still_image_ = fit(still_image_, size_);
}

PaintFrames::~PaintFrames() = default;

cv::Mat PaintFrames::frame(int index) {
  INKFLOW_CHECK(index >= next_ - 1 && index >= 0);
  if (still_) {
    next_ = index + 1;
    return still_image_;
  }
  while (next_ <= index) {
    std::optional<cv::Mat> f = video_->next();
    if (!f)
      throw InputError(path_, "ended at frame " + std::to_string(next_) + " of the " +
                                  std::to_string(source_count_) + " it says it holds");
    last_ = fit(*f, size_);
    ++next_;
  }
  return last_;
}

MaskFrames::MaskFrames(const std::string& path, cv::Size size, int frames)
    : path_(path), size_(size) {
  if (is_video_path(path)) {
    kind_ = 2;
    video_ = std::make_unique<VideoReader>(path);
    if (video_->frame_count() != frames)
      throw InputError(path, "holds " + std::to_string(video_->frame_count()) +
                                 " frames; the input has " + std::to_string(frames));
    fit_mask(cv::Mat(video_->height(), video_->width(), CV_8UC1), size, path);
  } else if (printf_pattern(path)) {
    kind_ = 1;
    int n = 0;
    while (fs::is_regular_file(pattern_path(path, n))) ++n;
    if (n != frames)
      throw InputError(path, "is a sequence of " + std::to_string(n) + " masks (" +
                                 pattern_path(path, 0) + " on); the input has " +
                                 std::to_string(frames) + " frames");
    for (int k = 0; k < n; ++k)
      fit_mask(read_image_gray(pattern_path(path, k)), size, pattern_path(path, k));
  } else {
    still_ = fit_mask(read_image_gray(path), size, path) != 0;
  }
}

MaskFrames::~MaskFrames() = default;

cv::Mat MaskFrames::frame(int index) {
  if (kind_ == 0) return still_;
  if (kind_ == 1) {
    const std::string p = pattern_path(path_, index);
    return fit_mask(read_image_gray(p), size_, p) != 0;
  }
  INKFLOW_CHECK(index >= next_ - 1);
  while (next_ <= index) {
    std::optional<cv::Mat> f = video_->next();
    if (!f) throw InputError(path_, "ended at frame " + std::to_string(next_));
    cv::Mat g;
    cv::cvtColor(*f, g, cv::COLOR_BGR2GRAY);
    last_ = fit_mask(g > 127, size_, path_);
    ++next_;
  }
  return last_;
}

// ---------------------------------------------------------------- animator

namespace {

json::binary_t png_bytes(const cv::Mat& m) {
  std::vector<std::uint8_t> buf;
  cv::imencode(".png", m, buf);
  return json::binary_t(buf);
}

cv::Mat png_mat(const json& j, int flags) {
  const std::vector<std::uint8_t>& b = j.get_binary();
  return cv::imdecode(b, flags);
}

json::binary_t raw_bytes(const cv::Mat& m) {
  INKFLOW_CHECK(m.isContinuous());
  const auto* p = m.ptr<std::uint8_t>();
  return json::binary_t(std::vector<std::uint8_t>(p, p + m.total() * m.elemSize()));
}

cv::Mat raw_mat(const json& j, int rows, int cols, int type) {
  cv::Mat m(rows, cols, type);
  const std::vector<std::uint8_t>& b = j.get_binary();
  INKFLOW_CHECK(b.size() == m.total() * m.elemSize());
  std::copy(b.begin(), b.end(), m.ptr<std::uint8_t>());
  return m;
}

json::binary_t floats_bytes(const std::vector<float>& v) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(v.data());
  return json::binary_t(std::vector<std::uint8_t>(p, p + v.size() * sizeof(float)));
}

std::vector<float> bytes_floats(const json& j) {
  const std::vector<std::uint8_t>& b = j.get_binary();
  std::vector<float> v(b.size() / sizeof(float));
  std::copy(b.begin(), b.end(), reinterpret_cast<std::uint8_t*>(v.data()));
  return v;
}

json stroke_json(const AnimatedStroke& a) {
  const BrushStroke& s = a.stroke;
  // Spines are re-traced or moved in doubles: keep them exact.
  std::vector<double> sp;
  for (const Vec2& p : s.spine) sp.push_back(p.x), sp.push_back(p.y);
  const auto* q = reinterpret_cast<const std::uint8_t*>(sp.data());
  return json::array(
      {s.centre.x,
       s.centre.y,
       s.width,
       s.length,
       s.colour[0],
       s.colour[1],
       s.colour[2],
       s.d_intensity,
       s.d_colour[0],
       s.d_colour[1],
       s.d_colour[2],
       s.d_angle,
       s.region,
       s.age,
       s.alpha,
       s.brush,
       a.base[0],
       a.base[1],
       a.base[2],
       a.fade,
       a.id,
       json::binary_t(std::vector<std::uint8_t>(q, q + sp.size() * sizeof(double)))});
}

AnimatedStroke stroke_from_json(const json& j) {
  AnimatedStroke a;
  BrushStroke& s = a.stroke;
  s.centre = {j[0].get<double>(), j[1].get<double>()};
  s.width = j[2].get<double>();
  s.length = j[3].get<double>();
  for (int k = 0; k < 3; ++k) s.colour[k] = j[4 + k].get<float>();
  s.d_intensity = j[7].get<double>();
  for (int k = 0; k < 3; ++k) s.d_colour[k] = j[8 + k].get<float>();
  s.d_angle = j[11].get<double>();
  s.region = j[12].get<int>();
  s.age = j[13].get<double>();
  s.alpha = j[14].get<double>();
  s.brush = j[15].get<int>();
  for (int k = 0; k < 3; ++k) a.base[k] = j[16 + k].get<float>();
  a.fade = j[19].get<int>();
  a.id = j[20].get<std::uint64_t>();
  const std::vector<std::uint8_t>& b = j[21].get_binary();
  std::vector<double> sp(b.size() / sizeof(double));
  std::copy(b.begin(), b.end(), reinterpret_cast<std::uint8_t*>(sp.data()));
  for (std::size_t k = 0; k + 1 < sp.size(); k += 2) s.spine.push_back({sp[k], sp[k + 1]});
  return a;
}

/// The first difference between two run identities, as "key: there vs here".
std::string first_difference(const json& there, const json& here) {
  const json patch = json::diff(there, here);
  if (patch.empty()) return "";
  const std::string path = patch[0].value("path", std::string("/"));
  const json::json_pointer ptr(path);
  const std::string a = there.contains(ptr) ? there.at(ptr).dump() : "(none)";
  const std::string b = here.contains(ptr) ? here.at(ptr).dump() : "(none)";
  return path.substr(1) + " is " + a + " there, " + b + " here";
}

}  // namespace

struct PaintAnimator::Impl {
  PaintConfig config;
  std::uint64_t seed = 1;
  bool still = true;
  bool warp = false;
  cv::Size size;
  RegionPlan plan;
  int regions = 0;
  std::vector<RegionPaint> settings;
  std::vector<StrokeStyle> styles;
  std::vector<double> recolour;
  std::vector<bool> fluid_kind;
  std::vector<bool> overlay;  // the region is re-grown or read every frame
  // Per region: the fluid (fluid kinds), the hybrid's fixed RBF field, the
  // field spines follow, its mask last time (to see it change), border distances.
  std::vector<std::unique_ptr<PainterlyFluid>> fluids;
  std::vector<FlowGrid> drives, fields;
  std::vector<cv::Mat> masks, dists;
  std::unique_ptr<StrokeAnimation> anim;
  cv::Mat cleaned, prev, first, warped, warped_cleaned;
  std::vector<cv::Mat> first_masks;
  std::unique_ptr<HeadlessGlContext> gl;
  std::unique_ptr<BrushRenderer> renderer;

  /// The overlay masks of a frame (the selectors' order): grown over
  /// cleaned_now, or the frame's masks.
  std::vector<cv::Mat> overlay_masks(const cv::Mat& cleaned_now,
                                     const std::vector<cv::Mat>& frame_masks, bool first_frame) {
    std::vector<cv::Mat> out;
    for (int k : plan.overlays) {
      const RegionSelector& s = config.selectors[k];
      const cv::Mat given = k < static_cast<int>(frame_masks.size()) ? frame_masks[k] : cv::Mat();
      out.push_back(overlay_mask(s, cleaned_now, given));
      if (first_frame && cv::countNonZero(out.back()) == 0)
        throw InputError(s.where, "the region is empty in the first frame");
    }
    return out;
  }

  FieldGrid grid_for(int k, const cv::Mat& mask) const {
    if (fluid_kind[k] && overlay[k]) return image_grid(size, config.globals.cell);
    return region_grid(mask, config.globals.cell);
  }

  /// Frame 0's regions, fields and fluids; warm: run the fluids' start-up steps.
  void start(const cv::Mat& image, const std::vector<cv::Mat>& frame_masks, bool warm) {
    bool ids = !config.merge.empty();
    for (const RegionSelector& sel : config.selectors) ids = ids || !sel.ids.empty();
    if (still || ids) {
      plan = plan_regions(image, config);
    } else {
      // A video whose config names no segment: one base region under the
      // grown and mask regions (frame 0's segments would not follow the video).
      plan = RegionPlan();
      plan.base.labels = cv::Mat(image.size(), CV_32S, cv::Scalar(0));
      plan.base.count = 1;
      plan.settings.assign(1, config.defaults);
      for (std::size_t k = 0; k < config.selectors.size(); ++k) {
        plan.overlays.push_back(static_cast<int>(k));
        plan.settings.push_back(config.settings[k]);
      }
    }
    settings = plan.settings;
    regions = static_cast<int>(settings.size());
    overlay.assign(regions, false);
    for (int k = plan.base.count; k < regions; ++k) overlay[k] = true;
    fluid_kind.clear();
    styles.clear();
    recolour.clear();
    for (const RegionPaint& s : settings) {
      fluid_kind.push_back(is_fluid_kind(s.field));
      StrokeStyle st = s.strokes;
      if (warp) st.clip = "threshold";  // 3.7.1: clipping on the warped edge values
      styles.push_back(st);
      recolour.push_back(s.recolour_threshold());
    }
    if (warp)
      for (int k = 0; k < regions; ++k)
        if (!fluid_kind[k])
          throw InputError(config.file.empty() ? "paint config" : config.file,
                           "animation mode \"warp\" (fluid warping) needs every region a fluid "
                           "(fluid, vortex or hybrid); region " +
                               std::to_string(k) + " is \"" + settings[k].field + "\"");
    cleaned = cleaned_sobel(image, config.globals.edges);
    first = image.clone();
    first_masks.assign(config.selectors.size(), cv::Mat());
    for (std::size_t k = 0; k < frame_masks.size() && k < first_masks.size(); ++k)
      first_masks[k] = frame_masks[k];
    const cv::Mat labels = overlay_regions(plan, overlay_masks(cleaned, frame_masks, true));
    fluids.clear();
    fluids.resize(regions);
    drives.assign(regions, FlowGrid());
    fields.assign(regions, FlowGrid());
    masks.assign(regions, cv::Mat());
    dists.assign(regions, cv::Mat());
    for (int k = 0; k < regions; ++k) {
      const cv::Mat mask = labels == k;
      masks[k] = mask;
      if (cv::countNonZero(mask) == 0) continue;
      if (!fluid_kind[k]) {  // as `inkflow paint` makes it
        fields[k] =
            region_field(image, mask, settings[k], config.globals.cell, stream_key(seed, k));
        continue;
      }
      // A fluid: as region_field starts it (same grid, seeds and steps), kept.
      make_fluid(k, image, mask, warm);
      fields[k] = fluid_field(k);
    }
    labels_out = labels;
    prev = image.clone();
    if (warp) {
      image.convertTo(warped, CV_32FC3);
      warped_cleaned = cleaned.clone();
    }
  }

  /// Region k's fluid on mask, as region_field starts it (same grid,
  /// seeds and, when warm, steps).
  void make_fluid(int k, const cv::Mat& image, const cv::Mat& mask, bool warm,
                  const FlowGrid* drive = nullptr) {
    const RegionPaint& s = settings[k];
    const std::uint64_t key = stream_key(seed, k);
    const FieldGrid g = grid_for(k, mask);
    PainterlyFluidOptions fo = s.fluid;
    fo.seed = stream_key(key, fo.seed);
    VortexOptions vo = s.vortex;
    vo.seed = stream_key(key, vo.seed);
    if (s.field == "hybrid") drives[k] = drive ? *drive : region_rbf_or_gradient(image, mask, g, s);
    fluids[k] = std::make_unique<PainterlyFluid>(mask, g.nx, g.ny, g.box, fo,
                                                 s.field == "hybrid" ? &drives[k] : nullptr,
                                                 s.field == "vortex" ? &vo : nullptr);
    cv::distanceTransform(mask, dists[k], cv::DIST_L2, cv::DIST_MASK_5);
    if (warm)
      for (int st = 0; st < fo.steps; ++st) fluids[k]->step();
  }

  FlowGrid fluid_field(int k) const {
    const FlowGrid v = fluids[k]->field();
    if (settings[k].field != "hybrid") return v;
    return hybrid_field(drives[k], v, dists[k], settings[k].hybrid);
  }

  FlowGrid fluid_motion(int k) const {
    FlowGrid v = fluids[k]->field();
    const float s = static_cast<float>(config.globals.animation.fluid_speed);
    for (float& x : v.u) x *= s;
    for (float& x : v.v) x *= s;
    return v;
  }

  cv::Mat optical_flow(const cv::Mat& a, const cv::Mat& b) const {
    const StrokeAnimationOptions& o = config.globals.animation;
    const int w = std::min(o.flow_width, a.cols);
    const int h = std::max(1, static_cast<int>(std::lround(a.rows * double(w) / a.cols)));
    cv::Mat sa, sb;
    cv::resize(a, sa, {w, h}, 0, 0, cv::INTER_AREA);
    cv::resize(b, sb, {w, h}, 0, 0, cv::INTER_AREA);
    cv::Mat f = horn_schunck_flow(sa, sb, o.optical_flow), up;
    if (o.flow_still_grey > 0) {
      // Where the frames hardly differ nothing moved: compression noise and
      // smooth areas give small spurious flows there.
      cv::Mat d, sa32, sb32;
      sa.convertTo(sa32, CV_32FC3);
      sb.convertTo(sb32, CV_32FC3);
      cv::absdiff(sa32, sb32, d);
      d = d.reshape(1, static_cast<int>(d.total()));
      cv::reduce(d, d, 1, cv::REDUCE_AVG);
      d = d.reshape(1, sa.rows);
      cv::GaussianBlur(d, d, {0, 0}, 2.0);
      const float lo = static_cast<float>(o.flow_still_grey), span = 3 * lo;
      for (int y = 0; y < f.rows; ++y) {
        cv::Vec2f* fr = f.ptr<cv::Vec2f>(y);
        const float* dr = d.ptr<float>(y);
        for (int x = 0; x < f.cols; ++x) fr[x] *= std::clamp((dr[x] - lo) / span, 0.f, 1.f);
      }
    }
    cv::resize(f, up, a.size(), 0, 0, cv::INTER_LINEAR);
    const float sx = static_cast<float>(double(a.cols) / w),
                sy = static_cast<float>(double(a.rows) / h);
    const float dz = static_cast<float>(o.flow_deadzone);
    up.forEach<cv::Vec2f>([&](cv::Vec2f& v, const int*) {
      v[0] *= sx, v[1] *= sy;
      const float n = std::sqrt(v[0] * v[0] + v[1] * v[1]);
      const float k = n > dz ? (n - dz) / n : 0.f;
      v[0] *= k, v[1] *= k;
    });
    return up;
  }

  cv::Mat labels_out;

  /// Frames 1 on.
  StrokeFrameReport advance(const cv::Mat& image, const std::vector<cv::Mat>& frame_masks) {
    StrokeFrame f;
    const bool moving_image = !still && !warp;
    if (moving_image) cleaned = cleaned_sobel(image, config.globals.edges);
    // Fluids step; in warp mode their field warps the image and its edges.
    std::vector<RegionMotion> motion(regions);
    if (warp) {
      std::vector<FlowGrid> grids(regions);
      std::vector<const FlowGrid*> ptrs(regions, nullptr);
      for (int k = 0; k < regions; ++k)
        if (fluids[k]) {
          fluids[k]->step();
          grids[k] = fluid_motion(k);
          ptrs[k] = &grids[k];
        }
      const cv::Mat d = dense_flow(labels_out, ptrs);
      warped = warp_along_flow(warped, d);
      warped_cleaned = warp_along_flow(warped_cleaned, d);
      for (int k = 0; k < regions; ++k) motion[k].grid = std::move(grids[k]);
    }
    const cv::Mat& edges = warp ? warped_cleaned : cleaned;
    cv::Mat labels = labels_out;
    const bool relabelled =
        !plan.overlays.empty() && (moving_image || warp || any_sequence(frame_masks));
    if (relabelled) labels = overlay_regions(plan, overlay_masks(edges, frame_masks, false));
    cv::Mat hs;
    for (int k = 0; k < regions; ++k) {
      cv::Mat mask = masks[k];
      const bool changed = relabelled && !same(labels, labels_out, k);
      if (changed) mask = labels == k;
      const bool empty = cv::countNonZero(mask) == 0;
      if (fluid_kind[k] && !fluids[k] && !empty) make_fluid(k, image, mask, true);
      if (fluid_kind[k] && fluids[k]) {
        if (changed && !empty) {
          fluids[k]->set_mask(mask);
          cv::distanceTransform(mask, dists[k], cv::DIST_L2, cv::DIST_MASK_5);
        }
        if (!warp) {
          fluids[k]->step();
          motion[k].grid = fluid_motion(k);
        }
        fields[k] = fluid_field(k);
      } else if (!fluid_kind[k]) {
        const RegionPaint& s = settings[k];
        if (empty)
          fields[k] = FlowGrid();
        else if (changed || fields[k].size() == 0 || (moving_image && s.field == "gradient"))
          fields[k] = region_field(image, mask, s, config.globals.cell, stream_key(seed, k));
        if (moving_image && !empty) {
          if (hs.empty()) hs = optical_flow(prev, image);
          motion[k].dense = hs;
        }
      }
      masks[k] = mask;
    }
    labels_out = labels;
    f.image = warp ? to8(warped) : image;
    f.labels = labels;
    f.cleaned = edges;
    f.fields = fields;
    f.motion = std::move(motion);
    f.styles = styles;
    f.recolour_ssd = recolour;
    prev = image.clone();
    return anim->step(f);
  }

  static bool same(const cv::Mat& a, const cv::Mat& b, int k) {
    cv::Mat d;
    cv::bitwise_xor(a == k, b == k, d);
    return cv::countNonZero(d) == 0;
  }

  bool any_sequence(const std::vector<cv::Mat>& frame_masks) const {
    for (int k : plan.overlays)
      if (k < static_cast<int>(frame_masks.size()) && !frame_masks[k].empty()) return true;
    return false;
  }

  static cv::Mat to8(const cv::Mat& m) {
    cv::Mat out;
    m.convertTo(out, CV_8UC3);
    return out;
  }

  cv::Mat render(const cv::Mat& image) {
    if (!gl) {
      gl = std::make_unique<HeadlessGlContext>(size.width, size.height);
      gl->bind();
      renderer = std::make_unique<BrushRenderer>(bristle_brushes(config.globals.brushes, seed));
    }
    gl->bind();
    const StrokeAnimationOptions& ao = config.globals.animation;
    auto unmoving = [&](const BrushStroke& s) {
      return still && s.region >= 0 && s.region < regions && !fluid_kind[s.region];
    };
    // A still's unmoving regions are drawn over the moving ones (each in
    // its own order), so a fluid's strokes never move over them.
    std::vector<BrushStroke> draw, own;
    draw.reserve(anim->strokes().size());
    for (const AnimatedStroke& a : anim->strokes())
      if (!(ao.still_on_top && unmoving(a.stroke))) draw.push_back(a.stroke);
    for (const AnimatedStroke& a : anim->strokes())
      if (unmoving(a.stroke)) {
        if (ao.still_on_top) draw.push_back(a.stroke);
        if (ao.still_clip) own.push_back(a.stroke);
      }
    const cv::Scalar canvas(config.globals.canvas_b, config.globals.canvas_g,
                            config.globals.canvas_r);
    const cv::Mat behind = config.globals.source_behind ? (warp ? to8(warped) : image) : cv::Mat();
    const Rect all{0, 0, size.width, size.height};
    renderer->draw(draw, all, canvas, behind);
    cv::Mat out = gl->read_pixels();
    if (!own.empty()) {
      // The unmoving regions' pixels show their own strokes only: moving
      // strokes are cut at their borders.
      renderer->draw(own, all, canvas, behind);
      gl->read_pixels().copyTo(out, unmoving_mask());
    }
    return out;
  }

  /// The pixels of a still's unmoving regions (CV_8U 255), in one pass.
  cv::Mat unmoving_mask() const {
    cv::Mat m(labels_out.size(), CV_8U);
    for (int y = 0; y < m.rows; ++y) {
      const int* l = labels_out.ptr<int>(y);
      uchar* o = m.ptr<uchar>(y);
      for (int x = 0; x < m.cols; ++x)
        o[x] = l[x] >= 0 && l[x] < regions && !fluid_kind[l[x]] ? 255 : 0;
    }
    return m;
  }
};

PaintAnimator::PaintAnimator(const PaintConfig& config, std::uint64_t seed, bool still,
                             cv::Size size, const std::string& input)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.config = config;
  m.seed = seed;
  m.still = still;
  m.size = size;
  m.warp = config.globals.animation.mode == "warp";
  json cfg = config.to_json();
  cfg["seed"] = seed;
  identity_ = {
      {"config", cfg}, {"size", {size.width, size.height}}, {"still", still}, {"input", input}};
}

PaintAnimator::~PaintAnimator() = default;

std::size_t PaintAnimator::stroke_count() const {
  return impl_->anim ? impl_->anim->strokes().size() : 0;
}

const StrokeAnimation& PaintAnimator::animation() const {
  INKFLOW_CHECK(impl_->anim);
  return *impl_->anim;
}

std::vector<bool> PaintAnimator::fluid_regions() const {
  return impl_->fluid_kind;
}

cv::Mat PaintAnimator::paint(const cv::Mat& image, const std::vector<cv::Mat>& masks) {
  Impl& m = *impl_;
  INKFLOW_CHECK(image.type() == CV_8UC3 && image.size() == m.size);
  if (next_frame_ == 0) {
    m.start(image, masks, true);
    std::vector<BrushStroke> strokes =
        place_all_strokes(image, m.labels_out, m.fields, m.cleaned, m.styles, m.seed);
    m.anim =
        std::make_unique<StrokeAnimation>(std::move(strokes), m.config.globals.animation, m.seed);
    StrokeFrame f;
    f.image = m.warp ? Impl::to8(m.warped) : image;
    f.labels = m.labels_out;
    f.cleaned = m.cleaned;
    f.fields = m.fields;
    f.motion.resize(m.regions);
    f.styles = m.styles;
    f.recolour_ssd = m.recolour;
    m.anim->settle(f);
    report_ = {};
  } else {
    report_ = m.advance(image, masks);
  }
  labels_ = m.labels_out;
  ++next_frame_;
  return m.render(image);
}

std::vector<std::uint8_t> PaintAnimator::checkpoint() const {
  const Impl& m = *impl_;
  INKFLOW_CHECK(m.anim);
  json j;
  j["inkflow_paint_checkpoint"] = 1;
  j["run"] = identity_;
  j["next_frame"] = next_frame_;
  j["first"] = png_bytes(m.first);
  json fm = json::array();
  for (const cv::Mat& x : m.first_masks) fm.push_back(x.empty() ? json() : json(png_bytes(x)));
  j["first_masks"] = fm;
  j["prev"] = png_bytes(m.prev);
  cv::Mat labels16;
  m.labels_out.convertTo(labels16, CV_16U);
  j["labels"] = png_bytes(labels16);
  const StrokeAnimation::State st = m.anim->state();
  j["frame"] = st.frame;
  j["next_id"] = st.next_id;
  json strokes = json::array();
  for (const AnimatedStroke& a : st.strokes) strokes.push_back(stroke_json(a));
  j["strokes"] = std::move(strokes);
  json fl = json::array();
  for (int k = 0; k < m.regions; ++k) {
    if (!m.fluids[k]) {
      fl.push_back(nullptr);
      continue;
    }
    const PainterlyFluid::State s = m.fluids[k]->state();
    json p = json::array();
    for (const VortexParticle& q : s.particles)
      p.push_back({q.position.x, q.position.y, q.strength});
    fl.push_back({{"u", floats_bytes(s.u)},
                  {"v", floats_bytes(s.v)},
                  {"p", floats_bytes(s.p)},
                  {"particles", p},
                  {"mask", png_bytes(m.masks[k])},
                  {"drive",
                   {m.drives[k].nx, m.drives[k].ny, m.drives[k].region.x, m.drives[k].region.y,
                    m.drives[k].region.width, m.drives[k].region.height,
                    floats_bytes(m.drives[k].u), floats_bytes(m.drives[k].v)}}});
  }
  j["fluids"] = std::move(fl);
  if (m.warp) {
    j["warped"] = raw_bytes(m.warped);
    j["warped_edges"] = raw_bytes(m.warped_cleaned);
  }
  return json::to_cbor(j);
}

void PaintAnimator::resume(const std::vector<std::uint8_t>& bytes, const std::string& where) {
  Impl& m = *impl_;
  json j;
  try {
    j = json::from_cbor(bytes);
  } catch (const json::exception&) {
    throw InputError(where, "is not an inkflow paint checkpoint");
  }
  if (!j.is_object() || !j.contains("inkflow_paint_checkpoint"))
    throw InputError(where, "is not an inkflow paint checkpoint");
  if (j["run"] != identity_)
    throw InputError(where, "was written by another run (" + first_difference(j["run"], identity_) +
                                "): resume with the config, seed, size and input that wrote it");
  try {
    const cv::Mat first = png_mat(j["first"], cv::IMREAD_COLOR);
    std::vector<cv::Mat> fm;
    for (const json& x : j["first_masks"])
      fm.push_back(x.is_null() ? cv::Mat() : png_mat(x, cv::IMREAD_GRAYSCALE));
    m.start(first, fm, false);
    m.prev = png_mat(j["prev"], cv::IMREAD_COLOR);
    cv::Mat labels16 = png_mat(j["labels"], cv::IMREAD_UNCHANGED);
    labels16.convertTo(m.labels_out, CV_32S);
    for (int k = 0; k < m.regions; ++k) m.masks[k] = m.labels_out == k;
    const json& fl = j["fluids"];
    INKFLOW_CHECK(fl.size() == static_cast<std::size_t>(m.regions));
    for (int k = 0; k < m.regions; ++k) {
      if (fl[k].is_null()) continue;
      const cv::Mat mask = png_mat(fl[k]["mask"], cv::IMREAD_GRAYSCALE);
      const json& d = fl[k]["drive"];
      FlowGrid drive;
      if (d[0].get<int>() > 0) {
        drive = FlowGrid(d[0].get<int>(), d[1].get<int>(),
                         Rect{d[2].get<int>(), d[3].get<int>(), d[4].get<int>(), d[5].get<int>()});
        drive.u = bytes_floats(d[6]);
        drive.v = bytes_floats(d[7]);
      }
      if (!m.fluids[k])  // made after the first frame
        m.make_fluid(k, m.prev, mask, false, drive.size() > 0 ? &drive : nullptr);
      m.fluids[k]->set_mask(mask);
      m.masks[k] = mask;
      cv::distanceTransform(mask, m.dists[k], cv::DIST_L2, cv::DIST_MASK_5);
      PainterlyFluid::State s;
      s.u = bytes_floats(fl[k]["u"]);
      s.v = bytes_floats(fl[k]["v"]);
      s.p = bytes_floats(fl[k]["p"]);
      for (const json& q : fl[k]["particles"])
        s.particles.push_back({{q[0].get<double>(), q[1].get<double>()}, q[2].get<double>()});
      m.fluids[k]->set_state(s);
      m.fields[k] = m.fluid_field(k);
    }
    // Non-fluid fields are functions of their mask and image: made again
    // where the frame's regions differ from the first frame's.
    for (int k = 0; k < m.regions; ++k)
      if (!m.fluid_kind[k]) {
        if (cv::countNonZero(m.masks[k]) == 0)
          m.fields[k] = FlowGrid();
        else if (m.overlay[k])
          m.fields[k] = region_field(m.still ? first : m.prev, m.masks[k], m.settings[k],
                                     m.config.globals.cell, stream_key(m.seed, k));
      }
    if (m.warp) {
      m.warped = raw_mat(j["warped"], m.size.height, m.size.width, CV_32FC3);
      m.warped_cleaned = raw_mat(j["warped_edges"], m.size.height, m.size.width, CV_32FC1);
    }
    StrokeAnimation::State st;
    st.frame = j["frame"].get<int>();
    st.next_id = j["next_id"].get<std::uint64_t>();
    for (const json& s : j["strokes"]) st.strokes.push_back(stroke_from_json(s));
    m.anim = std::make_unique<StrokeAnimation>(std::vector<BrushStroke>{},
                                               m.config.globals.animation, m.seed);
    m.anim->set_state(std::move(st));
    next_frame_ = j["next_frame"].get<int>();
    labels_ = m.labels_out;
  } catch (const json::exception& e) {
    throw InputError(where, std::string("is a damaged checkpoint: ") + e.what());
  }
}

}  // namespace inkflow::pipeline
