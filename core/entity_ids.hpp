#pragma once
// Private to core/: stable integer IDs of surfaces, curves and vertices, carried through the
// history of every OpenCASCADE operation. Shapes are keyed ignoring orientation (IsSame).
#include <BRepTools_History.hxx>
#include <TopAbs_ShapeEnum.hxx>
#include <TopTools_DataMapOfShapeInteger.hxx>
#include <TopoDS_Shape.hxx>

#include <array>

namespace hexpen::core {

enum class EntityKind { Surface = 0, Curve = 1, Vertex = 2 };
TopAbs_ShapeEnum shape_type(EntityKind kind);
const char* entity_name(EntityKind kind);  // "surface", "curve", "vertex"

class EntityIds {
 public:
  // The ID of a face, edge or vertex; 0 when it has none.
  int id(EntityKind kind, const TopoDS_Shape& shape) const;
  // The sub-shape of `whole` with this ID, or a null shape.
  TopoDS_Shape find(EntityKind kind, int id, const TopoDS_Shape& whole) const;

  // IDs for every face, edge and vertex of `result`: kept where the shape survived, handed to
  // the first image (in `result`'s topological order) of a shape the history split or changed,
  // fresh ones otherwise, in that same order, so a journal always yields the same IDs.
  // `history` may be null (no operation: fresh IDs only for shapes without one).
  EntityIds carried(const Handle(BRepTools_History) & history, const TopoDS_Shape& result) const;

 private:
  std::array<TopTools_DataMapOfShapeInteger, 3> ids_;
  std::array<int, 3> next_{1, 1, 1};
};

}  // namespace hexpen::core
