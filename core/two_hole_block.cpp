#include "core/two_hole_block.hpp"

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <gp_Ax2.hxx>

#include "core/model_impl.hpp"

namespace hexpen::core {

Model make_two_hole_block(const TwoHoleBlock& p) {
  if (p.hole_radius <= 0 || 2 * p.hole_radius >= std::min(p.length / 2, std::min(p.depth, p.height)))
    throw ModelError("two-hole block: hole radius " + std::to_string(p.hole_radius) +
                     " does not fit the block");
  TopoDS_Shape block = BRepPrimAPI_MakeBox(p.length, p.depth, p.height).Shape();
  // Cylinders overshoot both faces by 1 mm so the cuts go cleanly through.
  gp_Ax2 z_axis(gp_Pnt(p.z_hole_x, p.depth / 2, -1), gp_Dir(0, 0, 1));
  gp_Ax2 y_axis(gp_Pnt(p.y_hole_x, -1, p.height / 2), gp_Dir(0, 1, 0));
  TopoDS_Shape z_hole = BRepPrimAPI_MakeCylinder(z_axis, p.hole_radius, p.height + 2).Shape();
  TopoDS_Shape y_hole = BRepPrimAPI_MakeCylinder(y_axis, p.hole_radius, p.depth + 2).Shape();
  BRepAlgoAPI_Cut first(block, z_hole);
  if (!first.IsDone()) throw ModelError("two-hole block: cutting the z hole failed");
  BRepAlgoAPI_Cut second(first.Shape(), y_hole);
  if (!second.IsDone()) throw ModelError("two-hole block: cutting the y hole failed");
  return model_from_shape(second.Shape());
}

}  // namespace hexpen::core
