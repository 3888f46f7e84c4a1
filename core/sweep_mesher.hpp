#pragma once
// Hex meshing of a decomposed model, one volume at a time, into one conformal mesh.
//  - Scheme: a volume whose faces all contain one direction except planar source faces in one
//    plane and planar target faces in another (a translational sweep) is swept along it; a
//    six-sided volume of four-sided planar faces is the special case "map". Several faces at an
//    end (imprinted by neighbours) sweep many-to-one: the source is split along the targets'
//    outlines and meshed piece by piece. One source and one parallel target joined by linking
//    faces that each run from end to end sweep tapered (a frustum: the inner nodes by the
//    least-squares affine map of the boundary's move, core/affine_fit.hpp); one target face that
//    is not planar and square to the sweep but looks along it everywhere (a dome, an oblique cut)
//    takes each node straight along the direction to where its line meets it; a source in a plane
//    through the axis of every other face turns about it (a bend). Other volumes are not
//    meshed: the verdict names the surface that breaks the sweep.
//  - Source faces: a four-sided face with matching opposite intervals gets a structured
//    (transfinite) grid, any other an all-quad mesh from Gmsh. Every curve's interval count
//    is a function of the curve alone (core/quad_mesher.hpp), so faces shared by two volumes
//    get the same nodes from both sides, which are then merged; an end face shared by two
//    volumes is meshed once, by the first swept, and the other reuses that mesh.
#include <array>
#include <string>
#include <vector>

#include "core/hex_mesh.hpp"
#include "core/hex_quality.hpp"
#include "core/model.hpp"

namespace hexpen::core {

struct SweepVerdict {
  int volume_id = 0;
  bool sweepable = false;
  std::string scheme;                 // "map", "sweep", or "none"
  int source_surface = 0, target_surface = 0;        // the first of each end
  std::vector<int> source_surfaces, target_surfaces;  // all of each end (many-to-one: several)
  std::array<double, 3> direction{};  // from source to target, unit
  double height = 0;
  std::string reason;                 // why not, naming the surface at fault
};

SweepVerdict sweep_verdict(const Model& model, int volume_id);

struct MeshOptions {
  double size = 0;  // target edge length; 0: automatic (about 2000 hexes for the whole model)
  bool rings = true;  // may mesh ends with one hole as a ring (mesh_model retries without when
                      // that leaves a shared surface nonconformal)
};

struct VolumeMeshReport {
  SweepVerdict verdict;
  int hexes = 0;
  double sj_min = 0, sj_mean = 0;
  std::array<int, 20> sj_histogram{};  // as QualitySummary's: bins of 0.1 from -1 to 1
};

struct MeshResult {
  HexMesh mesh;
  double size = 0;
  std::vector<VolumeMeshReport> volumes;
  QualitySummary quality;
  std::vector<double> scaled_jacobian;  // per hex
  int nonconformal_surfaces = 0;        // shared surfaces whose two meshes do not match
  std::vector<int> nonconformal_surface_ids;  // which, by surface ID
  // Edges of boundary hex faces that are not on exactly two of them: where the mesh cracks
  // inside a volume (two pieces of a source face with different nodes on their common curve).
  int open_edges = 0;
  // Constraints of the model's interval assignment left unmet (core/interval_assignment.hpp):
  // their curves keep their own counts, and the surfaces on them may not conform.
  int unmet_interval_constraints = 0;
  double seconds = 0;                   // the whole of mesh_model()
  double seconds_surfaces = 0;          // of which meshing the source faces
};

// Throws ModelError when the model is empty or a face cannot be meshed.
MeshResult mesh_model(const Model& model, const MeshOptions& options);

}  // namespace hexpen::core
