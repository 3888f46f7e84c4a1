#include "core/entity_ids.hpp"

#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopTools_ListOfShape.hxx>

#include <algorithm>
#include <set>
#include <utility>
#include <vector>

namespace hexpen::core {

TopAbs_ShapeEnum shape_type(EntityKind kind) {
  switch (kind) {
    case EntityKind::Surface: return TopAbs_FACE;
    case EntityKind::Curve: return TopAbs_EDGE;
    case EntityKind::Vertex: return TopAbs_VERTEX;
  }
  return TopAbs_SHAPE;
}

const char* entity_name(EntityKind kind) {
  switch (kind) {
    case EntityKind::Surface: return "surface";
    case EntityKind::Curve: return "curve";
    case EntityKind::Vertex: return "vertex";
  }
  return "entity";
}

int EntityIds::id(EntityKind kind, const TopoDS_Shape& shape) const {
  const auto& map = ids_[static_cast<int>(kind)];
  const int* found = map.Seek(shape);
  return found ? *found : 0;
}

TopoDS_Shape EntityIds::find(EntityKind kind, int wanted, const TopoDS_Shape& whole) const {
  TopTools_IndexedMapOfShape shapes;
  TopExp::MapShapes(whole, shape_type(kind), shapes);
  for (int i = 1; i <= shapes.Extent(); ++i)
    if (id(kind, shapes(i)) == wanted) return shapes(i);
  return {};
}

EntityIds EntityIds::carried(const Handle(BRepTools_History) & history,
                             const TopoDS_Shape& result) const {
  EntityIds out;
  out.next_ = next_;
  for (int k = 0; k < 3; ++k) {
    const auto kind = static_cast<EntityKind>(k);
    // image -> the ID of the shape it came from; an image of several shapes (faces glued by a
    // merge) takes the lowest ID. The map iterates in the order of the shapes' addresses, which
    // differs from run to run: sorted, a journal yields the same IDs every time.
    TopTools_DataMapOfShapeInteger origin;
    if (!history.IsNull()) {
      std::vector<std::pair<int, TopoDS_Shape>> by_id;
      for (TopTools_DataMapIteratorOfDataMapOfShapeInteger it(ids_[k]); it.More(); it.Next())
        by_id.emplace_back(it.Value(), it.Key());
      std::sort(by_id.begin(), by_id.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      for (const auto& [from_id, shape] : by_id)
        for (const TopoDS_Shape& image : history->Modified(shape))
          if (!origin.IsBound(image)) origin.Bind(image, from_id);
    }

    TopTools_IndexedMapOfShape shapes;
    TopExp::MapShapes(result, shape_type(kind), shapes);
    std::set<int> taken;
    std::vector<int> fresh;  // indices into `shapes` that get new IDs, in order
    for (int i = 1; i <= shapes.Extent(); ++i) {
      const TopoDS_Shape& s = shapes(i);
      int keep = 0;
      if (const int* same = ids_[k].Seek(s)) keep = *same;
      else if (const int* from = origin.Seek(s)) keep = *from;
      if (keep != 0 && taken.insert(keep).second) out.ids_[k].Bind(s, keep);
      else fresh.push_back(i);
    }
    for (int i : fresh) out.ids_[k].Bind(shapes(i), out.next_[k]++);
  }
  return out;
}

}  // namespace hexpen::core
