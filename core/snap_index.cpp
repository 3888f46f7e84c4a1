#include "core/snap_index.hpp"

#include <BRepAdaptor_Curve.hxx>
#include <BRepBndLib.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_BoundSortBox.hxx>
#include <Bnd_Box.hxx>
#include <Bnd_HArray1OfBox.hxx>
#include <TColStd_ListOfInteger.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Vertex.hxx>

#include <algorithm>

#include "core/model_impl.hpp"

namespace hexpen::core {

struct SnapIndex::Boxes {
  Bnd_BoundSortBox sorter;
  bool empty = true;
};

namespace {

constexpr int kCurveSamples = 64;  // points along a curve that is no line or circle

std::array<double, 3> xyz(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }
std::array<double, 3> xyz(const gp_Dir& d) { return {d.X(), d.Y(), d.Z()}; }

}  // namespace

SnapIndex::SnapIndex(const Model& model) : boxes_(std::make_unique<Boxes>()) {
  const auto& impl = model.impl();
  TopTools_IndexedMapOfShape edges;
  TopExp::MapShapes(impl.compound(), TopAbs_EDGE, edges);
  std::vector<Bnd_Box> boxes;
  for (int i = 1; i <= edges.Extent(); ++i) {
    const TopoDS_Edge edge = TopoDS::Edge(edges(i));
    if (BRep_Tool::Degenerated(edge)) continue;
    Bnd_Box box;
    BRepBndLib::Add(edge, box, false);  // from the curve: the edge may have no mesh yet
    if (box.IsVoid()) continue;
    SnapCurve c;
    c.id = impl.ids.id(EntityKind::Curve, edge);
    TopoDS_Vertex va, vb;
    TopExp::Vertices(edge, va, vb, true);
    if (va.IsNull() || vb.IsNull()) continue;
    c.a = xyz(BRep_Tool::Pnt(va)), c.b = xyz(BRep_Tool::Pnt(vb));
    c.vertex_a = impl.ids.id(EntityKind::Vertex, va), c.vertex_b = impl.ids.id(EntityKind::Vertex, vb);
    BRepAdaptor_Curve curve(edge);
    if (curve.GetType() == GeomAbs_Line) {
      c.kind = SnapCurve::Kind::Line;
    } else if (curve.GetType() == GeomAbs_Circle) {
      c.kind = SnapCurve::Kind::Circle;
      const gp_Circ circle = curve.Circle();
      c.centre = xyz(circle.Location()), c.axis = xyz(circle.Axis().Direction()), c.radius = circle.Radius();
    } else {
      const double u0 = curve.FirstParameter(), u1 = curve.LastParameter();
      const bool reversed = edge.Orientation() == TopAbs_REVERSED;  // a and b follow the edge's orientation
      for (int k = 0; k <= kCurveSamples; ++k) {
        const double t = double(k) / kCurveSamples;
        c.samples.push_back(xyz(curve.Value(reversed ? u1 + (u0 - u1) * t : u0 + (u1 - u0) * t)));
      }
    }
    curves_.push_back(c);
    box.Enlarge(Precision::Confusion());
    boxes.push_back(box);
  }
  for (const auto& v : impl.volumes) {
    Bnd_Box box;
    BRepBndLib::Add(v.solid, box, false);
    if (box.IsVoid()) continue;
    const gp_Pnt lo = box.CornerMin(), hi = box.CornerMax();
    volume_boxes_[v.id] = {lo.X(), lo.Y(), lo.Z(), hi.X(), hi.Y(), hi.Z()};
  }
  if (boxes.empty()) return;
  Handle(Bnd_HArray1OfBox) array = new Bnd_HArray1OfBox(1, int(boxes.size()));
  Bnd_Box all;
  for (std::size_t i = 0; i < boxes.size(); ++i) array->SetValue(int(i) + 1, boxes[i]), all.Add(boxes[i]);
  boxes_->sorter.Initialize(all, array);
  boxes_->empty = false;
}

SnapIndex::~SnapIndex() = default;
SnapIndex::SnapIndex(SnapIndex&&) noexcept = default;
SnapIndex& SnapIndex::operator=(SnapIndex&&) noexcept = default;

std::optional<std::array<double, 6>> SnapIndex::volume_box(int volume_id) const {
  const auto it = volume_boxes_.find(volume_id);
  if (it == volume_boxes_.end()) return std::nullopt;
  return it->second;
}

std::vector<const SnapCurve*> SnapIndex::near(const std::vector<std::array<double, 3>>& points, double margin) const {
  std::vector<const SnapCurve*> out;
  if (boxes_->empty || points.empty()) return out;
  Bnd_Box box;
  for (const auto& p : points) box.Add(gp_Pnt(p[0], p[1], p[2]));
  box.Enlarge(std::max(margin, Precision::Confusion()));
  const TColStd_ListOfInteger& hits = boxes_->sorter.Compare(box);
  for (TColStd_ListOfInteger::Iterator it(hits); it.More(); it.Next()) out.push_back(&curves_[it.Value() - 1]);
  std::sort(out.begin(), out.end(), [](const SnapCurve* x, const SnapCurve* y) { return x->id < y->id; });
  return out;
}

}  // namespace hexpen::core
