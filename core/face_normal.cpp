#include "core/face_normal.hpp"

#include <BRepAdaptor_Surface.hxx>
#include <gp_Pln.hxx>

namespace hexpen::core {

std::optional<gp_Dir> planar_outward_normal(const TopoDS_Face& face) {
  BRepAdaptor_Surface s(face, false);
  if (s.GetType() != GeomAbs_Plane) return std::nullopt;
  const gp_Pln plane = s.Plane();
  gp_Dir n = plane.Axis().Direction();
  if (!plane.Position().Direct()) n.Reverse();
  if (face.Orientation() == TopAbs_REVERSED) n.Reverse();
  return n;
}

}  // namespace hexpen::core
