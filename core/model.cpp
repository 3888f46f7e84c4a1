#include "core/model.hpp"

#include <BRepBndLib.hxx>
#include <BRepGProp.hxx>
#include <BRep_Builder.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <TopAbs_ShapeEnum.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>

#include <algorithm>
#include <set>

#include "core/model_impl.hpp"
#include "core/without_instances.hpp"

namespace hexpen::core {

TopoDS_Compound Model::Impl::compound() const {
  TopoDS_Compound c;
  BRep_Builder builder;
  builder.MakeCompound(c);
  for (const auto& v : volumes) builder.Add(c, v.solid);
  return c;
}

const SolidMeasure& Model::Impl::measure(const TopoDS_Shape& solid, bool verified) const {
  if (const SolidMeasure* known = measures->Seek(solid))
    if (known->verified || !verified) return *known;
  return *measures->Bound(solid, measure_solid(solid, verified));
}

const Model::Impl::Volume* Model::Impl::find_volume(int id) const {
  for (const auto& v : volumes)
    if (v.id == id) return &v;
  return nullptr;
}

void Model::Impl::add_solids(const TopoDS_Shape& shape) {
  const TopoDS_Shape solids = without_instances(shape);  // core/ keys faces and curves by their TShape
  for (TopExp_Explorer ex(solids, TopAbs_SOLID); ex.More(); ex.Next())
    volumes.push_back({next_volume_id++, ex.Current()});
  ids = ids.carried(nullptr, compound());
}

void Model::Impl::replace_all(const TopoDS_Shape& result, const Handle(BRepTools_History) & history) {
  TopTools_IndexedMapOfShape solids;
  TopExp::MapShapes(result, TopAbs_SOLID, solids);
  std::vector<Volume> next;
  std::set<int> taken;
  std::vector<TopoDS_Shape> fresh;
  for (int i = 1; i <= solids.Extent(); ++i) {
    const TopoDS_Shape& s = solids(i);
    int keep = 0;
    for (const auto& old : volumes) {
      if (old.solid.IsSame(s)) keep = old.id;
      else if (!history.IsNull())
        for (const TopoDS_Shape& image : history->Modified(old.solid))
          if (image.IsSame(s)) keep = old.id;
      if (keep) break;
    }
    if (keep && taken.insert(keep).second) next.push_back({keep, s});
    else fresh.push_back(s);
  }
  for (const auto& s : fresh) next.push_back({next_volume_id++, s});
  std::sort(next.begin(), next.end(), [](const Volume& a, const Volume& b) { return a.id < b.id; });
  volumes = std::move(next);
  ids = ids.carried(history, compound());
}

Model model_from_shape(const TopoDS_Shape& shape) {
  auto impl = std::make_unique<Model::Impl>();
  impl->add_solids(shape);
  return Model(std::move(impl));
}

Model::Model() : impl_(std::make_unique<Impl>()) {}
Model::Model(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Model::~Model() = default;
Model::Model(const Model& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
Model& Model::operator=(const Model& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}
Model::Model(Model&&) noexcept = default;
Model& Model::operator=(Model&&) noexcept = default;

bool Model::empty() const { return impl_->volumes.empty(); }

namespace {

int count(const TopoDS_Shape& shape, TopAbs_ShapeEnum kind) {
  TopTools_IndexedMapOfShape map;
  TopExp::MapShapes(shape, kind, map);
  return map.Extent();
}

}  // namespace

ModelSummary Model::summary() const {
  ModelSummary s;
  if (empty()) return s;
  const TopoDS_Compound shape = impl_->compound();
  s.volumes = static_cast<int>(impl_->volumes.size());
  s.surfaces = count(shape, TopAbs_FACE);
  s.curves = count(shape, TopAbs_EDGE);
  s.vertices = count(shape, TopAbs_VERTEX);
  s.volume = total_volume();
  TopTools_IndexedMapOfShape faces;  // each shared face once
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  for (int i = 1; i <= faces.Extent(); ++i) {
    GProp_GProps props;
    BRepGProp::SurfaceProperties(faces(i), props);
    s.area += props.Mass();
  }
  Bnd_Box box;
  BRepBndLib::AddOptimal(shape, box, /*useTriangulation=*/false);
  if (!box.IsVoid()) box.Get(s.bbox[0], s.bbox[1], s.bbox[2], s.bbox[3], s.bbox[4], s.bbox[5]);
  return s;
}

double Model::total_volume(bool verified) const {
  double v = 0;
  for (const auto& volume : impl_->volumes) v += impl_->measure(volume.solid, verified).volume;
  return v;
}

double Model::volume_tolerance() const {
  double t = 0;
  for (const auto& volume : impl_->volumes) t += impl_->measure(volume.solid, true).tolerance_volume;
  return t;
}

std::vector<VolumeInfo> Model::volumes() const {
  std::vector<VolumeInfo> out;
  for (const auto& v : impl_->volumes) {
    const SolidMeasure& m = impl_->measure(v.solid);
    const gp_Pnt& c = m.centroid;
    out.push_back({v.id, m.volume, count(v.solid, TopAbs_FACE), {c.X(), c.Y(), c.Z()}});
  }
  return out;
}

std::vector<int> Model::volume_ids() const {
  std::vector<int> ids;
  for (const auto& v : impl_->volumes) ids.push_back(v.id);
  return ids;
}

TopologyReport Model::topology() const {
  TopologyReport r;
  TopTools_IndexedDataMapOfShapeListOfShape face_solids;
  const TopoDS_Compound shape = impl_->compound();
  TopExp::MapShapesAndUniqueAncestors(shape, TopAbs_FACE, TopAbs_SOLID, face_solids);
  for (int i = 1; i <= face_solids.Extent(); ++i) {
    int n = face_solids(i).Extent();
    if (n == 1) ++r.free_surfaces;
    else if (n == 2) ++r.shared_surfaces;
    else if (n > 2) ++r.nonmanifold_surfaces;
  }
  return r;
}

int Model::unmerged_overlaps() const { return count_unmerged_overlaps(*this); }

}  // namespace hexpen::core
