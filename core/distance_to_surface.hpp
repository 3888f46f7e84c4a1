#pragma once
// Private to core/: how far a point lies from a face's surface, to check that a volume's mesh
// lies on the geometry it was made for.
#include <TopoDS_Face.hxx>
#include <gp_Pnt.hxx>

#include <vector>

namespace hexpen::core {

// The largest distance from `points` to the surface `face` lies on (untrimmed: a point past the
// face's outline but on its plane counts as on it). Exact for planes, cylinders, cones, spheres
// and tori; by projection for other surfaces (B-splines...), 0 for a point no projection
// reaches.
double farthest_from_surface(const TopoDS_Face& face, const std::vector<gp_Pnt>& points);

}  // namespace hexpen::core
