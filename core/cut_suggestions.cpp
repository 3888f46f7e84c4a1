#include "core/cut_suggestions.hpp"

#include <BRepAdaptor_Surface.hxx>
#include <BRepBndLib.hxx>
#include <Bnd_Box.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <set>

#include "core/command.hpp"
#include "core/model_impl.hpp"
#include "core/pick.hpp"

namespace hexpen::core {
namespace {

using Vec3 = Eigen::Vector3d;

Vec3 vec(const Point3d& p) { return {p[0], p[1], p[2]}; }
Point3d point(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

int id_of(const std::string& entity, const char* kind) {
  const std::string prefix = std::string(kind) + " ";
  return entity.rfind(prefix, 0) == 0 ? std::stoi(entity.substr(prefix.size())) : 0;
}

// `n` points evenly spaced along a polyline by arc length.
std::vector<Vec3> resampled(const std::vector<Point3d>& line, int n) {
  std::vector<Vec3> out;
  if (line.empty()) return out;
  std::vector<double> at{0};
  for (std::size_t i = 1; i < line.size(); ++i) at.push_back(at.back() + (vec(line[i]) - vec(line[i - 1])).norm());
  for (int k = 0; k < n; ++k) {
    const double s = at.back() * k / std::max(1, n - 1);
    const std::size_t i = std::min<std::size_t>(std::upper_bound(at.begin(), at.end(), s) - at.begin(), line.size() - 1);
    if (i == 0) { out.push_back(vec(line[0])); continue; }
    const double span = at[i] - at[i - 1], t = span > 0 ? (s - at[i - 1]) / span : 0;
    out.push_back((1 - t) * vec(line[i - 1]) + t * vec(line[i]));
  }
  return out;
}

// Touching sites are boundary samples, scattered about the true tangent points by up to the
// sampling distance: a moving average smooths them before they are shown or shape a cut.
std::vector<Point3d> smoothed(const std::vector<Point3d>& sites) {
  std::vector<Point3d> averaged;
  const int w = 2;
  for (int i = 0; i < int(sites.size()); ++i) {
    Vec3 sum = Vec3::Zero();
    int count = 0;
    for (int k = std::max(0, i - w); k <= std::min(int(sites.size()) - 1, i + w); ++k) sum += vec(sites[k]), ++count;
    averaged.push_back(point(sum / count));
  }
  return averaged;
}

std::string polyline_text(const std::vector<Vec3>& line) {
  std::string s = "polyline";
  for (const auto& p : line)
    for (int k = 0; k < 3; ++k) s += " " + number_text(p[k]);
  return s;
}

std::string plane_command(int volume, const Vec3& normal, const Vec3& at) {
  return "webcut volume " + std::to_string(volume) + " with plane normal " + number_text(normal.x()) + " " +
         number_text(normal.y()) + " " + number_text(normal.z()) + " point " + number_text(at.x()) + " " +
         number_text(at.y()) + " " + number_text(at.z());
}

// The surfaces meeting at a curve of the volume.
std::vector<int> surfaces_at_curve(const Model& model, const TopoDS_Shape& solid, int curve_id) {
  const auto& ids = model.impl().ids;
  TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
  TopExp::MapShapesAndAncestors(solid, TopAbs_EDGE, TopAbs_FACE, edge_faces);
  std::vector<int> out;
  for (int i = 1; i <= edge_faces.Extent(); ++i) {
    if (ids.id(EntityKind::Curve, edge_faces.FindKey(i)) != curve_id) continue;
    for (const auto& f : edge_faces(i)) {
      const int id = ids.id(EntityKind::Surface, f);
      if (std::find(out.begin(), out.end(), id) == out.end()) out.push_back(id);
    }
  }
  return out;
}

Vec3 normal_at(const Model& model, int surface, const std::vector<Point3d>& sites) {
  return vec(surface_normal_at(model, surface, sites[sites.size() / 2]));
}

// Through a concave curve: the sheets extended from the surfaces meeting there, the one most
// square to the junction's other touching surfaces first.
std::vector<std::string> cuts_at_concave_curve(const Model& model, const TopoDS_Shape& solid, int volume,
                                               const TouchingSite& at, const CutSuggestion& s) {
  std::vector<std::pair<double, int>> ranked;
  for (int surface : surfaces_at_curve(model, solid, id_of(at.entity, "curve"))) {
    const Vec3 n = normal_at(model, surface, at.points);
    double off_square = 0;
    for (const auto& site : s.sites)
      if (int other = id_of(site.entity, "surface"); other > 0 && !site.points.empty())
        off_square += std::abs(n.dot(normal_at(model, other, site.points)));
    ranked.push_back({off_square, surface});
  }
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::string> commands;
  for (auto [score, surface] : ranked)
    commands.push_back("webcut volume " + std::to_string(volume) + " with sheet extended from surface " +
                       std::to_string(surface));
  return commands;
}

// Where no B-rep entity lies: through the touching curves on the two most opposed surfaces
// (their balls' diameters, square to both), by a plane when they lie in one, else a loft ruled
// across them and grown past the volume on every side, so that it cuts right through as the
// plane would (a strip from one surface to the other only slits a ring).
std::vector<std::string> cuts_between_surfaces(const Model& model, int volume, double spacing, double size,
                                               const CutSuggestion& s) {
  int a = -1, b = -1;
  double most_opposed = -0.5;
  std::vector<Vec3> normals(s.sites.size(), Vec3::Zero());
  for (std::size_t i = 0; i < s.sites.size(); ++i)
    if (const int id = id_of(s.sites[i].entity, "surface"); id > 0 && s.sites[i].points.size() >= 2)
      normals[i] = normal_at(model, id, s.sites[i].points);
  for (int i = 0; i < int(s.sites.size()); ++i)
    for (int j = i + 1; j < int(s.sites.size()); ++j)
      if (const double d = normals[i].dot(normals[j]); d < most_opposed && normals[i].norm() > 0 && normals[j].norm() > 0)
        most_opposed = d, a = i, b = j;
  if (a < 0) return {};
  constexpr int kPoints = 8;
  auto la = resampled(s.sites[a].points, kPoints), lb = resampled(s.sites[b].points, kPoints);
  if ((la.front() - lb.front()).norm() + (la.back() - lb.back()).norm() >
      (la.front() - lb.back()).norm() + (la.back() - lb.front()).norm())
    std::reverse(lb.begin(), lb.end());

  Eigen::MatrixXd pts(2 * kPoints, 3);
  for (int i = 0; i < kPoints; ++i) pts.row(i) = la[i].transpose(), pts.row(kPoints + i) = lb[i].transpose();
  const Vec3 centre = pts.colwise().mean().transpose();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(pts.rowwise() - centre.transpose(), Eigen::ComputeThinV);
  const Vec3 normal = svd.matrixV().col(2);
  const double rms = svd.singularValues()(2) / std::sqrt(double(2 * kPoints));
  std::vector<std::string> commands;
  if (rms < spacing && std::abs(normal.dot(normals[a])) < 0.5 && std::abs(normal.dot(normals[b])) < 0.5)
    commands.push_back(plane_command(volume, normal, centre));
  // Sites bunched at one point give the loft no direction along the junction.
  if ((la.back() - la.front()).norm() < spacing || (lb.back() - lb.front()).norm() < spacing) return commands;
  // Ruled across, past the volume as a plane would be, along one direction: rulings along each
  // noisy pair of sites would cross far off.
  Vec3 across = Vec3::Zero();
  for (int i = 0; i < kPoints; ++i) across += la[i] - lb[i];
  across.normalize();
  for (int i = 0; i < kPoints; ++i) la[i] += size * across, lb[i] -= size * across;
  for (auto* line : {&la, &lb}) {  // along the junction's chord: its end segments are noisy
    auto& l = *line;
    const Vec3 along = (l.back() - l.front()).normalized();
    l.front() -= size * along, l.back() += size * along;
  }
  commands.push_back("webcut volume " + std::to_string(volume) + " with loft " + polyline_text(la) + " " +
                     polyline_text(lb));
  return commands;
}

// The axis direction of a cylindrical surface; zero for any other surface.
Vec3 cylinder_axis(const Model& model, int surface_id) {
  const TopoDS_Shape s = model.impl().ids.find(EntityKind::Surface, surface_id, model.impl().compound());
  if (s.IsNull()) return Vec3::Zero();
  BRepAdaptor_Surface surface(TopoDS::Face(s), false);
  if (surface.GetType() != GeomAbs_Cylinder) return Vec3::Zero();
  const gp_Dir d = surface.Cylinder().Axis().Direction();
  return {d.X(), d.Y(), d.Z()};
}

void add_separating_sheets(const Model& model, const MedialSummary& summary, std::vector<CutSuggestion>& out) {
  for (int i = 0; i < int(summary.sheets.size()); ++i) {
    const auto& sheet = summary.sheets[i];
    if (sheet.flap || sheet.triangles.size() < 9) continue;
    const Vec3 a = cylinder_axis(model, id_of(sheet.entity_a, "surface")),
               b = cylinder_axis(model, id_of(sheet.entity_b, "surface"));
    if (a.norm() == 0 || b.norm() == 0 || std::abs(a.dot(b)) > 0.9) continue;
    Vec3 centre = Vec3::Zero();
    for (const auto& t : sheet.triangles) centre += Vec3(t[0], t[1], t[2]) / double(sheet.triangles.size());
    // Parallel to both axes, so that each side stays sweepable along its own.
    const Vec3 normal = a.cross(b).normalized();
    CutSuggestion s;
    s.volume_id = summary.volume_id, s.kind = "separating_sheet", s.sheet = i;
    for (const auto& g : summary.groups)
      if (std::find(g.sheets.begin(), g.sheets.end(), i) != g.sheets.end()) s.groups.push_back(g.id);
    s.sites = {{sheet.entity_a, {}}, {sheet.entity_b, {}}};
    s.commands.push_back(plane_command(summary.volume_id, normal, centre));
    out.push_back(std::move(s));
  }
}

}  // namespace

std::vector<CutSuggestion> suggest_cuts(const Model& model, const MedialSummary& summary) {
  const auto* volume = model.impl().find_volume(summary.volume_id);
  if (!volume) return {};
  Bnd_Box box;
  BRepBndLib::Add(volume->solid, box);
  const double size = std::sqrt(box.SquareExtent());
  std::vector<CutSuggestion> out;
  // First the sheets between holes that cross: a cut there must be made whatever else is.
  add_separating_sheets(model, summary, out);
  const std::size_t separating = out.size();
  for (const auto& j : summary.junctions) {
    if (j.kind != 'M') continue;
    const auto& curve = summary.curves[j.curve];
    CutSuggestion s;
    s.volume_id = summary.volume_id;
    s.curve = j.curve;
    s.groups = j.groups;
    s.junction = curve.polyline;
    for (std::size_t k = 0; k < curve.entities.size(); ++k)
      if (k < curve.touching.size() && !curve.touching[k].empty())
        s.sites.push_back({curve.entities[k], smoothed(curve.touching[k])});
    if (s.sites.empty()) continue;
    for (const auto& site : s.sites)
      if (id_of(site.entity, "curve") > 0)
        for (auto& cmd : cuts_at_concave_curve(model, volume->solid, summary.volume_id, site, s))
          if (std::find(s.commands.begin(), s.commands.end(), cmd) == s.commands.end()) s.commands.push_back(cmd);
    if (s.commands.empty()) s.commands = cuts_between_surfaces(model, summary.volume_id, summary.spacing, size, s);
    out.push_back(std::move(s));
  }
  // The longest junctions first: the largest interfaces between regions.
  std::stable_sort(out.begin() + long(separating), out.end(), [&](const CutSuggestion& a, const CutSuggestion& b) {
    return summary.curves[a.curve].length > summary.curves[b.curve].length;
  });
  return out;
}

}  // namespace hexpen::core
