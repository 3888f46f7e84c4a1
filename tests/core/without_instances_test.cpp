#include "core/without_instances.hpp"

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRep_Builder.hxx>
#include <GProp_GProps.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <gp_Circ.hxx>
#include <gtest/gtest.h>

#include <map>

namespace hexpen::core {
namespace {

// How many faces, edges and vertices appear under more than one location.
int instanced(const TopoDS_Shape& shape) {
  int count = 0;
  for (const auto kind : {TopAbs_FACE, TopAbs_EDGE, TopAbs_VERTEX}) {
    std::map<const TopoDS_TShape*, TopLoc_Location> at;
    for (TopExp_Explorer ex(shape, kind); ex.More(); ex.Next()) {
      const auto [it, fresh] = at.emplace(ex.Current().TShape().get(), ex.Current().Location());
      if (!fresh && !it->second.IsEqual(ex.Current().Location())) ++count;
    }
  }
  return count;
}

double volume(const TopoDS_Shape& shape) {
  GProp_GProps props;
  BRepGProp::VolumeProperties(shape, props);
  return props.Mass();
}

int count(const TopoDS_Shape& shape, TopAbs_ShapeEnum kind) {
  int n = 0;
  for (TopExp_Explorer ex(shape, kind); ex.More(); ex.Next()) ++n;
  return n;
}

TEST(WithoutInstances, LeavesAShapeWithNoneAsItIs) {
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(1, 2, 3).Shape();
  EXPECT_TRUE(without_instances(box).IsEqual(box));
}

TEST(WithoutInstances, RebuildsADiskExtrudedWithItsTopAnInstanceOfItsBottom) {
  // OpenCASCADE's prism places its bottom face again, moved, as its top (so is ../shared's
  // mal_ecrou.brep made): one face, one circle for both rims.
  const TopoDS_Edge circle = BRepBuilderAPI_MakeEdge(gp_Circ(gp::XOY(), 5)).Edge();
  const TopoDS_Face disk = BRepBuilderAPI_MakeFace(BRepBuilderAPI_MakeWire(circle).Wire()).Face();
  const TopoDS_Shape slab = BRepPrimAPI_MakePrism(disk, gp_Vec(0, 0, 20)).Shape();
  ASSERT_GT(instanced(slab), 0);
  const TopoDS_Shape fixed = without_instances(slab);
  EXPECT_EQ(instanced(fixed), 0);
  EXPECT_EQ(count(fixed, TopAbs_SOLID), 1);
  EXPECT_EQ(count(fixed, TopAbs_FACE), 3);
  EXPECT_TRUE(BRepCheck_Analyzer(fixed).IsValid());
  EXPECT_NEAR(volume(fixed), M_PI * 25 * 20, 1e-6 * M_PI * 25 * 20);  // closed, facing out
}

TEST(WithoutInstances, CopiesAPartPlacedTwice) {
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(1, 2, 3).Shape();
  gp_Trsf along;
  along.SetTranslation(gp_Vec(10, 0, 0));
  TopoDS_Compound two;
  BRep_Builder builder;
  builder.MakeCompound(two);
  builder.Add(two, box);
  builder.Add(two, box.Moved(TopLoc_Location(along)));
  ASSERT_GT(instanced(two), 0);
  const TopoDS_Shape fixed = without_instances(two);
  EXPECT_EQ(instanced(fixed), 0);
  EXPECT_EQ(count(fixed, TopAbs_SOLID), 2);
  EXPECT_NEAR(volume(fixed), 12, 1e-9);
}

}  // namespace
}  // namespace hexpen::core
