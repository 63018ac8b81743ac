// The known flow of a synthetic ink painting: a uniform stream, potential flow
// around circular rocks, and an optional whirl. It is the ground truth against
// which flow fields are scored.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace inkflow {

/// A circular rock the stream parts around (a doublet in potential flow).
struct SynthRock {
  Vec2 centre;          ///< painting pixels
  double radius = 0.0;  ///< pixels
};

/// A whirl: a Gaussian-cored vortex (Lamb–Oseen profile) faded out by a
/// Gaussian envelope. spin = +1 turns clockwise on screen (y down): the velocity
/// at centre + r * e is spin * perp(e) * speed(r), perp(x, y) = (-y, x).
struct SynthWhirl {
  Vec2 centre;
  double core_radius = 20.0;  ///< pixels; tangential speed peaks near 1.12 core radii
  double strength = 2.0;      ///< peak-ish tangential speed in units of the stream speed
  int spin = 1;               ///< +1 clockwise on screen, -1 counter-clockwise
  double envelope = 5.0;      ///< Gaussian fade radius, in core radii
};

/// The analytic velocity field, in painting pixels per unit time (x right, y down).
struct SyntheticFlow {
  Vec2 direction{1.0, 0.0};  ///< unit vector of the free stream
  double speed = 1.0;        ///< free-stream speed
  std::vector<SynthRock> rocks;
  std::optional<SynthWhirl> whirl;

  /// Velocity at p. Zero inside a rock.
  Vec2 velocity(const Vec2& p) const;
  /// Velocity of the whirl alone at p (zero without a whirl).
  Vec2 whirl_velocity(const Vec2& p) const;

  nlohmann::json to_json() const;
  /// Parses the "flow" object written by to_json; errors name source.
  static SyntheticFlow from_json(const nlohmann::json& j, const std::string& source);
};

}  // namespace inkflow
