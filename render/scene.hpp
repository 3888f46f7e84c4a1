#pragma once
// What the viewer and snapshots draw, as plain data built from the model, the pen session and
// the mesh: lit triangles with a colour each (the model's surfaces, or a hex mesh's boundary
// coloured by element quality) and 3D lines (curves, sweep arrows, the current stroke, the
// cutting sheet's outline). The 2D overlay (ink, histogram) is render/ink.hpp's.
#include <array>
#include <map>
#include <vector>

#include "core/cut_suggestions.hpp"
#include "core/hex_mesh.hpp"
#include "core/medial_object.hpp"
#include "core/model.hpp"
#include "core/triangle_mesh.hpp"
#include "core/webcut.hpp"  // Polyline
#include "pen/pen_session.hpp"
#include "render/ink.hpp"

namespace hexpen::render {

using Colour = std::array<float, 3>;

struct SceneLine {
  std::vector<std::array<float, 3>> points;
  Colour colour{};
};

struct Scene {
  core::TriangleMesh triangles;
  std::vector<Colour> triangle_colours;  // one per triangle
  std::vector<SceneLine> lines;
  std::vector<SceneLine> top_lines;  // drawn over the surfaces: arrows inside the solid, strokes, sheets
};

// The colour of surface `id` (1-based): a fixed palette so a surface keeps its colour.
Colour surface_colour(int id);

// The model's surfaces, each in its `surface_colours` entry or else its palette colour, and its
// curves in dark grey.
Scene model_scene(const core::TriangleMesh& surfaces, const std::map<int, Colour>& surface_colours = {});

// Colours for the sweep verdict of each volume (core/sweep_mesher.hpp): a sweepable volume's
// source surfaces blue, target surfaces red, the rest green; a volume that cannot be swept grey.
std::map<int, Colour> sweep_region_colours(const core::Model& model);

// The model with its sweepable regions: surfaces in sweep_region_colours(), the sweep arrows.
Scene region_scene(const core::Model& model);

// The pen session's current stroke on the model and the sheet a cut would sweep from it.
void add_pen_state(const pen::PenSession& pen, Scene& scene);

// An arrow through each sweepable volume's centroid along its sweep direction (source to
// target, core/sweep_mesher.hpp), as long as the sweep.
void add_sweep_arrows(const core::Model& model, Scene& scene);

// A polyline among the scene's top lines.
void add_polyline(const core::Polyline& points, const Colour& colour, Scene& scene);

// The sheet swept from `path` along `direction` by `length`: both ends of the sweep and a
// ruling every few points, so the user sees where it will cut.
void add_sheet_outline(const core::Polyline& path, const core::Point3& direction, double length, const Colour& colour,
                       Scene& scene);

// The medial object of every volume (core/medial_object.hpp) as lit triangles: trimmed sheets
// in the palette (by sheet), flaps pale grey; then the model's curves, so the MO shows inside
// its solid.
Scene medial_scene(const core::Model& model);

// The ideal cutting positions (core/cut_suggestions.hpp): each M-junction's touching sites on
// the boundary, bright over the model, and the junction inside it, thinner in colour.
void add_cut_suggestions(const std::vector<core::CutSuggestion>& cuts, Scene& scene);

// Red (scaled Jacobian 0 or below) through yellow (0.5) to green (1).
Colour quality_colour(double scaled_jacobian);

// The hex mesh's boundary faces, each in its hex's quality colour, with the quads' edges.
Scene mesh_scene(const core::HexMesh& mesh, const std::vector<double>& scaled_jacobian);

// Ten bars of the scaled Jacobian's histogram (0..1 in tenths, coloured by quality) in the
// rectangle (x, y, width, height) of the window, tallest bar full height. Appends to `out`.
void append_quality_histogram(const std::vector<double>& scaled_jacobian, float x, float y, float width, float height,
                              std::vector<FlatVertex>& out);

}  // namespace hexpen::render
