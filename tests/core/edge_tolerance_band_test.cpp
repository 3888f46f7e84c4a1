#include "core/edge_tolerance_band.hpp"

#include <BRepPrimAPI_MakeBox.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gtest/gtest.h>

namespace hexpen::core {
namespace {

TEST(EdgeToleranceBand, SumsEachEdgesToleranceTimesItsLengthOnce) {
  // A 1 x 2 x 3 box: 12 edges, 24 long in all, each at OpenCASCADE's 1e-7 (each shared by two
  // faces, counted once).
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(1, 2, 3).Shape();
  EXPECT_NEAR(edge_tolerance_band(box), 24e-7, 1e-12);
  // One edge loosened to 1e-3 adds its length x (1e-3 - 1e-7).
  const TopoDS_Edge edge = TopoDS::Edge(TopExp_Explorer(box, TopAbs_EDGE).Current());
  const double length = edge_tolerance_band(edge) / BRep_Tool::Tolerance(edge);
  BRep_Builder().UpdateEdge(edge, 1e-3);
  EXPECT_NEAR(edge_tolerance_band(edge), length * 1e-3, 1e-12);
  EXPECT_NEAR(edge_tolerance_band(box), 24e-7 + length * (1e-3 - 1e-7), 1e-12);
}

}  // namespace
}  // namespace hexpen::core
