#pragma once
// What a beautified stroke is: the 2D entity the user meant, with its fit.
#include <string_view>
#include <vector>

#include "gestures/stroke2d.hpp"

namespace hexpen::gestures {

enum class PrimitiveKind { Line, Polyline, Arc, Circle, Ellipse, Spline };
std::string_view primitive_name(PrimitiveKind kind);

struct Primitive2D {
  PrimitiveKind kind = PrimitiveKind::Spline;
  // RMS distance of the stroke's points from the fitted entity, divided by the stroke's length:
  // a size-free measure of how well the entity explains the stroke.
  double residual = 0;
  // Line and polyline: the vertices (2 for a line). Spline: the smoothed, resampled points.
  std::vector<Point2> points;
  // Arc and circle: centre and radius; arc: start and end angle (radians, counter-clockwise
  // sweep from start to end may exceed pi). Ellipse: centre, semi-axes, rotation of axis a.
  double cx = 0, cy = 0, radius = 0, start_angle = 0, end_angle = 0;
  double a = 0, b = 0, rotation = 0;
};

}  // namespace hexpen::gestures
