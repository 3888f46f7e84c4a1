#pragma once
// A triangulated view of the model's surfaces, for drawing and picking. Plain data, no OCCT.
#include <array>
#include <cstdint>
#include <vector>

namespace hexpen::core {

struct TriangleMesh {
  std::vector<std::array<float, 3>> positions;
  std::vector<std::array<float, 3>> normals;     // per vertex, pointing out of the solid
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<int> triangle_surface;             // surface ID of each triangle
  // Each curve (B-rep edge) as a polyline within the same deflection, for drawing the edges.
  struct CurveLine {
    int curve_id = 0;
    std::vector<std::array<float, 3>> points;
  };
  std::vector<CurveLine> curves;
  struct VertexPoint {
    int vertex_id = 0;
    std::array<float, 3> point{};
  };
  std::vector<VertexPoint> vertices;
};

}  // namespace hexpen::core
