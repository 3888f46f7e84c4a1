#include "core/model.hpp"

#include <BRepBndLib.hxx>
#include <BRepGProp.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <TopAbs_ShapeEnum.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopExp.hxx>

#include "core/model_impl.hpp"

namespace hexpen::core {

Model::Model() : impl_(std::make_unique<Impl>()) {}
Model::Model(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Model::~Model() = default;
Model::Model(Model&&) noexcept = default;
Model& Model::operator=(Model&&) noexcept = default;

bool Model::empty() const { return impl_->shape.IsNull(); }

ModelSummary Model::summary() const {
  ModelSummary s;
  const TopoDS_Shape& shape = impl_->shape;
  if (shape.IsNull()) return s;
  auto count = [&](TopAbs_ShapeEnum kind) {
    TopTools_IndexedMapOfShape map;
    TopExp::MapShapes(shape, kind, map);
    return map.Extent();
  };
  s.volumes = count(TopAbs_SOLID);
  s.surfaces = count(TopAbs_FACE);
  s.curves = count(TopAbs_EDGE);
  s.vertices = count(TopAbs_VERTEX);
  GProp_GProps volume_props, area_props;
  BRepGProp::VolumeProperties(shape, volume_props);
  BRepGProp::SurfaceProperties(shape, area_props);
  s.volume = volume_props.Mass();
  s.area = area_props.Mass();
  Bnd_Box box;
  BRepBndLib::AddOptimal(shape, box, /*useTriangulation=*/false);
  if (!box.IsVoid()) box.Get(s.bbox[0], s.bbox[1], s.bbox[2], s.bbox[3], s.bbox[4], s.bbox[5]);
  return s;
}

}  // namespace hexpen::core
