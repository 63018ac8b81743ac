// Between the viewer's screen and the painting (issue 5: scribble points
// clicked in the viewer): a window pixel's ray through the scene camera meets
// a layer's plane at a painting point, and a painting point on a plane
// projects to a window pixel (for drawing the scribble over the view). The
// camera and projection are the scene renderer's (glm::perspective and
// lookAt with +y up).
#pragma once

#include <optional>

#include "core/geometry.h"
#include "walkthrough/scene_renderer.h"

namespace inkflow {

/// The painting point (pixels, origin top-left, y down) under window pixel
/// `screen` (pixels, origin top-left, y down, centre of pixel (i, j) at
/// (i + 0.5, j + 0.5)) of a width x height view, on the plane depth painting
/// pixels in front of the background; units: scene units per painting pixel.
/// Empty when the ray runs parallel to the plane or away from it.
std::optional<Vec2> screen_to_painting(const SceneCamera& camera, int width, int height,
                                       const Vec2& screen, double depth, double units);

/// The window pixel where a painting point on the plane at depth (px) is
/// seen; empty when it lies behind the camera.
std::optional<Vec2> painting_to_screen(const SceneCamera& camera, int width, int height,
                                       const Vec2& painting, double depth, double units);

}  // namespace inkflow
