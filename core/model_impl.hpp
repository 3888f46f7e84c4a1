#pragma once
// Private to core/: the OpenCASCADE side of Model. Never include from a public header.
#include <TopoDS_Compound.hxx>
#include <TopoDS_Shape.hxx>
#include <gp_Pnt.hxx>

#include <NCollection_DataMap.hxx>
#include <TopTools_ShapeMapHasher.hxx>

#include <memory>
#include <vector>

#include "core/entity_ids.hpp"
#include "core/model.hpp"
#include "core/solid_volume.hpp"

namespace hexpen::core {

struct Model::Impl {
  struct Volume {
    int id = 0;
    TopoDS_Shape solid;
  };
  std::vector<Volume> volumes;  // by increasing id
  int next_volume_id = 1;
  EntityIds ids;                // of every surface, curve and vertex of `compound()`
  // Measured volumes by solid, shared by the copies of a model (undo history): shapes never
  // change, and the cache's keys keep them alive, so an entry cannot go stale.
  std::shared_ptr<NCollection_DataMap<TopoDS_Shape, SolidMeasure, TopTools_ShapeMapHasher>> measures =
      std::make_shared<NCollection_DataMap<TopoDS_Shape, SolidMeasure, TopTools_ShapeMapHasher>>();
  // The solid's measure, from the cache; `verified` asks for the triangulation cross-check.
  const SolidMeasure& measure(const TopoDS_Shape& solid, bool verified = false) const;

  // All volumes as one compound; shared faces stay one shape.
  TopoDS_Compound compound() const;
  const Volume* find_volume(int id) const;

  // Adds solids as new volumes (fresh IDs for them and their entities).
  void add_solids(const TopoDS_Shape& shape_with_solids);
  // Replaces the volumes by the solids of `result`, carrying IDs through `history`:
  // a volume whose solid survived or was modified keeps its ID (its first image does);
  // `history` may be null when the result holds the old solids.
  void replace_all(const TopoDS_Shape& result, const Handle(BRepTools_History) & history);
};

// Builds a model of one or more solids with fresh IDs.
Model model_from_shape(const TopoDS_Shape& shape);

}  // namespace hexpen::core

namespace hexpen::core {

// Pairs of free surfaces of different volumes that lie on each other (see TopologyReport).
int count_unmerged_overlaps(const Model& model);

// A point strictly inside a face (not on its boundary), for classification and overlap tests.
bool point_inside_face(const TopoDS_Shape& face, gp_Pnt& point);

}  // namespace hexpen::core
