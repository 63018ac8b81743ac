// Checks the subcommands share on their inputs (InputError naming the input).
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/project.h"
#include "core/stroke.h"

namespace inkflow::pipeline {

/// Throws InputError(name, "is WxH, the painting is WxH") unless image has the painting's size.
void check_same_size(const cv::Mat& image, const cv::Mat& painting, const std::string& name);

/// Throws InputError(name, "is for a WxH image, but the painting is WxH") unless the
/// strokes were extracted from an image of the painting's size.
void check_strokes_fit(const StrokeSet& strokes, const cv::Mat& painting, const std::string& name);

/// Polygons from a JSON file: one polygon [[x,y],...], a list of them, or
/// {"polygons": [...]}; InputError naming the file otherwise.
std::vector<Polyline> read_polygons_file(const std::string& path);

/// Reads a scribble file {"scribbles": [{"path": [[x, y], ...], "speed": s,
/// "radius": r}]} (painting pixels; speed in pixels per frame, [-100, 100];
/// radius in (0, 10000] pixels, default 12). Throws InputError naming path,
/// the scribble and the key for a bad value or a point off the width x
/// height painting.
std::vector<Scribble> read_scribbles_file(const std::string& path, int width, int height);

/// Throws InputError(output, "is also an input (...); give another path")
/// when output names the same file as one of inputs (empty names skipped).
void check_not_an_input(const std::string& output, const std::vector<std::string>& inputs);

/// Throws InputError(path, ...) unless path's extension is a picture format
/// this build writes (checked before any work, so no run fails at its end).
void check_picture_output(const std::string& path);

/// Every file a project run reads (issue 18: no output may be one of them):
/// the project file itself, its painting, cached strokes and obstacle mask.
std::vector<std::string> project_inputs(const Project& project, const std::string& path);

/// What the commands say when the water was identified along the painted
/// lines' orientation (used) instead of the direction typed (given): one
/// line, or "" when they agree within half a degree.
std::string direction_note(const Vec2& given, const Vec2& used);

/// What the commands say instead of "the water is left blank" when no water
/// stroke was found and the painted lines run more than min_deg
/// (extraction.water.min_direction_correction) from the direction water was
/// told along (used: the direction given, or the lines' within reach of it):
/// one line naming their orientation and the --direction that follows them,
/// or "" when they agree with it (or there are none). given, used: the flow
/// (x right, y down); perpendicular: the painter's strokes run across the
/// flow; lines: WaterIdentification::lines.
std::string lines_note(const Vec2& given, const Vec2& used, bool perpendicular, const Vec2& lines,
                       double min_deg);

/// What the commands say when a region holds no water strokes (issue 11).
inline constexpr const char* kBlankWater =
    "no water strokes found; the water is left blank (it stays still; transfer stroke groups "
    "onto it to animate it)";
/// ... and when the water's texture moves on its own (a ripple net too faint to split).
inline constexpr const char* kNetWater =
    "no water strokes found; the water's ripple net moves as a texture (animation.texture)";

}  // namespace inkflow::pipeline
