#pragma once
// Webcuts: split volumes by a cutting surface, keeping only the pieces inside each target
// volume. Each function returns the new model and leaves its argument untouched, so a command
// that fails changes nothing.
#include <array>
#include <string>
#include <vector>

#include "core/model.hpp"
#include "core/plane.hpp"

namespace hexpen::core {

struct CutResult {
  Model model;
  std::vector<int> cut_volumes;      // targets the surface split
  std::vector<int> new_volumes;      // IDs of the pieces that got new IDs
};

// Splits `volume_ids` (empty = all) by the plane. Throws ModelError when an ID is unknown or
// the plane cuts none of the targets (misses them or only touches them).
// The first piece of a split volume (in OpenCASCADE's result order) keeps the volume's ID.
CutResult webcut_with_plane(const Model& model, const std::vector<int>& volume_ids, const Plane& plane);

using Point3 = std::array<double, 3>;
using Polyline = std::vector<Point3>;

// The other cutting tools. Each builds a sheet (or a solid whose boundary cuts), extended where
// the tool allows it to the targets' bounding box, and cuts with it as webcut_with_plane does.

// The surface's underlying geometry, untrimmed: a plane or a B-spline grown past the targets,
// a cylinder, cone, sphere or torus closed around its axis.
CutResult webcut_with_extended_surface(const Model& model, const std::vector<int>& volume_ids, int surface_id);

// The polyline (a beautified stroke projected on the model) with its end segments extended,
// swept both ways along `direction` (the surface normal at the stroke's midpoint, or the view
// direction) past the targets.
CutResult webcut_with_swept_polyline(const Model& model, const std::vector<int>& volume_ids,
                                     const Polyline& polyline, const Point3& direction);

// The circle (centre, axis, radius) swept both ways along `direction` past the targets: a tube
// that cuts out the ring a beautified, snapped circle or arc (taken whole) was drawn for.
CutResult webcut_with_swept_circle(const Model& model, const std::vector<int>& volume_ids, const Point3& centre,
                                   const Point3& axis, double radius, const Point3& direction);

// A curve, or a surface, revolved a full turn about the axis of a circular (periodic) curve.
CutResult webcut_with_revolved_curve(const Model& model, const std::vector<int>& volume_ids, int curve_id,
                                     int axis_curve_id);
CutResult webcut_with_revolved_surface(const Model& model, const std::vector<int>& volume_ids,
                                       int surface_id, int axis_curve_id);

// The surface swept along a curve: the swept solid's boundary cuts.
CutResult webcut_with_surface_along_curve(const Model& model, const std::vector<int>& volume_ids,
                                          int surface_id, int curve_id);

// A surface filling the closed loop of the curves (in any order).
CutResult webcut_with_loop(const Model& model, const std::vector<int>& volume_ids,
                           const std::vector<int>& curve_ids);

// A surface lofted through two or more polylines (the medial tool's tangent-point polylines).
CutResult webcut_with_loft(const Model& model, const std::vector<int>& volume_ids,
                           const std::vector<Polyline>& sections);

}  // namespace hexpen::core
