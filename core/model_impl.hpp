#pragma once
// Private to core/: the OpenCASCADE side of Model. Never include from a public header.
#include <TopoDS_Shape.hxx>

#include "core/model.hpp"

namespace hexpen::core {

struct Model::Impl {
  TopoDS_Shape shape;
};

}  // namespace hexpen::core
