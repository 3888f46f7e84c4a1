#include "render/scene.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <Eigen/Geometry>

#include "core/pick.hpp"
#include "core/sweep_mesher.hpp"
#include "core/tessellate.hpp"

namespace hexpen::render {
namespace {

constexpr Colour kCurveColour{0.12f, 0.12f, 0.14f};
constexpr Colour kArrowColour{0.85f, 0.1f, 0.6f};
constexpr Colour kMeshEdgeColour{0.1f, 0.1f, 0.1f};
constexpr Colour kTouchingSiteColour{1.0f, 0.85f, 0.0f}, kJunctionColour{0.75f, 0.55f, 0.0f};
constexpr Colour kStrokeColour{0.05f, 0.1f, 0.45f}, kSheetColour{0.95f, 0.55f, 0.05f};

std::array<float, 3> to_float(const core::Point3& p) { return {float(p[0]), float(p[1]), float(p[2])}; }

}  // namespace

Colour surface_colour(int id) {
  // Golden-angle hues keep neighbouring ids apart; soft saturation for a CAD look.
  double hue = std::fmod(id * 137.508, 360.0) / 60.0;
  double x = 1 - std::abs(std::fmod(hue, 2.0) - 1);
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(hue)) {
    case 0: r = 1, g = x; break;
    case 1: r = x, g = 1; break;
    case 2: g = 1, b = x; break;
    case 3: g = x, b = 1; break;
    case 4: r = x, b = 1; break;
    default: r = 1, b = x; break;
  }
  auto soften = [](double c) { return float(0.35 + 0.55 * c); };
  return {soften(r), soften(g), soften(b)};
}

Scene model_scene(const core::TriangleMesh& surfaces, const std::map<int, Colour>& surface_colours) {
  Scene scene;
  scene.triangles = surfaces;
  scene.triangle_colours.reserve(surfaces.triangles.size());
  for (int id : surfaces.triangle_surface) {
    const auto own = surface_colours.find(id);
    scene.triangle_colours.push_back(own != surface_colours.end() ? own->second : surface_colour(id));
  }
  for (const auto& curve : surfaces.curves) scene.lines.push_back({curve.points, kCurveColour});
  return scene;
}

std::map<int, Colour> sweep_region_colours(const core::Model& model) {
  constexpr Colour kSource{0.25f, 0.45f, 0.9f}, kTarget{0.9f, 0.3f, 0.25f}, kLinking{0.35f, 0.75f, 0.4f},
      kNotSweepable{0.6f, 0.6f, 0.6f};
  std::map<int, Colour> colours;
  for (int id : model.volume_ids()) {
    const auto verdict = core::sweep_verdict(model, id);
    for (int surface : core::surfaces_of_volume(model, id)) {
      auto& c = colours[surface];
      if (!verdict.sweepable) c = kNotSweepable;
      else if (std::count(verdict.source_surfaces.begin(), verdict.source_surfaces.end(), surface)) c = kSource;
      else if (std::count(verdict.target_surfaces.begin(), verdict.target_surfaces.end(), surface)) c = kTarget;
      else c = kLinking;
    }
  }
  return colours;
}

Scene region_scene(const core::Model& model) {
  Scene scene = model_scene(core::tessellate(model), sweep_region_colours(model));
  add_sweep_arrows(model, scene);
  return scene;
}

void add_pen_state(const pen::PenSession& pen, Scene& scene) {
  if (const auto* stroke = pen.current_stroke()) add_polyline(*stroke, kStrokeColour, scene);
  if (const auto sheet = pen.sheet_preview())
    add_sheet_outline(sheet->path, sheet->direction, sheet->length, kSheetColour, scene);
}

