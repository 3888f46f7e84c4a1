#include "core/perforated_plate.hpp"

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <TopTools_ListOfShape.hxx>
#include <gp_Ax2.hxx>

#include "core/model_impl.hpp"

namespace hexpen::core {

Model make_perforated_plate(int holes, double size, double thickness) {
  if (holes < 0 || holes > 100 || !(size > 0) || !(thickness > 0))
    throw ModelError("perforated plate: " + std::to_string(holes) + " holes a side do not fit");
  const TopoDS_Shape plate = BRepPrimAPI_MakeBox(size, size, thickness).Shape();
  if (holes == 0) return model_from_shape(plate);
  const double pitch = size / holes, radius = 0.3 * pitch;
  TopTools_ListOfShape arguments, tools;
  arguments.Append(plate);
  for (int i = 0; i < holes; ++i)
    for (int j = 0; j < holes; ++j)  // overshooting both faces, so each cuts cleanly through
      tools.Append(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt((i + 0.5) * pitch, (j + 0.5) * pitch, -1), gp_Dir(0, 0, 1)),
                                            radius, thickness + 2)
                       .Shape());
  BRepAlgoAPI_Cut cut;
  cut.SetArguments(arguments);
  cut.SetTools(tools);
  cut.Build();
  if (!cut.IsDone()) throw ModelError("perforated plate: cutting the holes failed");
  return model_from_shape(cut.Shape());
}

}  // namespace hexpen::core
