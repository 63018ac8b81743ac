// Command-line values the subcommands parse (argv text to values): the only
// place flag text is read; InputError names the flag and the text.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace inkflow::app {

/// Parses "x,y,w,h" (integers, |v| <= 1e9). Returns nullopt on any syntax error.
std::optional<Rect> parse_rect(const std::string& text);

/// Every --region value ("x,y,w,h"); InputError("--region <text>", ...) for
/// the first that is not four integers.
std::vector<Rect> parse_regions(const std::vector<std::string>& texts);

/// Parses "a,b" as two doubles. Returns nullopt on any syntax error or non-finite value.
std::optional<Vec2> parse_vec2(const std::string& text);

/// The unit global flow direction from "dx,dy" (the --direction option);
/// throws InputError("--direction <text>", ...) unless it is finite and non-zero.
Vec2 parse_direction(const std::string& text);

/// "WxH" between 16x16 and 7680x4320; InputError naming option (the flag) otherwise.
cv::Size parse_size(const std::string& text, const std::string& option);

/// One --place of inkflow transfer: "x,y[,scale[,angle]]" (target pixels,
/// a scale > 0, degrees clockwise on screen).
struct PlaceArg {
  Vec2 at;
  double scale = 1.0;
  double angle_deg = 0.0;
};
/// InputError("--place TEXT", ...) for bad syntax, a scale <= 0 or a value
/// that is not finite.
PlaceArg parse_place(const std::string& text);

/// Non-negative integer ids from "1,2,5" (each text may hold several; the
/// option may repeat); InputError naming option and the text otherwise.
std::vector<int> parse_ids(const std::vector<std::string>& texts, const std::string& option);

}  // namespace inkflow::app
