#pragma once
// Private to core/: the one webcut every cutting tool goes through.
#include <Bnd_Box.hxx>
#include <TopoDS_Shape.hxx>

#include <functional>
#include <string>

#include "core/webcut.hpp"

namespace hexpen::core {

// Splits `volume_ids` (empty: all) with the tool shape `make_tool` builds for the targets'
// bounding box: a sheet (face or shell) or a solid, whose boundary then cuts. Only the pieces
// of the targets are kept. `tool_name` names the tool in errors ("the swept sheet cuts none...").
CutResult webcut_with_tool(const Model& model, const std::vector<int>& volume_ids,
                           const std::function<TopoDS_Shape(const Bnd_Box&)>& make_tool,
                           const std::string& tool_name);

}  // namespace hexpen::core