void add_sweep_arrows(const core::Model& model, Scene& scene) {
  for (const auto& v : model.volumes()) {
    const auto verdict = core::sweep_verdict(model, v.id);
    if (!verdict.sweepable || verdict.height <= 0) continue;
    const Eigen::Vector3d d(verdict.direction[0], verdict.direction[1], verdict.direction[2]);
    const Eigen::Vector3d c(v.centroid[0], v.centroid[1], v.centroid[2]);
    const Eigen::Vector3d tail = c - 0.4 * verdict.height * d, head = c + 0.4 * verdict.height * d;
    // Any direction across the arrow for its barbs.
    Eigen::Vector3d across = d.cross(std::abs(d.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY());
    across.normalize();
    const double barb = 0.12 * verdict.height;
    auto point = [](const Eigen::Vector3d& p) { return std::array<float, 3>{float(p.x()), float(p.y()), float(p.z())}; };
    scene.top_lines.push_back({{point(tail), point(head)}, kArrowColour});
    scene.top_lines.push_back({{point(head - barb * d + barb * 0.5 * across), point(head),
                            point(head - barb * d - barb * 0.5 * across)},
                           kArrowColour});
  }
}

void add_polyline(const core::Polyline& points, const Colour& colour, Scene& scene) {
  SceneLine line{{}, colour};
  for (const auto& p : points) line.points.push_back(to_float(p));
  if (line.points.size() >= 2) scene.top_lines.push_back(std::move(line));
}

void add_sheet_outline(const core::Polyline& path, const core::Point3& direction, double length, const Colour& colour,
                       Scene& scene) {
  if (path.size() < 2) return;
  auto moved = [&](const core::Point3& p) {
    return core::Point3{p[0] + direction[0] * length, p[1] + direction[1] * length, p[2] + direction[2] * length};
  };
  core::Polyline far;
  for (const auto& p : path) far.push_back(moved(p));
  add_polyline(path, colour, scene);
  add_polyline(far, colour, scene);
  const std::size_t step = std::max<std::size_t>(1, path.size() / 6);
  for (std::size_t i = 0; i < path.size(); i += step) add_polyline({path[i], far[i]}, colour, scene);
  add_polyline({path.back(), far.back()}, colour, scene);
}

Scene medial_scene(const core::Model& model) {
  Scene scene;
  auto& tri = scene.triangles;
  int sheet_number = 0;
  for (int id : model.volume_ids()) {
    const core::MedialSummary mo = core::medial_object(model, id);
    for (const auto& sheet : mo.sheets) {
      const Colour colour = sheet.flap ? Colour{0.85f, 0.85f, 0.88f} : surface_colour(++sheet_number);
      for (std::size_t t = 0; t + 2 < sheet.triangles.size(); t += 3) {
        const Eigen::Vector3f a(sheet.triangles[t].data()), b(sheet.triangles[t + 1].data()),
            c(sheet.triangles[t + 2].data());
        Eigen::Vector3f n = (b - a).cross(c - a);
        if (n.norm() > 0) n.normalize();
        const auto base = std::uint32_t(tri.positions.size());
        for (int k = 0; k < 3; ++k) {
          tri.positions.push_back(sheet.triangles[t + k]);
          tri.normals.push_back({n.x(), n.y(), n.z()});  // lit from either side: the shader takes |n.z|
        }
        tri.triangles.push_back({base, base + 1, base + 2});
        tri.triangle_surface.push_back(0);
        scene.triangle_colours.push_back(colour);
      }
    }
  }
  for (const auto& curve : core::tessellate(model).curves) scene.lines.push_back({curve.points, kCurveColour});
  return scene;
}

void add_cut_suggestions(const std::vector<core::CutSuggestion>& cuts, Scene& scene) {
  auto line = [](const std::vector<core::Point3d>& points) {
    std::vector<std::array<float, 3>> out;
    for (const auto& p : points) out.push_back({float(p[0]), float(p[1]), float(p[2])});
    return out;
  };
  for (const auto& cut : cuts) {
    if (cut.junction.size() >= 2) scene.top_lines.push_back({line(cut.junction), kJunctionColour});
    for (const auto& site : cut.sites)
      if (site.points.size() >= 2) scene.top_lines.push_back({line(site.points), kTouchingSiteColour});
  }
}

Colour quality_colour(double sj) {
  const float t = std::isfinite(sj) ? float(std::clamp(sj, 0.0, 1.0)) : 0.0f;
  if (t < 0.5f) return {0.9f, 0.15f + 1.5f * t, 0.15f};          // red to yellow
  return {0.9f - 1.5f * (t - 0.5f), 0.9f, 0.15f + 0.2f * (t - 0.5f)};  // yellow to green
}

Scene mesh_scene(const core::HexMesh& mesh, const std::vector<double>& scaled_jacobian) {
  // A face on the boundary belongs to one hex only: count faces by their sorted node ids.
  struct FaceUse {
    int hex = 0, side = 0, uses = 0;
  };
  auto key = [](std::array<int, 4> f) {
    std::sort(f.begin(), f.end());
    std::uint64_t h = 1469598103934665603ull;
    for (int n : f) h = (h ^ std::uint64_t(n)) * 1099511628211ull;
    return std::pair{h, f};
  };
  struct KeyHash {
    std::size_t operator()(const std::pair<std::uint64_t, std::array<int, 4>>& k) const { return k.first; }
  };
  std::unordered_map<std::pair<std::uint64_t, std::array<int, 4>>, FaceUse, KeyHash> faces;
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h)
    for (int side = 0; side < 6; ++side) {
      auto& use = faces[key(core::hex_side_nodes(mesh.hexes[h], side))];
      use.hex = int(h), use.side = side, ++use.uses;
    }
  Scene scene;
  auto& tri = scene.triangles;
  for (const auto& [k, use] : faces) {
    if (use.uses != 1) continue;
    const auto f = core::hex_side_nodes(mesh.hexes[use.hex], use.side);
    Eigen::Vector3d p[4];
    for (int i = 0; i < 4; ++i) p[i] = Eigen::Vector3d(mesh.nodes[f[i]][0], mesh.nodes[f[i]][1], mesh.nodes[f[i]][2]);
    Eigen::Vector3d n = (p[2] - p[0]).cross(p[3] - p[1]);
    if (n.norm() > 0) n.normalize();
    const auto base = std::uint32_t(tri.positions.size());
    SceneLine edges{{}, kMeshEdgeColour};
    for (int i = 0; i < 4; ++i) {
      tri.positions.push_back({float(p[i].x()), float(p[i].y()), float(p[i].z())});
      tri.normals.push_back({float(n.x()), float(n.y()), float(n.z())});
      edges.points.push_back(tri.positions.back());
    }
    edges.points.push_back(edges.points.front());
    scene.lines.push_back(std::move(edges));
    const Colour colour = quality_colour(use.hex < int(scaled_jacobian.size()) ? scaled_jacobian[use.hex] : 1.0);
    for (auto t : {std::array<std::uint32_t, 3>{base, base + 1, base + 2}, {base, base + 2, base + 3}}) {
      tri.triangles.push_back(t);
      tri.triangle_surface.push_back(0);
      scene.triangle_colours.push_back(colour);
    }
  }
  return scene;
}

void append_quality_histogram(const std::vector<double>& sj, float x, float y, float width, float height,
                              std::vector<FlatVertex>& out) {
  std::array<int, 10> bins{};
  for (double q : sj) bins[std::size_t(std::clamp(std::isfinite(q) ? q : 0.0, 0.0, 0.999) * 10)]++;
  const int tallest = std::max(1, *std::max_element(bins.begin(), bins.end()));
  append_rectangle(x, y, x + width, y + height, {1, 1, 1, 0.85f}, out);
  const float bar = width / 10;
  for (int b = 0; b < 10; ++b) {
    const float h = height * float(bins[b]) / float(tallest);
    const auto c = quality_colour((b + 0.5) / 10);
    append_rectangle(x + b * bar + 1, y + height - h, x + (b + 1) * bar - 1, y + height, {c[0], c[1], c[2], 1}, out);
  }
}

}  // namespace hexpen::render
