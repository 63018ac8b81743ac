#include "core/field/field_io.h"

#include <cmath>

#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"

namespace inkflow {

namespace {
/// The "inkflow:region" attribute: "x,y,w,h" (integers) as write_field_exr writes it.
std::optional<Rect> region_attribute(const std::string& text) {
  std::istringstream in(text);
  int v[4];
  char comma = 0;
  for (int i = 0; i < 4; ++i) {
    if (!(in >> v[i])) return std::nullopt;
    if (i < 3 && (!(in >> comma) || comma != ',')) return std::nullopt;
  }
  std::string rest;
  if (in >> rest) return std::nullopt;
  return Rect{v[0], v[1], v[2], v[3]};
}
}  // namespace

void write_field_exr(const std::string& path, const FlowGrid& f, const nlohmann::json& params) {
  INKFLOW_CHECK(f.nx > 0 && f.ny > 0);
  std::vector<float> px(f.size() * 2);
  for (std::size_t c = 0; c < f.size(); ++c) px[2 * c] = f.u[c], px[2 * c + 1] = f.v[c];
  write_atomically(path, [&](const std::string& tmp) {
    auto out = OIIO::ImageOutput::create(tmp);
    if (!out) throw InputError(path, "cannot write EXR: " + OIIO::geterror());
    OIIO::ImageSpec spec(f.nx, f.ny, 2, OIIO::TypeDesc::FLOAT);
    spec.channelnames = {"R", "G"};
    spec.attribute("compression", "zip");
    spec.attribute("inkflow:region", std::to_string(f.region.x) + "," + std::to_string(f.region.y) +
                                         "," + std::to_string(f.region.width) + "," +
                                         std::to_string(f.region.height));
    spec.attribute("inkflow:units", "painting pixels per frame");
    spec.attribute("inkflow:params", params.dump());
    if (!out->open(tmp, spec)) throw InputError(path, "cannot write EXR: " + out->geterror());
    if (!out->write_image(OIIO::TypeDesc::FLOAT, px.data()) || !out->close())
      throw WriteError(path, "could not be written completely: " + out->geterror() +
                                 " (the old file, if any, is kept)");
  });
}

FieldFile read_field_exr(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, "no such file");
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw InputError(path, "not a readable EXR field: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  // Only inkflow's own fields (issue 18: a PNG or any EXR was taken for one).
  if (std::string(in->format_name()) != "openexr" ||
      spec.get_string_attribute("inkflow:region").empty())
    throw InputError(path, "is not an inkflow field (an OpenEXR written by `inkflow field`)");
  if (spec.nchannels < 2 || spec.width <= 0 || spec.height <= 0)
    throw InputError(path, "needs at least 2 channels (R = u, G = v)");
  std::vector<float> px(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data()))
    throw InputError(path, "corrupt EXR: " + in->geterror());
  Rect region{0, 0, spec.width, spec.height};
  const std::string r = spec.get_string_attribute("inkflow:region");
  if (!r.empty()) {
    const auto parsed = region_attribute(r);
    if (!parsed || parsed->empty()) throw InputError(path, "bad inkflow:region '" + r + "'");
    region = *parsed;
  }
  FieldFile out;
  out.field = FlowGrid(spec.width, spec.height, region);
  // Trackers step strokes along this field: a non-finite or absurd velocity
  // (beyond the region's size per frame) is refused, not followed off the grid.
  const double limit = std::max(region.width, region.height);
  for (std::size_t c = 0; c < out.field.size(); ++c) {
    const float u = px[c * spec.nchannels], v = px[c * spec.nchannels + 1];
    if (!std::isfinite(u) || !std::isfinite(v) || std::abs(u) > limit || std::abs(v) > limit)
      throw InputError(path, "cell (" + std::to_string(c % spec.width) + ", " +
                                 std::to_string(c / spec.width) +
                                 ") holds a velocity that is not finite or is larger than the "
                                 "region per frame");
    out.field.u[c] = u;
    out.field.v[c] = v;
  }
  const std::string p = spec.get_string_attribute("inkflow:params");
  out.params = nlohmann::json::object();
  if (!p.empty()) {
    try {
      out.params = nlohmann::json::parse(p);
    } catch (const nlohmann::json::exception&) {
      throw InputError(path, "inkflow:params metadata is not JSON");
    }
  }
  in->close();
  return out;
}

}  // namespace inkflow
