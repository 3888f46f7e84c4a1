#pragma once
// Private to core/: the volume and centroid of one solid, robust to OpenCASCADE 7.6's surface
// integration, which misintegrates some trimmed periodic faces that splitting produces (seen on
// ../shared's mal_tige.brep cut at y = 27.04: one piece +1.7 %, its triangulation agreeing with
// the uncut part to 2e-5). The integral is cross-checked against a coarse triangulation's and
// the triangulation's figure wins when they disagree beyond its chordal error. OCCT's own
// integral is kept otherwise: on B-spline faces it is good to about 1e-7..1e-4 relative.
#include <TopoDS_Shape.hxx>
#include <gp_Pnt.hxx>

namespace hexpen::core {

struct SolidMeasure {
  double volume = 0;
  gp_Pnt centroid;
  bool from_triangulation = false;  // the exact integral failed its cross-check
};

SolidMeasure measure_solid(const TopoDS_Shape& solid);

}  // namespace hexpen::core
