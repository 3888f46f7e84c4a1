#include "input/tablet_mapping.hpp"

#include <stdexcept>

namespace hexpen::input {

TabletMapping::TabletMapping(double w, double h, WindowRect window, int rotation_deg)
    : tablet_w_(w), tablet_h_(h), window_(window), rotation_(rotation_deg) {
  if (w <= 0 || h <= 0 || window.width <= 0 || window.height <= 0)
    throw std::invalid_argument("tablet mapping: sizes must be positive");
  if (rotation_deg != 0 && rotation_deg != 90 && rotation_deg != 180 && rotation_deg != 270)
    throw std::invalid_argument("tablet mapping: rotation must be 0, 90, 180 or 270");
  const bool sideways = rotation_deg == 90 || rotation_deg == 270;
  const double rw = sideways ? h : w, rh = sideways ? w : h;  // the tablet as the user sees it
  const double window_aspect = window.width / window.height;
  if (rw / rh > window_aspect) used_h_ = rh, used_w_ = rh * window_aspect;
  else used_w_ = rw, used_h_ = rw / window_aspect;
  offset_u_ = (rw - used_w_) / 2;
  offset_v_ = (rh - used_h_) / 2;
}

ScreenPoint TabletMapping::map(double x, double y) const {
  double u = x, v = y;  // rotated tablet coordinates, origin at the user's top-left
  switch (rotation_) {
    case 90: u = tablet_h_ - y, v = x; break;
    case 180: u = tablet_w_ - x, v = tablet_h_ - y; break;
    case 270: u = y, v = tablet_w_ - x; break;
    default: break;
  }
  return {window_.x + (u - offset_u_) / used_w_ * window_.width,
          window_.y + (v - offset_v_) / used_h_ * window_.height};
}

}  // namespace hexpen::input

namespace hexpen::input {

std::pair<double, double> TabletMapping::unmap(ScreenPoint p) const {
  const double u = offset_u_ + (p.x - window_.x) / window_.width * used_w_;
  const double v = offset_v_ + (p.y - window_.y) / window_.height * used_h_;
  switch (rotation_) {
    case 90: return {v, tablet_h_ - u};
    case 180: return {tablet_w_ - u, tablet_h_ - v};
    case 270: return {tablet_w_ - v, u};
    default: return {u, v};
  }
}

}  // namespace hexpen::input
