#pragma once
// Private to core/: the volume and centroid of one solid, robust to OpenCASCADE 7.6's surface
// integration, which misintegrates some trimmed periodic faces that splitting produces (seen on
// ../shared's mal_tige.brep cut at y = 27.04: one piece +1.7 %, its triangulation agreeing with
// the uncut part to 2e-5). A verified measure cross-checks the integral against a triangulation's
// and the triangulation's figure wins when they disagree beyond its chordal error; OCCT's own
// integral is kept otherwise. A verified measure integrates adaptively to 1e-7 relative: OCCT's
// fixed Gauss rule is off by up to 3e-4 on B-spline solids (HexMe's M5 cut in four).
// Triangulating costs more than the cut itself, so callers verify only when the fast figure
// looks wrong (volume_check.cpp).
#include <TopoDS_Shape.hxx>
#include <gp_Pnt.hxx>

namespace hexpen::core {

struct SolidMeasure {
  double volume = 0;
  gp_Pnt centroid;
  bool verified = false;            // cross-checked against a triangulation
  bool from_triangulation = false;  // the integral failed its cross-check
  // How far `volume` may move with no material lost (verified only): each face may lie anywhere
  // within its OpenCASCADE tolerance (the sum of tolerance x area over the faces), and faces
  // meet only within their edges' tolerances (solid_volume.cpp, edge_gap_volume).
  double tolerance_volume = 0;
};

SolidMeasure measure_solid(const TopoDS_Shape& solid, bool verify);

}  // namespace hexpen::core
