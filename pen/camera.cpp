#include "pen/camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hexpen::pen {
namespace {
double rad(double deg) { return deg * std::numbers::pi / 180.0; }
}  // namespace

Eigen::Vector3d Camera::eye() const {
  double yaw = rad(yaw_deg), pitch = rad(pitch_deg);
  Eigen::Vector3d from_target(std::cos(pitch) * std::sin(yaw), -std::cos(pitch) * std::cos(yaw),
                              std::sin(pitch));
  return target + distance * from_target;
}

Eigen::Matrix4d Camera::view() const {
  Eigen::Vector3d f = (target - eye()).normalized();
  Eigen::Vector3d up(0, 0, 1);
  if (std::abs(f.dot(up)) > 0.999) up = Eigen::Vector3d(0, 1, 0);
  Eigen::Vector3d s = f.cross(up).normalized();
  Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye());
  m(1, 3) = -u.dot(eye());
  m(2, 3) = f.dot(eye());
  return m;
}

Eigen::Matrix4d Camera::projection() const {
  double n = near_plane(), fa = far_plane();
  double t = 1.0 / std::tan(rad(fov_y_deg) / 2);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (fa + n) / (n - fa);
  m(2, 3) = 2 * fa * n / (n - fa);
  m(3, 2) = -1;
  return m;
}

void Camera::fit(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  target = (lo + hi) / 2;
  double radius = std::max((hi - lo).norm() / 2, 1e-6);
  double half_fov = rad(std::min(fov_y_deg, fov_y_deg * aspect)) / 2;
  distance = radius / std::sin(half_fov) * 1.05;
}

Ray Camera::ray_through(double px, double py, int width, int height) const {
  double ndc_x = 2 * (px / width) - 1;
  double ndc_y = 1 - 2 * (py / height);
  Eigen::Matrix4d inv = (projection() * view()).inverse();
  Eigen::Vector4d near_h = inv * Eigen::Vector4d(ndc_x, ndc_y, -1, 1);
  Eigen::Vector4d far_h = inv * Eigen::Vector4d(ndc_x, ndc_y, 1, 1);
  Eigen::Vector3d a = near_h.head<3>() / near_h.w(), b = far_h.head<3>() / far_h.w();
  return {a, (b - a).normalized()};
}

Eigen::Vector3d Camera::project(const Eigen::Vector3d& world, int width, int height) const {
  Eigen::Vector4d clip = projection() * view() * world.homogeneous();
  Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  return {(ndc.x() + 1) / 2 * width, (1 - ndc.y()) / 2 * height, (ndc.z() + 1) / 2};
}

void Camera::orbit(double dx_px, double dy_px) {
  yaw_deg = std::fmod(yaw_deg - 0.4 * dx_px, 360.0);
  pitch_deg = std::clamp(pitch_deg + 0.4 * dy_px, -89.9, 89.9);
}

void Camera::pan(double dx_px, double dy_px, int height) {
  // At the target's depth one pixel spans this many mm.
  const double mm_per_px = 2 * distance * std::tan(rad(fov_y_deg) / 2) / std::max(height, 1);
  const Eigen::Matrix4d v = view();
  const Eigen::Vector3d right = v.block<1, 3>(0, 0).transpose(), up = v.block<1, 3>(1, 0).transpose();
  target += mm_per_px * (-dx_px * right + dy_px * up);
}

void Camera::zoom(double factor) {
  if (std::isfinite(factor) && factor > 0) distance = std::clamp(distance / factor, 1e-6, 1e9);
}

ViewAngles view_angles(const std::string& view) {
  if (view == "top") return {0, 89.9};
  if (view == "front") return {0, 0};
  return {};
}

Camera framed_view(const std::string& view, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double aspect) {
  Camera cam;
  const ViewAngles angles = view_angles(view);
  cam.yaw_deg = angles.yaw_deg, cam.pitch_deg = angles.pitch_deg;
  cam.aspect = aspect;
  cam.fit(lo, hi);
  return cam;
}

}  // namespace hexpen::pen
