#include "walkthrough/camera_controller.h"

#include <algorithm>
#include <cmath>

namespace inkflow {

CameraController::CameraController(const SceneCamera& home, double walk_speed,
                                   const CameraControls& controls)
    : home_(home), speed_(walk_speed), c_(controls) {
  reset();
}

void CameraController::reset() {
  position_ = home_.position;
  const double dx = home_.target[0] - position_[0], dy = home_.target[1] - position_[1],
               dz = home_.target[2] - position_[2];
  orbit_distance_ = std::sqrt(dx * dx + dy * dy + dz * dz);
  yaw_ = std::atan2(dx, -dz);
  pitch_ = std::asin(std::clamp(dy / std::max(1e-9, orbit_distance_), -1.0, 1.0));
  fov_ = home_.fov_deg;
}

Vec3 CameraController::forward() const {
  return {std::sin(yaw_) * std::cos(pitch_), std::sin(pitch_), -std::cos(yaw_) * std::cos(pitch_)};
}

Vec3 CameraController::target() const {
  const Vec3 f = forward();
  return {position_[0] + f[0] * orbit_distance_, position_[1] + f[1] * orbit_distance_,
          position_[2] + f[2] * orbit_distance_};
}

void CameraController::look(double dx, double dy) {
  yaw_ += dx * c_.look_per_pixel;
  pitch_ = std::clamp(pitch_ - dy * c_.look_per_pixel, -c_.max_pitch, c_.max_pitch);
}

void CameraController::orbit(double dx, double dy) {
  const Vec3 t = target();
  look(dx, dy);
  const Vec3 f = forward();
  for (int k = 0; k < 3; ++k) position_[k] = t[k] - f[k] * orbit_distance_;
}

void CameraController::zoom(double notches) {
  fov_ = std::clamp(fov_ - notches * c_.fov_per_notch, c_.min_fov, c_.max_fov);
}

void CameraController::walk(double right, double up, double fwd, double seconds) {
  const Vec3 f = forward();
  const Vec3 r{std::cos(yaw_), 0, std::sin(yaw_)};
  const double s = speed_ * seconds;
  for (int k = 0; k < 3; ++k) position_[k] += (r[k] * right + (k == 1 ? up : 0.0) + f[k] * fwd) * s;
}

SceneCamera CameraController::camera() const {
  SceneCamera c = home_;
  c.position = position_;
  c.target = target();
  c.fov_deg = fov_;
  return c;
}

bool InputEdges::pressed(int id, bool down) {
  if (id < 0) return false;
  if (static_cast<std::size_t>(id) >= was_.size()) was_.resize(id + 1, 0);
  const bool was = was_[id] != 0;
  was_[id] = down;
  return down && !was;
}

}  // namespace inkflow
