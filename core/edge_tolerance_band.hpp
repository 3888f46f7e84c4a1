#pragma once
// Private to core/: how much area a shape's curves leave uncertain. Each edge lies anywhere
// within its OpenCASCADE tolerance of its curve, so a boundary through them may be off by a strip
// that wide along each: the sum over the shape's edges (each once) of tolerance x length.
#include <TopoDS_Shape.hxx>

namespace hexpen::core {

double edge_tolerance_band(const TopoDS_Shape& shape);

}  // namespace hexpen::core
