#include "core/sweep_mesher.hpp"

#include <BRep_Builder.hxx>
#include <TopoDS_Compound.hxx>
#include <gtest/gtest.h>
#include <exodusII.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <numeric>

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepAlgoAPI_Common.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepPrimAPI_MakeRevol.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <TopoDS.hxx>
#include <gp_Circ.hxx>
#include <GC_MakeArcOfCircle.hxx>
#include <Geom_Circle.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <BRepGProp.hxx>
#include <GProp_GProps.hxx>
#include <BRepOffsetAPI_ThruSections.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepAdaptor_Curve.hxx>
#include <TopExp_Explorer.hxx>

#include "core/cad_io.hpp"
#include "core/hex_quality.hpp"
#include "core/mesh_export.hpp"
#include "core/mesh_import.hpp"
#include "core/model_impl.hpp"
#include "core/session.hpp"
#include "core/two_hole_block.hpp"
#include "tests/shared_data.hpp"

namespace hexpen::core {
namespace {

namespace fs = std::filesystem;

Model brick_model() {
  Session s;
  s.execute("brick x 40 y 20 z 10");
  return s.model();
}

// Each of `webcuts` run in `s`, then imprint and merge, as a journal would.
void cut_and_merge(Session& s, const std::vector<std::string>& webcuts) {
  for (const auto& c : webcuts) s.execute(c);
  for (const char* c : {"imprint volume all", "merge volume all"}) s.execute(c);
}

// `model` through a STEP file into a session, cut with each of `webcuts`, imprinted and merged.
Model imported_and_cut(const Model& model, const std::vector<std::string>& webcuts) {
  const auto step = fs::temp_directory_path() / ("hexpen_mesh_cut_" + std::to_string(::getpid()) + ".step");
  export_step(model, step.string());
  Session s;
  s.execute("import \"" + step.string() + "\"");
  fs::remove(step);
  cut_and_merge(s, webcuts);
  return s.model();
}

Model imported_and_cut(const Model& model, const std::string& webcut) {
  return imported_and_cut(model, std::vector<std::string>{webcut});
}

// A shared part imported, cut with each of `webcuts`, imprinted and merged.
Model shared_imported_and_cut(const std::string& path, const std::vector<std::string>& webcuts) {
  Session s;
  s.execute("import \"" + path + "\"");
  cut_and_merge(s, webcuts);
  return s.model();
}

// A brick (`brick`: its command's arguments) cut with each of `webcuts`, imprinted and merged.
Model brick_cut(const std::string& brick, const std::vector<std::string>& webcuts) {
  Session s;
  s.execute("brick " + brick);
  cut_and_merge(s, webcuts);
  return s.model();
}

// The ID of a volume of `model` whose centroid's z is beyond `z` (below it when `below`), or 0.
int volume_past(const Model& model, double z, bool below) {
  for (const auto& v : model.volumes())
    if (below ? v.centroid[2] < z : v.centroid[2] > z) return v.id;
  return 0;
}

// The demo's decomposition: the two-hole block cut between its holes, imprinted and merged.
Model decomposed_two_hole_block() {
  return imported_and_cut(make_two_hole_block(), "webcut volume 1 with plane xplane offset 50");
}

// How many hexes use each hex face (its sorted node IDs): 1 on the boundary, 2 inside.
std::map<std::array<int, 4>, int> hex_face_uses(const HexMesh& mesh) {
  std::map<std::array<int, 4>, int> count;
  for (const auto& h : mesh.hexes)
    for (int s = 0; s < 6; ++s) {
      auto q = hex_side_nodes(h, s);
      std::sort(q.begin(), q.end());
      ++count[q];
    }
  return count;
}

// Volumes that meet conformally in a closed mesh: no surface meshed two ways, every boundary
// edge on two boundary faces, no hex face used by three hexes.
void expect_conformal_and_closed(const MeshResult& r) {
  EXPECT_EQ(r.nonconformal_surfaces, 0);
  EXPECT_EQ(r.open_edges, 0);
  for (const auto& [face, uses] : hex_face_uses(r.mesh)) ASSERT_LE(uses, 2);
}

// `model` meshed at `size`: `volumes` volumes, each swept or mapped, meeting conformally in a
// closed mesh.
MeshResult all_swept(const Model& model, double size, std::size_t volumes) {
  MeshOptions o;
  o.size = size;
  auto r = mesh_model(model, o);
  EXPECT_EQ(r.volumes.size(), volumes);
  for (const auto& v : r.volumes) EXPECT_TRUE(v.verdict.sweepable) << v.verdict.reason;
  expect_conformal_and_closed(r);
  return r;
}

fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() / ("hexpen_mesh_" + std::to_string(::getpid()) + "_" + name);
}

// Solids side by side (a compound) written to a STEP file `name`, imported, imprinted and
// merged, as a journal would.
Model imprinted_and_merged(const TopoDS_Shape& solids, const std::string& name) {
  const auto step = temp_file(name);
  export_step(model_from_shape(solids), step.string());
  Session s;
  s.execute("import \"" + step.string() + "\"");
  fs::remove(step);
  for (const std::string& c : {std::string("imprint volume all"), std::string("merge volume all")}) s.execute(c);
  return s.model();
}

TEST(SweepMesher, MapsABrickIntoPerfectCubes) {
  MeshOptions o;
  o.size = 5;
  const auto r = mesh_model(brick_model(), o);
  ASSERT_EQ(r.volumes.size(), 1u);
  EXPECT_EQ(r.volumes[0].verdict.scheme, "map");
  EXPECT_EQ(r.mesh.hexes.size(), 8u * 4 * 2);  // 40/5, 20/5, 10/5 intervals (even)
  EXPECT_EQ(r.mesh.nodes.size(), 9u * 5 * 3);
  EXPECT_DOUBLE_EQ(r.quality.min, 1);
  // Six surfaces, each a side set covering its face: 2 (8x4 + 8x2 + 4x2) sides.
  std::size_t sides = 0;
  for (const auto& s : r.mesh.side_sets) sides += s.sides.size();
  EXPECT_EQ(r.mesh.side_sets.size(), 6u);
  EXPECT_EQ(sides, 2u * (32 + 16 + 8));
}

TEST(SweepMesher, TheUncutTwoHoleBlockCannotBeSweptAndSaysWhichSurfaceBreaksIt) {
  const auto v = sweep_verdict(make_two_hole_block(), 1);
  EXPECT_FALSE(v.sweepable);
  EXPECT_EQ(v.scheme, "none");
  EXPECT_NE(v.reason.find("is not parallel to the sweep"), std::string::npos) << v.reason;
  EXPECT_NE(v.reason.find("surface "), std::string::npos) << v.reason;
}

TEST(SweepMesher, SweepsEachHalfAlongItsHoleIntoOneConformalMesh) {
  MeshOptions o;
  o.size = 4;
  const auto r = mesh_model(decomposed_two_hole_block(), o);
  ASSERT_EQ(r.volumes.size(), 2u);
  for (const auto& v : r.volumes) {
    EXPECT_EQ(v.verdict.scheme, "sweep") << v.verdict.reason;
    EXPECT_GT(v.sj_min, 0.5);
  }
  // One half sweeps along z (its hole), the other along y.
  EXPECT_NEAR(std::abs(r.volumes[0].verdict.direction[2]), 1, 1e-9);
  EXPECT_NEAR(std::abs(r.volumes[1].verdict.direction[1]), 1, 1e-9);
  EXPECT_EQ(r.nonconformal_surfaces, 0);
  // Independently of the mesher's own check: no hex face on the cut plane x = 50 is a boundary
  // face, and every hex face is used once (boundary) or twice (interior).
  const auto count = hex_face_uses(r.mesh);
  int on_cut = 0;
  for (const auto& [q, n] : count) {
    EXPECT_LE(n, 2);
    bool all = true;
    for (int i : q) all &= std::abs(r.mesh.nodes[i][0] - 50) < 1e-9;
    if (all && n == 1) ++on_cut;
  }
  EXPECT_EQ(on_cut, 0);
}

TEST(SweepMesher, ReadsItsOwnMshBackWithTheSameHexesAndQuality) {
  MeshOptions o;
  o.size = 6;
  const auto r = mesh_model(decomposed_two_hole_block(), o);
  const auto path = temp_file("two_hole_back.msh");
  write_mesh(r.mesh, r.scaled_jacobian, path.string());
  const HexMesh back = read_hex_mesh(path.string());
  EXPECT_EQ(back.nodes.size(), r.mesh.nodes.size());
  ASSERT_EQ(back.hexes.size(), r.mesh.hexes.size());
  EXPECT_EQ(back.blocks.size(), r.mesh.blocks.size());
  double worst = 1;
  for (std::size_t h = 0; h < back.hexes.size(); ++h) worst = std::min(worst, hex_scaled_jacobian(back, int(h)));
  EXPECT_NEAR(worst, r.quality.min, 1e-9);
  fs::remove(path);
}

TEST(SweepMesher, ABadMeshFileIsNamedInTheError) {
  const auto path = temp_file("garbage.msh");
  std::ofstream(path) << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 2\n";
  try {
    read_hex_mesh(path.string());
    FAIL() << "a truncated .msh was read";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("garbage.msh"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_hex_mesh("/nonexistent/x.msh"), ModelError);
  EXPECT_THROW(read_hex_mesh(temp_file("mesh.vtu").string()), ModelError);
  fs::remove(path);
  // Gmsh's failed read leaves nothing behind: the next sweep still gets its quads.
  MeshOptions o;
  o.size = 8;
  for (const auto& v : mesh_model(decomposed_two_hole_block(), o).volumes)
    EXPECT_EQ(v.verdict.scheme, "sweep") << v.verdict.reason;
}

TEST(SweepMesher, WritesExodusWithABlockPerVolumeAndASideSetPerSurface) {
  MeshOptions o;
  o.size = 6;
  const auto r = mesh_model(decomposed_two_hole_block(), o);
  const auto path = temp_file("two_hole.exo");
  write_mesh(r.mesh, r.scaled_jacobian, path.string());
  int cpu = sizeof(double), io = 0;
  float version = 0;
  const int exo = ex_open(path.string().c_str(), EX_READ, &cpu, &io, &version);
  ASSERT_GE(exo, 0);
  char title[MAX_LINE_LENGTH + 1];
  int dim = 0, nodes = 0, elements = 0, blocks = 0, node_sets = 0, side_sets = 0;
  ASSERT_GE(ex_get_init(exo, title, &dim, &nodes, &elements, &blocks, &node_sets, &side_sets), 0);
  EXPECT_EQ(dim, 3);
  EXPECT_EQ(nodes, int(r.mesh.nodes.size()));
  EXPECT_EQ(elements, int(r.mesh.hexes.size()));
  EXPECT_EQ(blocks, 2);
  EXPECT_EQ(side_sets, int(r.mesh.side_sets.size()));
  ex_close(exo);
  fs::remove(path);
}

TEST(SweepMesher, WritesVtuAndAbaqusAndRefusesAnUnknownFormat) {
  MeshOptions o;
  o.size = 5;
  const auto r = mesh_model(brick_model(), o);
  for (const char* name : {"brick.vtu", "brick.inp"}) {
    const auto path = temp_file(name);
    write_mesh(r.mesh, r.scaled_jacobian, path.string());
    EXPECT_GT(fs::file_size(path), 1000u) << name;
    fs::remove(path);
  }
  EXPECT_THROW(write_mesh(r.mesh, r.scaled_jacobian, temp_file("brick.stl").string()), ModelError);
  EXPECT_THROW(write_mesh(r.mesh, r.scaled_jacobian, "/proc/hexpen/none.msh"), ModelError);
}

TEST(SweepMesher, SweepsTheSharedPartsThatAreExtrusions) {
  for (const char* part : {"cad/occt/bug3883_xr2-ct-214_nut.stp", "cad/occt/bug3883_xr2-ct-214_plate.stp",
                           "cad/occt/bug3883_xr2-ct-214_rod.stp", "cad/occt/mal_ecrou.brep", "cad/occt/mal_tige.brep"}) {
    const auto path = test::shared_data(part);
    HEXPEN_REQUIRE_SHARED(path);
    const auto r = mesh_model(import_cad(path), {});
    ASSERT_EQ(r.volumes.size(), 1u) << part;
    EXPECT_TRUE(r.volumes[0].verdict.sweepable) << part << ": " << r.volumes[0].verdict.reason;
    // measured min 0.684 to 0.861, mean 0.955 (the rod) to 0.992 (`hexpen mesh PART --out m.vtu`)
    EXPECT_GT(r.quality.min, 0.6) << part;
    EXPECT_GT(r.quality.mean, 0.915) << part;
  }
}

// An L of two 10 mm legs (x 0..10 upright to y = 40, foot to x = 30), 20 high, optionally with
// a hole through the upright along x.
TopoDS_Shape l_prism(bool holed) {
  BRepBuilderAPI_MakePolygon outline;
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{0, 0}, {30, 0}, {30, 10}, {10, 10}, {10, 40}, {0, 40}})
    outline.Add(gp_Pnt(x, y, 0));
  outline.Close();
  TopoDS_Shape l = BRepPrimAPI_MakePrism(BRepBuilderAPI_MakeFace(outline.Wire()).Face(), gp_Vec(0, 0, 20)).Shape();
  if (holed) l = BRepAlgoAPI_Cut(l, BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(-1, 26, 10), gp::DX()), 4, 12).Shape()).Shape();
  return l;
}

// The L cut at x = 10, imprinted and merged.
Model cut_l(bool holed) {
  return imported_and_cut(model_from_shape(l_prism(holed)), "webcut volume 1 with plane xplane offset 10");
}

// Sides per surface on the plane x = 10: (those below y = 10, those above).
std::map<int, std::pair<int, int>> sides_at_x10(const HexMesh& mesh) {
  std::map<int, std::pair<int, int>> at;
  for (const auto& ss : mesh.side_sets)
    for (const auto& side : ss.sides) {
      bool on = true;
      double y = 0;
      for (int node : hex_side_nodes(mesh.hexes[side.hex], side.side))
        on &= std::abs(mesh.nodes[node][0] - 10) < 1e-9, y += mesh.nodes[node][1] / 4;
      if (on) ++(y < 10 ? at[ss.surface_id].first : at[ss.surface_id].second);
    }
  return at;
}

TEST(SweepMesher, SweepsAVolumeWhoseTargetEndIsTwoFacesManyToOne) {
  // The holed upright can only sweep along x, and its far end (x = 10) is two faces, the inner
  // face and the interface with the foot, against one source face at x = 0. The source is
  // meshed in two pieces split along the interface's outline.
  MeshOptions o;
  o.size = 2.5;
  const auto r = mesh_model(cut_l(true), o);
  ASSERT_EQ(r.volumes.size(), 2u);
  for (const auto& v : r.volumes) EXPECT_TRUE(v.verdict.sweepable) << v.verdict.reason;
  const auto& upright = r.volumes[0].verdict.direction[0] != 0 ? r.volumes[0] : r.volumes[1];
  EXPECT_NEAR(std::abs(upright.verdict.direction[0]), 1, 1e-9);
  EXPECT_EQ(r.nonconformal_surfaces, 0);
  for (const auto& [q, n] : hex_face_uses(r.mesh)) ASSERT_LE(n, 2);
  EXPECT_GT(r.quality.min, 0.5);
  // On x = 10: the interface (y < 10, 4 x 8 quads) in one side set from both volumes, the inner
  // face (y > 10) in another, from the upright alone.
  const auto at_x10 = sides_at_x10(r.mesh);
  ASSERT_EQ(at_x10.size(), 2u);
  int interface = 0, inner = 0;
  for (const auto& [surface, count] : at_x10) {
    if (count.first > 0) {
      EXPECT_EQ(count, std::make_pair(2 * 4 * 8, 0));
      ++interface;
    } else {
      ++inner;
    }
  }
  EXPECT_EQ(interface, 1);
  EXPECT_EQ(inner, 1);
}

TEST(SweepMesher, SubmapsAnLShapedSourceIntoPerfectHexes) {
  MeshOptions o;
  o.size = 2.5;
  const auto r = mesh_model(model_from_shape(l_prism(false)), o);
  ASSERT_EQ(r.volumes.size(), 1u);
  EXPECT_TRUE(r.volumes[0].verdict.sweepable);
  EXPECT_NEAR(r.quality.min, 1, 1e-9);
  EXPECT_EQ(r.mesh.hexes.size(), 96u * 8);  // 600 mm^2 in 2.5 mm cells, 8 layers
}

TEST(SweepMesher, StackedVolumesMeshTheirCommonFaceOnce) {
  // A holed plate cut through its thickness: the lower half's target is the upper half's source,
  // an unstructured (Gmsh) mesh that both must share.
  const TopoDS_Shape plate = BRepAlgoAPI_Cut(BRepPrimAPI_MakeBox(40, 30, 10).Shape(),
                                             BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(16, 14, -1), gp::DZ()), 6, 12).Shape())
                                 .Shape();
  MeshOptions o;
  o.size = 2;
  const auto r = mesh_model(imported_and_cut(model_from_shape(plate), "webcut volume 1 with plane zplane offset 5"), o);
  ASSERT_EQ(r.volumes.size(), 2u);
  EXPECT_EQ(r.volumes[0].hexes, r.volumes[1].hexes);
  EXPECT_EQ(r.nonconformal_surfaces, 0);
  // No hex face on the cut z = 5 is left on the boundary.
  for (const auto& [q, n] : hex_face_uses(r.mesh)) {
    bool on_cut = true;
    for (int i : q) on_cut &= std::abs(r.mesh.nodes[i][2] - 5) < 1e-9;
    if (on_cut) {
      ASSERT_EQ(n, 2);
    }
    ASSERT_LE(n, 2);
  }
}

TEST(SweepMesher, APinInAHoleSharesItsCylinderConformally) {
  // A plate with a hole and the pin that fills it, merged: the plate's end face would get a ring
  // round the hole with as many nodes as its outline, the pin's end disc as many as its circle
  // alone; meshing retries without rings, so the shared cylinder matches.
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(30, 30, 10).Shape();
  const TopoDS_Shape pin = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(15, 15, 0), gp::DZ()), 9, 10).Shape();
  TopoDS_Compound both;
  BRep_Builder builder;
  builder.MakeCompound(both);
  builder.Add(both, BRepAlgoAPI_Cut(box, pin).Shape());
  builder.Add(both, pin);
  const Model model = imprinted_and_merged(both, "pin.step");
  ASSERT_EQ(model.volumes().size(), 2u);
  MeshOptions o;
  o.size = 2;
  const auto r = mesh_model(model, o);
  ASSERT_EQ(r.mesh.blocks.size(), 2u);
  EXPECT_EQ(r.nonconformal_surfaces, 0);
  for (const auto& [q, n] : hex_face_uses(r.mesh)) ASSERT_LE(n, 2);
}

TEST(SweepMesher, AnImprintedLinkingFaceGetsTheSidesOfTheLayersOnIt) {
  // Unholed, the upright sweeps along y, past the interface: its linking face x = 10 is two
  // faces along the sweep, and each hex side there goes to the one it lies on.
  MeshOptions o;
  o.size = 2.5;
  const auto r = mesh_model(cut_l(false), o);
  ASSERT_EQ(r.volumes.size(), 2u);
  EXPECT_EQ(r.nonconformal_surfaces, 0);
  EXPECT_DOUBLE_EQ(r.quality.min, 1);
  EXPECT_EQ(r.mesh.hexes.size(), 4u * 16 * 8 + 8u * 4 * 8);
  const auto at_x10 = sides_at_x10(r.mesh);
  ASSERT_EQ(at_x10.size(), 2u);
  std::vector<std::pair<int, int>> counts;
  for (const auto& [surface, count] : at_x10) counts.push_back(count);
  std::sort(counts.begin(), counts.end());
  EXPECT_EQ(counts[0], std::make_pair(0, 12 * 8));     // the inner face, y 10..40
  EXPECT_EQ(counts[1], std::make_pair(2 * 4 * 8, 0));  // the interface, from both sides
}

TEST(SweepMesher, MeshesTheSharedLBracketCutIntoItsLegsAndCorner) {
  // The L-bracket cannot be swept whole; cut at the inner faces of both legs it is a corner
  // block (mapped) and two holed plates swept through their thickness, one along x, one along y.
  const auto path = test::shared_data("cad/occt/bug3883_xr2-ct-214_l-bracket.stp");
  HEXPEN_REQUIRE_SHARED(path);
  Session s;
  s.execute("import \"" + path + "\"");
  EXPECT_FALSE(mesh_model(s.model(), {}).volumes[0].verdict.sweepable);
  for (const char* c : {"webcut volume all with plane xplane offset 10", "webcut volume all with plane yplane offset 10",
                        "imprint volume all", "merge volume all"})
    s.execute(c);
  const auto r = mesh_model(s.model(), {});
  ASSERT_EQ(r.volumes.size(), 3u);
  for (const auto& v : r.volumes) EXPECT_TRUE(v.verdict.sweepable) << v.verdict.reason;
  EXPECT_EQ(r.nonconformal_surfaces, 0);
  // The interfaces are shared: every hex face is used at most twice and no two nodes coincide.
  for (const auto& [q, n] : hex_face_uses(r.mesh)) ASSERT_LE(n, 2);
  auto sorted = r.mesh.nodes;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 1; i < sorted.size(); ++i)
    ASSERT_GT(std::hypot(sorted[i][0] - sorted[i - 1][0], sorted[i][1] - sorted[i - 1][1], sorted[i][2] - sorted[i - 1][2]), 1e-6);
  // measured 2328 hexes, min 0.688, mean 0.964 (`hexpen mesh --journal` with these commands)
  EXPECT_GT(r.quality.mean, 0.96);
  EXPECT_GT(r.quality.min, 0.6);
  // Cut at x = 10 alone, the upright leg keeps the corner and its far end is two faces: swept
  // many-to-one, with the same nodes.
  Session one_cut;
  one_cut.execute("import \"" + path + "\"");
  for (const char* c : {"webcut volume all with plane xplane offset 10", "imprint volume all", "merge volume all"}) one_cut.execute(c);
  const auto m = mesh_model(one_cut.model(), {});
  ASSERT_EQ(m.volumes.size(), 2u);
  for (const auto& v : m.volumes) EXPECT_TRUE(v.verdict.sweepable) << v.verdict.reason;
  EXPECT_EQ(m.nonconformal_surfaces, 0);
  EXPECT_EQ(m.mesh.nodes.size(), r.mesh.nodes.size());
  EXPECT_EQ(m.mesh.hexes.size(), r.mesh.hexes.size());
}

// ../shared's STEP rod: a real CAD file's tolerances (its top circle within 4.5e-5 of the cylinder).
std::string shared_rod() { return test::shared_data("cad/occt/bug3883_xr2-ct-214_rod.stp"); }

TEST(SweepMesher, ARodWhoseEndsDifferWithinTheirEdgesToleranceSweepsEndToEnd) {
  // Cut in eight, a piece's top is 2e-6 of its area off its bottom: no sweep's fault.
  HEXPEN_REQUIRE_SHARED(shared_rod());
  const auto r = all_swept(shared_imported_and_cut(shared_rod(), {"webcut volume all with plane xplane offset 1.5",
                                                                  "webcut volume all with plane yplane offset -2",
                                                                  "webcut volume all with plane zplane offset 100"}),
                           0, 8);
  EXPECT_GT(r.quality.min, 0.7);  // measured 0.807 at the default size, 3900 hexes
}

TEST(SweepMesher, ACircularSegmentIsMeshedWithoutThinQuads) {
  // The rod cut along at y = -1.21: the disk scheme laid strips 0.017 wide across the larger
  // piece's end, their corners square (rated 1), their hexes' edge ratio 0.009; chosen for its
  // mean over the paving's (edge ratio 0.105). A thin mesh now ranks below one that is not.
  HEXPEN_REQUIRE_SHARED(shared_rod());
  const auto r = all_swept(shared_imported_and_cut(shared_rod(), {"webcut volume 1 with plane yplane offset -1.21"}), 1.25, 2);
  const auto ratios = summarise_edge_ratios(r.mesh);
  EXPECT_EQ(ratios.thin, 0u);     // 160 before
  EXPECT_GT(ratios.min, 0.05);    // measured 0.105
  EXPECT_GT(r.quality.min, 0.7);  // measured 0.787
}

TEST(SweepMesher, ADiskWhoseTopIsAnInstanceOfItsBottomMeshesCutInSlabs) {
  // mal_ecrou.brep's top is its bottom face placed again 20 higher: cut in four slabs, the
  // lowest took the mesh laid on the top for its bottom (one face to the mesher), 20 off it.
  const auto path = test::shared_data("cad/occt/mal_ecrou.brep");
  HEXPEN_REQUIRE_SHARED(path);
  all_swept(shared_imported_and_cut(path, {"webcut volume 1 with plane zplane offset 37.03", "webcut volume all with plane zplane offset 43.83",
                                           "webcut volume all with plane zplane offset 39.53"}),
            0, 4);
}

TEST(SweepMesher, NodesWithinTheCadsToleranceOfEachOtherAreOne) {
  // Cut across below the rod's imprecise top, and the lower part along: the cut's vertex on the
  // top circle is 4e-5 off the one below. Swept down from the top, then up from the bottom, the
  // two halves' meshes of their common face met 4e-5 apart, which merged at 1e-7 of the
  // diagonal (2e-5) did not: cracked, nonconformal.
  HEXPEN_REQUIRE_SHARED(shared_rod());
  all_swept(shared_imported_and_cut(shared_rod(), {"webcut volume 1 with plane zplane offset 117.43", "webcut volume 2 with plane yplane offset -1.21"}),
            1.25, 3);
}

TEST(SweepMesher, NodesCarriedOntoACurveLieOnItWithinItsVerticesTolerance) {
  // The rod cut along, then its one half across twice and along: the cut's nodes, carried up the
  // halves' common face to the top, stopped 4.4e-5 short of the top circle's vertex (its
  // tolerance 4.5e-5); taken as not on the curve there, the other half laid its own even nodes
  // on it: 4 nonconformal surfaces, 320 open edges.
  HEXPEN_REQUIRE_SHARED(shared_rod());
  all_swept(shared_imported_and_cut(shared_rod(), {"webcut volume 1 with plane yplane offset 0.92", "webcut volume 1 with plane zplane offset 46.81",
                                                   "webcut volume 3 with plane xplane offset -2.42", "webcut volume all with plane zplane offset 152.1"}),
            1.25, 6);
}

TEST(SweepMesher, NodesMergeWithinTheCadsToleranceButLieOnCurvesOnlyWithinTheLevels) {
  // The shared nut's hole: its top rim is 2e-5 off its bottom one, within its edges'
  // tolerance. Cut so that a cut's vertex below the rim is carried up beside the rim's own,
  // the nodes of a curve 2e-5 long there took other nodes as lying on it, when whatever lay
  // within the merging distance did: three volumes not meshed (8 flat hexes, nodes 0.38 off
  // their faces).
  const auto path = test::shared_data("cad/occt/bug3883_xr2-ct-214_nut.stp");
  HEXPEN_REQUIRE_SHARED(path);
  const auto r = all_swept(shared_imported_and_cut(path, {"webcut volume 1 with plane yplane offset 4.0", "webcut volume 1 with plane zplane offset 1.24",
                                                          "webcut volume 2 with plane yplane offset 4.79", "webcut volume 3 with plane xplane offset 15.8"}),
                           0.375, 6);
  EXPECT_GT(r.quality.min, 0.6);  // measured 0.683
}

TEST(SweepMesher, AVolumeWhoseEndsAreItsNeighboursSidesSweepsAlongThem) {
  // mal_vis's decomposition (data/decompositions) cut three times more: a slab of the head 3.1
  // thick between x = 30 and 33.1, both its x faces sides of z-sweeps beside it, was swept along
  // x; meshed from its own end, it met neither side's layered quads: 2 nonconformal surfaces,
  // 20 open edges. Now it sweeps along z onto the torus under the head, as they do.
  const auto path = test::shared_data("cad/occt/mal_vis.brep");
  HEXPEN_REQUIRE_SHARED(path);
  const auto model = shared_imported_and_cut(
      path, {"webcut volume all with plane zplane offset 0",
             "webcut volume 1 with sheet swept from circle centre 30 30 -20 axis 0 0 1 radius 10 along 0 0 20",
             "webcut volume 1 with plane xplane offset 30", "imprint volume all", "merge volume all",
             "webcut volume 1 with plane yplane offset 40.24", "webcut volume all with plane xplane offset 33.1",
             "webcut volume 9 with plane yplane offset 20.9"});
  all_swept(model, 0, 11);
}

TEST(SweepMesher, AVolumeThatCannotBeSweptIsReportedAndTheOthersAreStillMeshed) {
  const auto path = test::shared_data("cad/occt/CrankArm.brep");
  HEXPEN_REQUIRE_SHARED(path);
  const auto r = mesh_model(import_cad(path), {});
  ASSERT_EQ(r.volumes.size(), 2u);
  EXPECT_TRUE(r.volumes[0].verdict.sweepable);
  EXPECT_FALSE(r.volumes[1].verdict.sweepable);
  EXPECT_NE(r.volumes[1].verdict.reason.find("volume 2 cannot be swept"), std::string::npos) << r.volumes[1].verdict.reason;
  EXPECT_EQ(r.mesh.blocks.size(), 1u);
  EXPECT_GT(r.mesh.hexes.size(), 0u);
  for (const auto& h : r.mesh.hexes)
    for (int n : h) ASSERT_LT(n, int(r.mesh.nodes.size()));
}

TEST(SweepMesher, MeshesTheHexMeFlangeCutFromItsBoss) {
  // HexMe's i01o_m1: a flange with nine holes under a slotted boss. Cut where they meet, each
  // sweeps down its holes; coarsely, Blossom leaves triangles in the flange's Frontal-Delaunay
  // mesh, and Gmsh's Delaunay mesh is recombined instead.
  const auto path = test::shared_data("cad/hexme/i01o_m1.step");
  HEXPEN_REQUIRE_SHARED(path);
  const Model model = shared_imported_and_cut(path, {"webcut volume all with plane zplane offset 20"});
  for (double size : {0.0, 4.0}) {
    MeshOptions o;
    o.size = size;
    const auto r = mesh_model(model, o);
    ASSERT_EQ(r.volumes.size(), 2u);
    for (const auto& v : r.volumes) EXPECT_TRUE(v.verdict.sweepable) << v.verdict.reason;
    EXPECT_EQ(r.mesh.blocks.size(), 2u) << "size " << size;
    expect_conformal_and_closed(r);
    // measured at size 4: 8112 hexes, min 0.687, mean 0.910; at 2.5 (bench/mesh_quality) 0.711, 0.953
    EXPECT_GT(r.quality.min, 0.4);
  }
}

TEST(SweepMesher, MeshesTheHexMeBracketCutAtItsFeetAndItsRib) {
  // HexMe's i06o_m6: a section extruded along y, a rib on its middle, two feet bored along x.
  // Cut off the feet and at the rib's sides, the feet sweep along their bores and the rest in
  // three slabs along y. The rib's side meets the plate at 19.9 degrees, so no hex mesh fitting
  // the part does better than sin(19.9) = 0.340 there.
  const auto path = test::shared_data("cad/hexme/i06o_m6.step");
  HEXPEN_REQUIRE_SHARED(path);
  MeshOptions o;
  o.size = 3;
  const auto r = mesh_model(shared_imported_and_cut(path, {"webcut volume all with plane zplane offset 6",
                                                   "webcut volume all with plane yplane offset 6",
                                                   "webcut volume all with plane yplane offset -6"}),
                            o);
  ASSERT_EQ(r.volumes.size(), 9u);
  for (const auto& v : r.volumes) ASSERT_TRUE(v.verdict.sweepable) << v.verdict.reason;
  expect_conformal_and_closed(r);
  // measured at size 3: 11624 hexes, min 0.340, mean 0.962; at 2 (bench/mesh_quality) 0.340, 0.958
  EXPECT_GT(r.quality.min, 0.25);
  EXPECT_GT(r.quality.mean, 0.94);
  // No ribbons: the face smoothing, by corner sines alone, squeezed rows of quads round the feet's
  // bores to a least edge ratio of 0.0035 (68 hexes under 0.01); with its floor, 0.020.
  EXPECT_GT(summarise_edge_ratios(r.mesh).min, kThinEdgeRatio);
}

TEST(SweepMesher, MeshesTheHexMeStripWithAPocketAGussetAndAHoleThroughThemAt45Degrees) {
  // HexMe's i02o_m2, cut by the journal bench/mesh_quality meshes: eleven volumes swept along y, x
  // and the hole's axis, whose neighbours across the oblique planes sweep other ways, and the
  // bore's part sweeps onto the pocket's floor and the ring round it.
  HEXPEN_REQUIRE_SHARED(test::shared_data("cad/hexme/i02o_m2.step"));
  const auto journal = fs::path(test::source_path("data/decompositions/i02o_m2_strip_pocket_gusset.jou"));
  Session s("", journal.parent_path().string());
  run_journal(s, journal.string());
  MeshOptions o;
  o.size = 0.4;
  const auto r = mesh_model(s.model(), o);
  ASSERT_EQ(r.volumes.size(), 11u);
  int onto_two = 0;
  for (const auto& v : r.volumes) {
    ASSERT_TRUE(v.verdict.sweepable) << v.verdict.reason;
    onto_two += v.verdict.target_surfaces.size() == 2 && std::abs(v.verdict.direction[0]) < 1e-9 &&
                std::abs(v.verdict.direction[1] + v.verdict.direction[2]) < 1e-9;  // along the hole, onto the floor
  }
  EXPECT_EQ(onto_two, 1);
  expect_conformal_and_closed(r);
  // measured at size 0.4: 18256 hexes, min 0.547, mean 0.920 (0.496 before the hexes were
  // smoothed after the sweeps, 0.49992 before the strip's ends' square corners, each split
  // between two quads by the paving, were given to one; the foot not cut at the bore's thin end:
  // 0.377 / 0.914; at size 0.35: 0.020 / 0.842)
  EXPECT_GT(r.quality.min, 0.5);
  EXPECT_GT(r.quality.mean, 0.9);
}

TEST(SweepMesher, TurnsTheQuartersOfTheSharedPumpCoverAboutItsAxis) {
  // Pump_TopCover: a domed shell with a hole at its top and a flange, its fillets stored as
  // B-splines. Cut in four through its axis (x = 81.301, z = 0, along y), each quarter turns
  // about it: its spheres are centred on the axis and its B-spline faces turn on themselves.
  const auto path = test::shared_data("cad/occt/Pump_TopCover.brep");
  HEXPEN_REQUIRE_SHARED(path);
  MeshOptions o;
  o.size = 6;
  const auto r = mesh_model(shared_imported_and_cut(path, {"webcut volume all with plane xplane offset 81.301",
                                                   "webcut volume all with plane zplane offset 0"}),
                            o);
  ASSERT_EQ(r.volumes.size(), 4u);
  for (const auto& v : r.volumes) {
    ASSERT_TRUE(v.verdict.sweepable) << v.verdict.reason;
    EXPECT_NEAR(std::abs(v.verdict.direction[1]), 0, 1e-9);  // turned round y, not swept along it
  }
  expect_conformal_and_closed(r);
  EXPECT_EQ(r.unmet_interval_constraints, 0);
  // measured: 8550 hexes, min 0.844, mean 0.943
  EXPECT_GT(r.quality.min, 0.7);
}

TEST(SweepMesher, MeshesTheSharedBoltCutFromItsHead) {
  // Cut at the head, the head's top is two faces (the shank's end imprinted): many-to-one, and
  // Gmsh's full-size quads of one piece keep triangles, so the split mesh is used alone.
  const auto path = test::shared_data("cad/occt/bug3883_xr2-ct-214_bolt.stp");
  HEXPEN_REQUIRE_SHARED(path);
  const auto r = mesh_model(shared_imported_and_cut(path, {"webcut volume all with plane zplane offset 3"}), {});
  ASSERT_EQ(r.volumes.size(), 2u);
  EXPECT_EQ(r.mesh.blocks.size(), 2u);
  for (const auto& v : r.volumes) EXPECT_TRUE(v.verdict.sweepable) << v.verdict.reason;
  EXPECT_EQ(r.nonconformal_surfaces, 0);
  // The head's top is the shank's end and the ring round it, meshed as two pieces. The ring's
  // scheme spaces the shank's circle as the rim (40 nodes), and the end, meshed on its own with
  // the circle's 26, left the head cracked along it (4 hex faces on each of 8 edges); the end
  // now takes the ring's 40. Measured 7200 hexes, min 0.861, mean 0.988 (with Gmsh's quads on
  // the ring instead: closed, but min 0.156 at a flat corner on the rim).
  EXPECT_EQ(r.open_edges, 0);
  EXPECT_GT(r.quality.min, 0.8);
  EXPECT_GT(r.quality.mean, 0.95);
}

// A hex's volume: its six faces' triangles against its centre (the faces may be non-planar).
double hex_volume(const HexMesh& mesh, const Hex& h) {
  MeshPoint c{0, 0, 0};
  for (int n : h)
    for (int k = 0; k < 3; ++k) c[k] += mesh.nodes[n][k] / 8;
  double v = 0;
  for (int s = 0; s < 6; ++s) {
    const auto q = hex_side_nodes(h, s);
    for (int t : {1, 2}) {
      const auto &a = mesh.nodes[q[0]], &b = mesh.nodes[q[t]], &d = mesh.nodes[q[t + 1]];
      const double u[3] = {a[0] - c[0], a[1] - c[1], a[2] - c[2]}, w[3] = {b[0] - c[0], b[1] - c[1], b[2] - c[2]},
                   x[3] = {d[0] - c[0], d[1] - c[1], d[2] - c[2]};
      v += (u[0] * (w[1] * x[2] - w[2] * x[1]) - u[1] * (w[0] * x[2] - w[2] * x[0]) + u[2] * (w[0] * x[1] - w[1] * x[0])) / 6;
    }
  }
  return v;
}

// The hexes' volumes summed.
double mesh_volume(const HexMesh& mesh) {
  double volume = 0;
  for (const auto& h : mesh.hexes) volume += hex_volume(mesh, h);
  return volume;
}

// The hexes fill `shape` to within `share` of its volume.
void expect_volume_of(const HexMesh& mesh, const TopoDS_Shape& shape, double share) {
  GProp_GProps exact;
  BRepGProp::VolumeProperties(shape, exact);
  EXPECT_NEAR(mesh_volume(mesh), exact.Mass(), share * exact.Mass());
}

// A square frustum about x = y = 20, from half-width `half0` at `z0` to `half1` at `z1`.
TopoDS_Shape square_frustum(double half0 = 20, double z0 = 0, double half1 = 10, double z1 = 20) {
  BRepOffsetAPI_ThruSections loft(true, true);
  for (auto [half, z] : {std::pair{half0, z0}, {half1, z1}}) {
    BRepBuilderAPI_MakePolygon square;
    for (auto [x, y] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) square.Add(gp_Pnt(20 + x * half, 20 + y * half, z));
    square.Close();
    loft.AddWire(square.Wire());
  }
  return loft.Shape();
}

TEST(SweepMesher, SweepsAFrustumTaperedLayerByLayer) {
  MeshOptions o;
  o.size = 4;
  const auto r = mesh_model(model_from_shape(square_frustum()), o);
  ASSERT_EQ(r.volumes.size(), 1u);
  ASSERT_TRUE(r.volumes[0].verdict.sweepable) << r.volumes[0].verdict.reason;
  EXPECT_GT(r.quality.min, 0.5);
  std::printf("frustum: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", r.mesh.hexes.size(), r.quality.min, r.quality.mean);
  // Every layer is the source scaled about the axis: the top's nodes are the bottom's halved.
  std::vector<MeshPoint> bottom, top;
  for (const auto& p : r.mesh.nodes) {
    if (std::abs(p[2]) < 1e-9) bottom.push_back(p);
    if (std::abs(p[2] - 20) < 1e-9) top.push_back(p);
  }
  ASSERT_EQ(bottom.size(), top.size());
  ASSERT_FALSE(bottom.empty());
  for (const auto& p : bottom) {
    const MeshPoint want{20 + (p[0] - 20) / 2, 20 + (p[1] - 20) / 2, 20};
    const double nearest = std::accumulate(top.begin(), top.end(), 1e300, [&](double m, const MeshPoint& q) {
      return std::min(m, std::hypot(q[0] - want[0], q[1] - want[1]));
    });
    EXPECT_LT(nearest, 1e-6) << "bottom node " << p[0] << " " << p[1];
  }
  // The hexes fill the frustum: (h / 3)(A + sqrt(A a) + a).
  const double volume = mesh_volume(r.mesh);
  EXPECT_NEAR(volume, 20.0 / 3 * (1600 + 800 + 400), 1e-6 * 18667);
  EXPECT_EQ(r.nonconformal_surfaces, 0);
}


TEST(SweepMesher, ATaperedSweepStartsFromTheEndANeighbourMeshedFirst) {
  // An hourglass: two frusta meeting at their smaller ends, merged. The lower one, meshed first,
  // places the waist's mesh; the upper one would sweep from its larger end and could not take
  // that mesh at its target, so it sweeps from the waist up.
  TopoDS_Compound both;
  BRep_Builder builder;
  builder.MakeCompound(both);
  builder.Add(both, square_frustum(20, 0, 10, 10));
  builder.Add(both, square_frustum(10, 10, 20, 20));
  MeshOptions o;
  o.size = 2;
  const auto r = mesh_model(imprinted_and_merged(both, "hourglass.step"), o);
  ASSERT_EQ(r.volumes.size(), 2u);
  for (const auto& v : r.volumes) {
    EXPECT_TRUE(v.verdict.sweepable) << v.verdict.reason;
    EXPECT_GT(v.hexes, 0);
  }
  EXPECT_EQ(r.nonconformal_surfaces, 0);
  EXPECT_GT(r.quality.min, 0.5);
  // The second volume's source is the waist, the first one's target.
  EXPECT_EQ(r.volumes[1].verdict.source_surface, r.volumes[0].verdict.target_surface);
  std::printf("hourglass: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", r.mesh.hexes.size(), r.quality.min, r.quality.mean);
}

TEST(SweepMesher, AnExtrudedTrapezoidIsSweptStraightNotTapered) {
  // Its two parallel sides would also sweep tapered; along the extrusion every hex is a prism.
  BRepBuilderAPI_MakePolygon trapezoid;
  for (auto [x, y] : {std::pair{0.0, 0.0}, {10.0, 0.0}, {10.0, 10.0}, {0.0, 6.0}}) trapezoid.Add(gp_Pnt(x, y, 0));
  trapezoid.Close();
  for (double height : {4.0, 20.0}) {
    const TopoDS_Shape prism =
        BRepPrimAPI_MakePrism(BRepBuilderAPI_MakeFace(trapezoid.Wire()).Face(), gp_Vec(0, 0, height)).Shape();
    const auto v = sweep_verdict(model_from_shape(prism), 1);
    ASSERT_TRUE(v.sweepable) << v.reason;
    EXPECT_NEAR(std::abs(v.direction[2]), 1, 1e-9) << "height " << height;
  }
}

// A prism along x on the polygon of (y, z) corners `section`, from x = 0 to 2.
TopoDS_Shape prism_along_x(const std::vector<std::pair<double, double>>& section) {
  BRepBuilderAPI_MakePolygon polygon;
  for (auto [y, z] : section) polygon.Add(gp_Pnt(0, y, z));
  polygon.Close();
  return BRepPrimAPI_MakePrism(BRepBuilderAPI_MakeFace(polygon.Wire()).Face(), gp_Vec(2, 0, 0)).Shape();
}

TEST(SweepMesher, AStripAtA45DegreeCornerMapsWithTheFineNodesItsNeighbourPutOnItsEnd) {
  // i02o_m2's gusset foot in small: a wedge with a bore along (0, 1, 1) sweeps along it onto
  // z = 0 at 45 degrees, its thin side 0.28 long and its thick one 5.9, so its layers crowd on
  // the thin side; the strip
  // beside that side (corners 45, 90, 90 and 135 degrees: no quarter turns to submap) is swept
  // along x with its far end given as many intervals, so its section maps into parallelograms
  // (sin 45 = 0.707) rather than being paved from the crowded nodes to the two at its far end.
  BRep_Builder b;
  TopoDS_Compound solids;
  b.MakeCompound(solids);
  const TopoDS_Shape bore = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(1, 1, -2), gp_Dir(0, 1, 1)), 0.4, 12).Shape();
  b.Add(solids, BRepAlgoAPI_Cut(prism_along_x({{0, 0}, {8, 0}, {8.2, 0.2}, {4.2, 4.2}}), bore).Shape());  // the wedge
  b.Add(solids, prism_along_x({{8, 0}, {12, 0}, {12, 0.2}, {8.2, 0.2}}));  // the strip
  b.Add(solids, prism_along_x({{8.2, 0.2}, {12, 0.2}, {12, 2}, {10, 2}}));  // the rest of the foot
  const auto r = all_swept(imprinted_and_merged(solids, "foot.step"), 0.25, 3);
  // measured: the strip 0.707 / 0.869 (paved: 0.233 / 0.813), the rest of the foot paved
  // (0.707 / 0.946, its grid 0.869)
  for (const auto& v : r.volumes) {
    if (std::abs(v.verdict.direction[0]) < 0.5) continue;  // the wedge, 0.406
    EXPECT_GT(v.sj_min, 0.70) << "volume " << v.verdict.volume_id;
    EXPECT_GT(v.sj_mean, 0.86) << "volume " << v.verdict.volume_id;
  }
}

TEST(SweepMesher, SweepsADraftedRoundBossAlongItsCone) {
  // Radius 10 at z = 0 to 5 at z = 10: the cone's nodes stay on it, layer by layer.
  MeshOptions o;
  o.size = 1.5;
  const auto r = mesh_model(model_from_shape(BRepPrimAPI_MakeCone(10, 5, 10).Shape()), o);
  ASSERT_EQ(r.volumes.size(), 1u);
  ASSERT_TRUE(r.volumes[0].verdict.sweepable) << r.volumes[0].verdict.reason;
  EXPECT_GT(r.quality.min, 0.5);
  std::printf("drafted boss: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", r.mesh.hexes.size(), r.quality.min, r.quality.mean);
  int on_cone = 0;
  for (const auto& p : r.mesh.nodes) {
    const double radius = std::hypot(p[0], p[1]), cone = 10 - p[2] / 2;
    EXPECT_LE(radius, cone + 1e-6);
    on_cone += std::abs(radius - cone) < 1e-6;
  }
  EXPECT_GT(on_cone, 0);
  const double volume = mesh_volume(r.mesh);
  const double exact = M_PI * 10 / 3 * (100 + 50 + 25);
  EXPECT_NEAR(volume, exact, 0.01 * exact);  // the faceted circles lose a little
}

// One solid swept at size 1, its figures printed under `name`.
MeshResult swept_alone(const TopoDS_Shape& shape, const char* name) {
  MeshOptions o;
  o.size = 1;
  MeshResult r = mesh_model(model_from_shape(shape), o);
  EXPECT_EQ(r.volumes.size(), 1u);
  for (const auto& v : r.volumes) EXPECT_TRUE(v.verdict.sweepable) << v.verdict.reason;
  std::printf("%s: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", name, r.mesh.hexes.size(), r.quality.min, r.quality.mean);
  return r;
}

TEST(SweepMesher, SweepsATubeWhoseOuterWallDrawsInWhileItsBoreStands) {
  // A chamfered flange's ring: the outer cone from radius 20 to 16 over 4, the bore at 8 upright.
  // No affine map moves both walls; the inner nodes follow what it misses at each.
  const TopoDS_Shape ring = BRepAlgoAPI_Cut(BRepPrimAPI_MakeCone(20, 16, 4).Shape(),
                                            BRepPrimAPI_MakeCylinder(8, 4).Shape()).Shape();
  const auto r = swept_alone(ring, "drawn-in tube");
  EXPECT_GT(r.quality.min, 0.5);
  for (const auto& p : r.mesh.nodes) {
    const double radius = std::hypot(p[0], p[1]);
    EXPECT_GE(radius, 8 - 1e-6);
    EXPECT_LE(radius, 20 - p[2] + 1e-6);
  }
}

TEST(SweepMesher, SweepsASlabWhoseHoleWidensToTwiceItsRadiusWithoutTanglingIt) {
  // HexMe i02o_m2's countersink: through a slab 6.35 x 6.86 and 1.105 thick, a hole widening at
  // 45 degrees from radius 0.889 to 1.994, which halves the wall beside it. The inner nodes'
  // share of the hole's move tangles the target's quads, until the moves are evened out and
  // the target smoothed.
  const TopoDS_Shape slab = BRepAlgoAPI_Cut(BRepPrimAPI_MakeBox(gp_Pnt(-3.175, -3.43, 0), gp_Pnt(3.175, 3.43, 1.105)).Shape(),
                                            BRepPrimAPI_MakeCone(0.889, 1.994, 1.105).Shape()).Shape();
  MeshOptions o;
  o.size = 0.4;
  const auto r = mesh_model(model_from_shape(slab), o);
  ASSERT_EQ(r.volumes.size(), 1u);
  EXPECT_TRUE(r.volumes[0].verdict.sweepable) << r.volumes[0].verdict.reason;
  std::printf("countersink slab: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", r.mesh.hexes.size(), r.quality.min, r.quality.mean);
  EXPECT_GT(r.quality.min, 0.5);
}

TEST(SweepMesher, SweepsATubeWhoseOuterWallBulgesAlongItsArc) {
  // A ring turned from a section whose outer side is an arc from radius 20 at z = 0 to 16 at
  // z = 4, bulging 0.3 out of its chord: a tapered sweep whose linking face is not ruled. (The
  // planes OpenCASCADE turns out of the section's lines are left-handed: their outward normals
  // are opposite their axes.) The arc meets the top at 33 degrees: no corner there beats 0.54.
  const Handle(Geom_TrimmedCurve) arc = GC_MakeArcOfCircle(gp_Pnt(20, 0, 0), gp_Pnt(18.3, 0, 2.3), gp_Pnt(16, 0, 4)).Value();
  BRepBuilderAPI_MakeWire section;
  section.Add(BRepBuilderAPI_MakeEdge(gp_Pnt(8, 0, 0), gp_Pnt(20, 0, 0)).Edge());
  section.Add(BRepBuilderAPI_MakeEdge(arc).Edge());
  section.Add(BRepBuilderAPI_MakeEdge(gp_Pnt(16, 0, 4), gp_Pnt(8, 0, 4)).Edge());
  section.Add(BRepBuilderAPI_MakeEdge(gp_Pnt(8, 0, 4), gp_Pnt(8, 0, 0)).Edge());
  const TopoDS_Shape ring =
      BRepPrimAPI_MakeRevol(BRepBuilderAPI_MakeFace(section.Wire()).Face(), gp_Ax1(gp::Origin(), gp::DZ())).Shape();
  const auto r = swept_alone(ring, "bulging tube");
  // Each layer's wall nodes were moved onto the arc within their layer (to the nearest point
  // on it instead, those near the top rose towards the next layer: with a bulge of 0.8, 0.32
  // against 0.43 in the layer).
  EXPECT_GT(r.quality.min, 0.5);
  const gp_Circ circle = Handle(Geom_Circle)::DownCast(arc->BasisCurve())->Circ();
  int on_wall = 0;
  for (const auto& p : r.mesh.nodes) {
    const double off = std::hypot(std::hypot(p[0], p[1]) - circle.Location().X(), p[2] - circle.Location().Z()) - circle.Radius();
    EXPECT_LE(off, 1e-6);
    on_wall += std::abs(off) < 1e-6 && p[2] > 0.5 && p[2] < 3.5;
  }
  EXPECT_GT(on_wall, 100);  // the middle layers' wall nodes, not only the ends'
  expect_volume_of(r.mesh, ring, 0.01);
}

TEST(SweepMesher, SweepsARodOntoItsDomedEnd) {
  // A rod of radius 10 from z = 10 down to a spherical end (radius 20, centre z = 15): the end
  // meets the side at z = 15 - sqrt(300) = -2.32, 30 degrees off square, and bottoms out at -5.
  const TopoDS_Shape rod = BRepAlgoAPI_Common(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -10), gp::DZ()), 10, 20).Shape(),
                                              BRepPrimAPI_MakeSphere(gp_Pnt(0, 0, 15), 20).Shape()).Shape();
  const auto r = swept_alone(rod, "domed rod");
  ASSERT_EQ(r.volumes.size(), 1u);
  EXPECT_EQ(r.volumes[0].verdict.scheme, "sweep");
  EXPECT_NEAR(r.volumes[0].verdict.direction[2], -1, 1e-9);  // from the flat end down onto the dome
  EXPECT_GT(r.quality.min, 0.5);
  // Every node of the flat end has its counterpart straight below it on the dome.
  std::vector<MeshPoint> flat, dome;
  for (const auto& p : r.mesh.nodes) {
    if (std::abs(p[2] - 10) < 1e-9) flat.push_back(p);
    if (std::abs(std::hypot(p[0], p[1], p[2] - 15) - 20) < 1e-6) dome.push_back(p);
  }
  ASSERT_FALSE(flat.empty());
  EXPECT_EQ(flat.size(), dome.size());
  for (const auto& p : flat) {
    const MeshPoint below{p[0], p[1], 15 - std::sqrt(400 - p[0] * p[0] - p[1] * p[1])};
    const double nearest = std::accumulate(dome.begin(), dome.end(), 1e300, [&](double m, const MeshPoint& q) {
      return std::min(m, std::hypot(q[0] - below[0], q[1] - below[1], q[2] - below[2]));
    });
    EXPECT_LT(nearest, 1e-6) << "flat-end node " << p[0] << " " << p[1];
  }
  expect_volume_of(r.mesh, rod, 0.01);
  EXPECT_EQ(r.nonconformal_surfaces, 0);
}

// `cut` meshed at `size`, expected to be two volumes both swept along z.
MeshResult two_swept_along_z(const Model& cut, double size) {
  MeshOptions o;
  o.size = size;
  auto r = mesh_model(cut, o);
  EXPECT_EQ(r.volumes.size(), 2u);
  for (const auto& v : r.volumes) {
    EXPECT_TRUE(v.verdict.sweepable) << v.verdict.reason;
    EXPECT_NEAR(std::abs(v.verdict.direction[2]), 1, 1e-9);
  }
  return r;
}

TEST(SweepMesher, BothHalvesOfARodCutAtASlantSweepOntoTheirCommonFaceConformally) {
  // A rod of radius 5 and length 40 cut at 26.6 degrees through its middle: each half sweeps
  // from its square end onto the slanted one, the second taking the first's mesh of it. (The
  // slant alone holds the corners on that face to cos 26.6 = 0.894 of the source's quads.)
  const auto r = two_swept_along_z(imported_and_cut(model_from_shape(BRepPrimAPI_MakeCylinder(5, 40).Shape()),
                                                    "webcut volume all with plane normal 0 1 2 point 0 0 20"),
                                   1);
  std::printf("rod cut at a slant: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", r.mesh.hexes.size(), r.quality.min,
              r.quality.mean);
  EXPECT_EQ(r.nonconformal_surfaces, 0);
  EXPECT_GT(r.quality.min, 0.5);
  // The slanted face is inside: its hex faces are used twice, so only the rod's outside is used once.
  int once = 0;
  for (const auto& [face, uses] : hex_face_uses(r.mesh)) {
    EXPECT_LE(uses, 2);
    if (uses == 1) {
      const auto& a = r.mesh.nodes[face[0]];
      const auto& b = r.mesh.nodes[face[1]];
      const auto& c = r.mesh.nodes[face[2]];
      const bool on_side = std::abs(std::hypot(a[0], a[1]) - 5) < 1e-6 && std::abs(std::hypot(b[0], b[1]) - 5) < 1e-6 &&
                           std::abs(std::hypot(c[0], c[1]) - 5) < 1e-6;
      const bool on_end = (std::abs(a[2]) < 1e-9 && std::abs(b[2]) < 1e-9) || (std::abs(a[2] - 40) < 1e-9 && std::abs(b[2] - 40) < 1e-9);
      EXPECT_TRUE(on_side || on_end) << a[0] << " " << a[1] << " " << a[2];
      ++once;
    }
  }
  EXPECT_GT(once, 0);
}

TEST(SweepMesher, ABlockCutAt45DegreesHasItsSourceSmoothedForTheSlantedEndToo) {
  // A 20 x 20 x 40 block bored off-centre along z, cut at 45 degrees: each part sweeps along
  // the bore onto the slanted face, where its hexes' corners are the dropped quads' times
  // cos 45. The first swept has its source smoothed for the dropped quads as well, because
  // some would give corners under 0.5 there; the second takes the slanted face's mesh. (0.409 /
  // 0.839 smoothed for the source alone, 0.464 / 0.844 so: what is left is the paving's, a
  // block corner split between two quads at 51 and 39 degrees.)
  const TopoDS_Shape block = BRepAlgoAPI_Cut(BRepPrimAPI_MakeBox(20, 20, 40).Shape(),
                                             BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(7, 9, -1), gp::DZ()), 3, 42).Shape())
                                 .Shape();
  const auto r = two_swept_along_z(imported_and_cut(model_from_shape(block), "webcut volume all with plane normal 0 1 1 point 0 0 30"), 1.5);
  std::printf("bored block cut at 45 degrees: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", r.mesh.hexes.size(),
              r.quality.min, r.quality.mean);
  expect_conformal_and_closed(r);
  EXPECT_GT(r.quality.min, 0.45);
  EXPECT_GT(r.quality.mean, 0.84);
}

TEST(SweepMesher, SweepsARodOntoTheBowlHollowedInItsEnd) {
  // The rod's end hollowed by a ball (radius 20, centre z = -25): the bowl rises from -7.68 at
  // the side to -5 on the axis, and a line down from the flat end still meets it once.
  const TopoDS_Shape rod = BRepAlgoAPI_Cut(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -10), gp::DZ()), 10, 20).Shape(),
                                           BRepPrimAPI_MakeSphere(gp_Pnt(0, 0, -25), 20).Shape()).Shape();
  const auto r = swept_alone(rod, "hollowed rod");
  EXPECT_GT(r.quality.min, 0.5);
  EXPECT_EQ(r.nonconformal_surfaces, 0);
}

// A 20 x 20 x 10 block with a blind hole drilled from its top, radius 2 to z = 6, then the
// drill's 118-degree point (a cone to its tip at z = 6 - 2 / tan 59 = 4.80).
// A block `length` x 20 x 10 with a blind hole of radius 2 drilled 4 deep at (10, 10) from its
// top, with a 118-degree drill point.
TopoDS_Shape block_with_blind_hole(double length = 20) {
  const double tip = 6 - 2 / std::tan(59 * M_PI / 180);
  const TopoDS_Shape drill = BRepAlgoAPI_Fuse(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(10, 10, 6), gp::DZ()), 2, 5).Shape(),
                                              BRepPrimAPI_MakeCone(gp_Ax2(gp_Pnt(10, 10, tip), gp::DZ()), 0, 2, 6 - tip).Shape()).Shape();
  return BRepAlgoAPI_Cut(BRepPrimAPI_MakeBox(length, 20, 10).Shape(), drill).Shape();
}

TEST(SweepMesher, ABlockSweepsUpOntoTheDrillPointBelowABlindHole) {
  // Whole, the block sweeps nowhere: the hole's wall would be a step in its top. Cut at the
  // hole's shoulder, the slab above sweeps round the hole, and the block below sweeps up onto
  // a curved end of two faces, the flat ring and the drill's cone: its source is split along
  // the circle between them carried down, so its nodes land on that circle.
  const Model whole = model_from_shape(block_with_blind_hole());
  const auto verdict = sweep_verdict(whole, whole.volume_ids().at(0));
  EXPECT_FALSE(verdict.sweepable);
  EXPECT_NE(verdict.reason.find("surface"), std::string::npos) << verdict.reason;

  const Model cut = imported_and_cut(whole, "webcut volume all with plane zplane offset 6");
  MeshOptions o;
  o.size = 1;
  const auto r = mesh_model(cut, o);
  ASSERT_EQ(r.volumes.size(), 2u);
  for (const auto& v : r.volumes) EXPECT_TRUE(v.verdict.sweepable) << v.verdict.reason;
  const auto& below = r.volumes[0].verdict.target_surfaces.size() == 2 ? r.volumes[0] : r.volumes[1];
  ASSERT_EQ(below.verdict.target_surfaces.size(), 2u);
  EXPECT_NEAR(below.verdict.direction[2], 1, 1e-9);
  std::printf("block under a blind hole: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", r.mesh.hexes.size(), r.quality.min,
              r.quality.mean);
  expect_conformal_and_closed(r);
  EXPECT_GT(r.quality.min, 0.5);
  // Nodes on the drill's point lie on its cone; some lie on the circle where it meets the ring.
  const double tip = 6 - 2 / std::tan(59 * M_PI / 180);
  int on_cone = 0, on_circle = 0;
  for (const auto& p : r.mesh.nodes) {
    const double radius = std::hypot(p[0] - 10, p[1] - 10);
    if (radius > 2 + 1e-9 || p[2] < tip - 1e-9 || p[2] > 6 + 1e-9 || radius < 1e-9) continue;
    if (std::abs(p[2] - (tip + radius * std::tan(31 * M_PI / 180))) < 1e-6) ++on_cone;
    on_circle += std::abs(radius - 2) < 1e-6 && std::abs(p[2] - 6) < 1e-6;
  }
  EXPECT_GT(on_cone, 10);
  EXPECT_GE(on_circle, 8);
  expect_volume_of(r.mesh, block_with_blind_hole(), 0.005);
}

TEST(SweepMesher, ASlabSweptFromTwoFacesTakesTheRingItsNeighbourLaidOnOneOfThem) {
  // A 30 x 20 x 10 block drilled blind, cut at the hole's shoulder and, below it, at x = 20: the
  // slab above sweeps down onto two faces, the ring round the hole and the top of the block
  // beside the drill point. The block under the drill point sweeps up onto the ring and the
  // cone, a curved end of several faces, so it goes first and lays its mesh on the ring; the
  // slab then takes that mesh for the piece of its source over the ring and meshes the other
  // piece to meet it.
  const auto step = temp_file("drilled_block.step");
  export_step(model_from_shape(block_with_blind_hole(30)), step.string());
  Session s;
  s.execute("import \"" + step.string() + "\"");
  fs::remove(step);
  s.execute("webcut volume all with plane zplane offset 6");
  const int lower = volume_past(s.model(), 6, true);
  ASSERT_NE(lower, 0);
  cut_and_merge(s, {"webcut volume " + std::to_string(lower) + " with plane xplane offset 20"});
  MeshOptions o;
  o.size = 1;
  const auto r = mesh_model(s.model(), o);
  ASSERT_EQ(r.volumes.size(), 3u);
  int onto_two = 0, from_two = 0;
  for (const auto& v : r.volumes) {
    ASSERT_TRUE(v.verdict.sweepable) << v.verdict.reason;
    onto_two += v.verdict.target_surfaces.size() == 2;
    from_two += v.verdict.source_surfaces.size() == 2;
  }
  EXPECT_EQ(onto_two + from_two, 2);  // the drill point's block and the slab
  std::printf("slab over a drill point and a block: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", r.mesh.hexes.size(),
              r.quality.min, r.quality.mean);
  expect_conformal_and_closed(r);
  EXPECT_GT(r.quality.min, 0.5);
  expect_volume_of(r.mesh, block_with_blind_hole(30), 0.005);
}

// A 50 x 60 x 40 block bored through along y, radius 10 (the demo's half with its hole).
TopoDS_Shape bored_block() {
  return BRepAlgoAPI_Cut(BRepPrimAPI_MakeBox(50, 60, 40).Shape(),
                         BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(25, -1, 20), gp_Dir(0, 1, 0)), 10, 62).Shape())
      .Shape();
}

TEST(SweepMesher, ASlabSweptFromTwoStackedFacesGoesBeforeTheBlockAtItsOtherEnd) {
  // A 50 x 60 x 40 block bored through along y (the demo's half with its hole), cut across the
  // bore at y = 15.8 and 9.7, and beyond the slab between at z = 8.3, under the bore: the slab
  // sweeps along the bore from the two stacked faces onto the one at y = 9.7, so its mesh there
  // has a row of nodes at z = 8.3. The block before it along y takes that mesh; meshed first,
  // it laid the face without that row and the slab could not take it (not meshed).
  const auto r = all_swept(imported_and_cut(model_from_shape(bored_block()), {"webcut volume 1 with plane yplane offset 15.8",
                                                                       "webcut volume 2 with plane zplane offset 8.3",
                                                                       "webcut volume all with plane yplane offset 9.7"}),
                           4, 4);
  int from_two = 0;
  for (const auto& v : r.volumes) from_two += v.verdict.source_surfaces.size() == 2 || v.verdict.target_surfaces.size() == 2;
  EXPECT_EQ(from_two, 1);
  expect_volume_of(r.mesh, bored_block(), 0.01);
}

TEST(SweepMesher, ASlabBetweenTwoBlocksGoesBeforeTheSecondWhoseOtherPieceIsReady) {
  // The demo's block cut between its holes, across the y hole at y = 30.8 and 35.4, and the slab
  // between at z = 19.3, through the hole: each block beside the slab sweeps along the hole onto
  // the slab's two pieces. The first laid its mesh on both; the lower piece took it, and then
  // the second block, one of its ends ready and three ends to the upper piece's two, went before
  // the upper piece and laid its own mesh on that piece's other end, which the piece could not
  // match to the first's (1 nonconformal surface, 26 open edges).
  all_swept(imported_and_cut(make_two_hole_block(), {"webcut volume 1 with plane xplane offset 50", "webcut volume all with plane yplane offset 30.8",
                                              "webcut volume 4 with plane yplane offset 35.4", "webcut volume 4 with plane zplane offset 19.3"}),
            4, 6);
}

TEST(SweepMesher, ASweepWithTwoPiecesAtEachEndGoesFirstWhenItsNeighboursWaitInACircle) {
  // The demo's block cut between its holes; its y hole's half at y = 25.9 and 44.3, the pieces
  // at z = 14.9 (before), 24.6 (between) and 7.9 (beyond). The piece between sweeps along the
  // hole from two faces split at z = 7.9 onto three split at z = 14.9: it lays both rows across
  // its ends. The box beyond, swept along z, has one of those faces for a side; the block above
  // the box, swept onto the other face, has the box's top for a side. Each waited for the next
  // (the box for the block's layers, the block for the piece's rows, the piece for the box's
  // layers); the block went first, laid its face without the row at z = 14.9, and the piece
  // could not take it (not meshed). A mesh that cannot be taken outweighs one to be matched.
  all_swept(imported_and_cut(make_two_hole_block(),
                             {"webcut volume 1 with plane xplane offset 50", "webcut volume 2 with plane yplane offset 25.9",
                              "webcut volume 3 with plane yplane offset 44.3", "webcut volume 2 with plane zplane offset 14.9",
                              "webcut volume 3 with plane zplane offset 24.6", "webcut volume 4 with plane zplane offset 7.9"}),
            4, 7);
}

TEST(SweepMesher, NodesCarriedOntoACurveAreCarriedOnAgainWhenItsNeighbourSplitsItLater) {
  // The demo's block cut between its holes, at z = 17.7 and 18.2 (a thin slab through the y
  // hole), the slab's piece beside the cut at y = 10.7 and the block above the z hole's slab at
  // y = 52.3. The curve at x = 50, z = 17.7 takes the nodes of y = 10.7 from below it and, later,
  // of y = 52.3 from above; the block under it, swept along z, carries them all to its foot at
  // z = 0, which had taken the first alone and kept them (the block beside it, swept along y,
  // then met a different row there: 1 nonconformal surface, 4 open edges).
  all_swept(imported_and_cut(make_two_hole_block(), {"webcut volume 1 with plane xplane offset 50", "webcut volume all with plane zplane offset 17.7",
                                              "webcut volume all with plane zplane offset 18.2", "webcut volume 4 with plane yplane offset 10.7",
                                              "webcut volume 5 with plane yplane offset 52.3"}),
            4, 9);
}

TEST(SweepMesher, APavedEndTakesTheNodesCarriedOntoItsCurves) {
  // The demo's block cut between its holes, at z = 16.7 (under the y hole's axis), the half with
  // the z hole at x = 38.8 and at z = 15.7 beside that, and all at y = 14.4: the block between
  // the z hole's slab and the x = 50 cut is swept along z and its layers follow the slab's
  // split side, so the curves along z at x = 50 carry those rows; the y hole's half beside them,
  // swept along y, paves its end round the hole, and Gmsh spaced those curves evenly (2
  // nonconformal surfaces, 16 open edges).
  const auto r = all_swept(imported_and_cut(make_two_hole_block(), {"webcut volume 1 with plane xplane offset 50",
                                                             "webcut volume all with plane zplane offset 16.7",
                                                             "webcut volume 1 with plane xplane offset 38.8",
                                                             "webcut volume 1 with plane zplane offset 15.7",
                                                             "webcut volume all with plane yplane offset 14.4"}),
                           4, 12);
  EXPECT_GT(r.quality.min, 0.5);
}

TEST(SweepMesher, AFaceSplitAtOnePlaceAboveAndAnotherBelowTakesBothOnEveryLevel) {
  // The demo's block cut between its holes, the z hole's half at z = 25.5, its top at y = 14.6,
  // the y hole's half at z = 16.1 and its foot at y = 27.5: the face between the z hole's lower
  // block and the y hole's upper one has its edge at z = 25.5 split at y = 14.6 and its edge at
  // z = 16.1 at y = 27.5. Neither edge's nodes could be carried onto the other (each lacks the
  // other's vertex), and the blocks on either side met different rows (3 nonconformal surfaces,
  // 12 open edges); each edge now takes both vertices.
  all_swept(imported_and_cut(make_two_hole_block(), {"webcut volume 1 with plane xplane offset 50",
                                                     "webcut volume 1 with plane zplane offset 25.5",
                                                     "webcut volume 3 with plane yplane offset 14.6",
                                                     "webcut volume 2 with plane zplane offset 16.1",
                                                     "webcut volume 2 with plane yplane offset 27.5"}),
            4, 6);
}

TEST(SweepMesher, ABallWiderThanItsRodCannotBeSweptOntoAndTheVerdictNamesIt) {
  // A ball of radius 12 on the end of a rod of radius 10: above its equator the ball faces up,
  // so a line down from the rod's flat end would meet it twice.
  const TopoDS_Shape knob = BRepAlgoAPI_Fuse(BRepPrimAPI_MakeCylinder(10, 20).Shape(),
                                             BRepPrimAPI_MakeSphere(gp_Pnt(0, 0, 0), 12).Shape()).Shape();
  const Model model = model_from_shape(knob);
  const auto verdict = sweep_verdict(model, model.volume_ids().at(0));
  EXPECT_FALSE(verdict.sweepable);
  EXPECT_NE(verdict.reason.find("surface"), std::string::npos) << verdict.reason;
}

TEST(SweepMesher, ALensWhoseCapMeetsItsFlatFaceIsNotSweptOntoTheCap) {
  // A plano-convex lens (a ball's cap above z = 10): the cap looks up everywhere, but it meets
  // the flat face at its rim, where hexes would have no height.
  const TopoDS_Shape lens = BRepPrimAPI_MakeSphere(gp_Ax2(gp::Origin(), gp::DZ()), 20, std::asin(0.5), M_PI / 2).Shape();
  const Model model = model_from_shape(lens);
  const auto verdict = sweep_verdict(model, model.volume_ids().at(0));
  EXPECT_FALSE(verdict.sweepable);
  EXPECT_NE(verdict.reason.find("surface"), std::string::npos) << verdict.reason;
}

// A section in the plane y = 0 turned a quarter round the z axis: a bend.
Model bend(const TopoDS_Face& section) {
  return model_from_shape(BRepPrimAPI_MakeRevol(section, gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), M_PI / 2).Shape());
}

TEST(SweepMesher, TurnsABentBarRoundItsAxis) {
  // A 10 x 6 rectangle from x = 15 to 25: inner and outer cylinders, top and bottom planes.
  BRepBuilderAPI_MakePolygon rectangle;
  for (auto [x, z] : {std::pair{15.0, 0.0}, {25.0, 0.0}, {25.0, 6.0}, {15.0, 6.0}}) rectangle.Add(gp_Pnt(x, 0, z));
  rectangle.Close();
  MeshOptions o;
  o.size = 1;
  const auto r = mesh_model(bend(BRepBuilderAPI_MakeFace(rectangle.Wire()).Face()), o);
  ASSERT_EQ(r.volumes.size(), 1u);
  ASSERT_TRUE(r.volumes[0].verdict.sweepable) << r.volumes[0].verdict.reason;
  std::printf("bent bar: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", r.mesh.hexes.size(), r.quality.min, r.quality.mean);
  EXPECT_GT(r.quality.min, 0.9);  // the layers' wedge: the inner side is shorter than the outer
  for (const auto& p : r.mesh.nodes) {
    const double radius = std::hypot(p[0], p[1]);
    EXPECT_GE(radius, 15 - 1e-6);
    EXPECT_LE(radius, 25 + 1e-6);
  }
  const double volume = mesh_volume(r.mesh);
  const double exact = 60 * 20 * M_PI / 2;  // the section's area along its centre's path
  EXPECT_NEAR(volume, exact, 0.005 * exact);
  EXPECT_EQ(r.nonconformal_surfaces, 0);
}

// A disc cut round a core and then in half through its axis: each half of the ring turns about
// the axis, the core's halves sweep along it. The ring's layers are as many as the intervals
// round the core (the seam of the core's cylinder splits one of its arcs in two), so their
// common faces match, and the quads on each face are filed under that face.
TEST(SweepMesher, ARingTurnedRoundACoreMatchesTheCoresMeshOnTheirCommonFaces) {
  Session s;
  const auto step = temp_file("disc.step");
  export_step(model_from_shape(BRepPrimAPI_MakeCylinder(20, 10).Shape()), step.string());
  for (const std::string& c : {"import \"" + step.string() + "\"",
                               std::string("webcut volume all with sheet swept from circle centre 0 0 -5 axis 0 0 1 radius 10 along 0 0 20"),
                               std::string("webcut volume all with plane xplane offset 0"), std::string("imprint volume all"),
                               std::string("merge volume all")})
    s.execute(c);
  fs::remove(step);
  MeshOptions o;
  o.size = 2;
  const auto r = mesh_model(s.model(), o);
  ASSERT_EQ(r.volumes.size(), 4u);
  int turned = 0;
  for (const auto& v : r.volumes) {
    ASSERT_TRUE(v.verdict.sweepable) << v.verdict.reason;
    turned += std::abs(v.verdict.direction[2]) < 1e-9;  // across the cut plane: a turn
  }
  EXPECT_EQ(turned, 2);
  std::printf("ring round a core: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", r.mesh.hexes.size(), r.quality.min,
              r.quality.mean);
  EXPECT_EQ(r.nonconformal_surfaces, 0);
  EXPECT_EQ(r.open_edges, 0);
  for (const auto& [face, uses] : hex_face_uses(r.mesh)) ASSERT_LE(uses, 2);
  const double volume = mesh_volume(r.mesh);
  EXPECT_NEAR(volume, M_PI * 400 * 10, 0.01 * M_PI * 400 * 10);
  // The side sets cover the outer wall: each hex side there went to the quarter of the cylinder
  // it lies on, though its centre is off it by the sagitta. (Before, the turned rings' sides on
  // their walls went to none: no side set held them.)
  double outer = 0;
  for (const auto& set : r.mesh.side_sets)
    for (const auto& side : set.sides) {
      const auto q = hex_side_nodes(r.mesh.hexes[side.hex], side.side);
      std::array<gp_Pnt, 4> p;
      bool on_wall = true;
      for (int c = 0; c < 4; ++c) {
        const auto& x = r.mesh.nodes[q[c]];
        p[c] = gp_Pnt(x[0], x[1], x[2]);
        on_wall &= std::abs(std::hypot(x[0], x[1]) - 20) < 1e-6;
      }
      if (on_wall) outer += (gp_Vec(p[0], p[1]).Crossed(gp_Vec(p[0], p[2])).Magnitude() + gp_Vec(p[0], p[2]).Crossed(gp_Vec(p[0], p[3])).Magnitude()) / 2;
    }
  EXPECT_NEAR(outer, 2 * M_PI * 20 * 10, 0.01 * 2 * M_PI * 20 * 10);
}

TEST(SweepMesher, ASlabBetweenTwoOthersTakesBothTheirMeshesThroughItsRib) {
  // A plate with a bore along y, a rib on its middle and a foot under one end, cut at the rib's
  // sides and the foot's top (HexMe's i06o_m6 in small): the middle slab's ends are each two
  // faces, the plate's section (its neighbour's end) and the rib's; the slabs' bottoms are
  // three faces in a row (the feet's tops imprinted). Meshed in the model's order, the middle
  // slab came last and repaved faces both neighbours had meshed.
  TopoDS_Shape part = BRepAlgoAPI_Cut(BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 40, 30, 8).Shape(),
                                      BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(28, -1, 4), gp::DY()), 2, 32).Shape())
                          .Shape();
  part = BRepAlgoAPI_Fuse(part, BRepPrimAPI_MakeBox(gp_Pnt(0, 12, 8), 10, 6, 6).Shape()).Shape();
  part = BRepAlgoAPI_Fuse(part, BRepPrimAPI_MakeBox(gp_Pnt(34, 0, -6), 6, 30, 6).Shape()).Shape();
  const auto step = temp_file("ribbed.step");
  export_step(model_from_shape(part), step.string());
  Session s;
  for (const std::string& c : {"import \"" + step.string() + "\"", std::string("webcut volume all with plane zplane offset 0"),
                               std::string("webcut volume all with plane yplane offset 12"),
                               std::string("webcut volume all with plane yplane offset 18"), std::string("imprint volume all"),
                               std::string("merge volume all")})
    s.execute(c);
  fs::remove(step);
  const auto r = all_swept(s.model(), 1.5, 6);
  const double volume = mesh_volume(r.mesh);
  const double exact = 40 * 30 * 8 - M_PI * 4 * 30 + 10 * 6 * 6 + 6 * 30 * 6;
  EXPECT_NEAR(volume, exact, 0.01 * exact);
}

TEST(SweepMesher, AnLShapedSourceSubmapsOnceItsOppositeSidesAreGivenAsManyIntervals) {
  // An L, 10 by 10 with legs 5 wide, at size 2: by their lengths alone its long sides take 6
  // intervals and each short one 2, so the directions do not balance (6 against 2 + 2) and the
  // face would be paved. The interval assignment gives one short side 4, and the L submaps into
  // square cells.
  BRepBuilderAPI_MakePolygon outline;
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{0, 0}, {10, 0}, {10, 5}, {5, 5}, {5, 10}, {0, 10}})
    outline.Add(gp_Pnt(x, y, 0));
  outline.Close();
  const TopoDS_Shape l = BRepPrimAPI_MakePrism(BRepBuilderAPI_MakeFace(outline.Wire()).Face(), gp_Vec(0, 0, 4)).Shape();
  MeshOptions o;
  o.size = 2;
  const auto r = mesh_model(model_from_shape(l), o);
  ASSERT_EQ(r.volumes.size(), 1u);
  ASSERT_TRUE(r.volumes[0].verdict.sweepable) << r.volumes[0].verdict.reason;
  EXPECT_EQ(r.unmet_interval_constraints, 0);
  EXPECT_GT(r.quality.min, 0.999);
}

// `block` bored through along z at (x, y), radius 2 (its height under 13).
TopoDS_Shape bored(const TopoDS_Shape& block, double x, double y) {
  return BRepAlgoAPI_Cut(block, BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(x, y, -1), gp::DZ()), 2, 14).Shape()).Shape();
}

// Two solids side by side, through a STEP file `name`, imprinted and merged.
Model side_by_side(const TopoDS_Shape& a, const TopoDS_Shape& b, const std::string& name) {
  TopoDS_Compound both;
  BRep_Builder builder;
  builder.MakeCompound(both);
  builder.Add(both, a);
  builder.Add(both, b);
  return imprinted_and_merged(both, name);
}

void expect_two_swept_along_their_bores(const MeshResult& r) {
  ASSERT_EQ(r.volumes.size(), 2u);
  for (const auto& v : r.volumes) {
    ASSERT_TRUE(v.verdict.sweepable) << v.verdict.reason;
    EXPECT_NEAR(std::abs(v.verdict.direction[2]), 1, 1e-9);
  }
}

TEST(SweepMesher, ABlockSweptOntoASlantedTopMeetsItsNeighboursLayersUpTheirCommonSide) {
  // Two bored blocks side by side, each swept along its bore: the first's top slants from 11
  // high down to 10 where it meets the second, 10 high. Onto a slanted end the layers would
  // stay square for the first 8 and then close up on the low side; up the side the blocks
  // share, they must fall where the second block's even layers do.
  BRepBuilderAPI_MakePolygon section(gp_Pnt(0, 0, 0), gp_Pnt(10, 0, 0), gp_Pnt(10, 0, 11), gp_Pnt(0, 0, 10), true);
  const TopoDS_Shape slanted = BRepPrimAPI_MakePrism(BRepBuilderAPI_MakeFace(section.Wire()).Face(), gp_Vec(0, 10, 0)).Shape();
  MeshOptions o;
  o.size = 1;
  const auto r = mesh_model(side_by_side(bored(slanted, 5, 5), bored(BRepPrimAPI_MakeBox(gp_Pnt(-10, 0, 0), 10, 10, 10).Shape(), -5, 5),
                                         "slanted_beside.step"),
                            o);
  expect_two_swept_along_their_bores(r);
  std::printf("slanted block beside a block: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", r.mesh.hexes.size(), r.quality.min,
              r.quality.mean);
  expect_conformal_and_closed(r);
  EXPECT_GT(r.quality.min, 0.5);
}

TEST(SweepMesher, ABarWhoseSideANeighboursCircleCrossesIsRefusedNamingThatSide) {
  // A bar bored along its length (so it sweeps only along it) with a post standing on its top.
  // The post's circle, imprinted on the bar's top, crosses the bar's columns along the sweep,
  // which could not follow it: the bar is refused, naming that side; the post sweeps. (Before,
  // the bar swept, its top's quads straight across the circle and all given to its top, the post
  // meshed its disc its own way, and the conformity check, which compared only surfaces both
  // sides gave quads to, passed it: now a surface between two volumes meshed with quads from one
  // side only is not conformal. In i03o_m3, the leg under the rounded block beside its wing.)
  const TopoDS_Shape bar = BRepAlgoAPI_Cut(BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 30, 10, 10).Shape(),
                                           BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(-1, 5, 5), gp::DX()), 2, 32).Shape())
                               .Shape();
  const TopoDS_Shape post = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(15, 5, 10), gp::DZ()), 3, 10).Shape();
  MeshOptions o;
  o.size = 1.5;
  const auto r = mesh_model(side_by_side(bar, post, "post_on_bar.step"), o);
  ASSERT_EQ(r.volumes.size(), 2u);
  const auto& along_bar = r.volumes[0].verdict;
  EXPECT_FALSE(along_bar.sweepable);
  EXPECT_NE(along_bar.reason.find("has a curve across the sweep"), std::string::npos) << along_bar.reason;
  EXPECT_TRUE(r.volumes[1].verdict.sweepable) << r.volumes[1].verdict.reason;
  EXPECT_GT(r.volumes[1].sj_min, 0.5);
  EXPECT_EQ(r.nonconformal_surfaces, 0);
}

TEST(SweepMesher, AFrustumTapersOntoATopSplitByABlockStandingOnIt) {
  // A square slab narrowing from 40 to 36 wide over its 4 of height, with a block 12 x 12
  // bored along z standing on its top: the top is three faces, the block's foot, the disc in its
  // bore and the ring round it. The slab tapers from its base onto all three; its base is split
  // along their outlines carried down, the nodes there go straight up onto them, and the block
  // then takes its foot's mesh. (Before, a tapered sweep went to one face only: the slab was
  // refused.)
  const auto r = all_swept(side_by_side(square_frustum(20, 0, 18, 4), bored(BRepPrimAPI_MakeBox(gp_Pnt(14, 14, 4), 12, 12, 6).Shape(), 20, 20),
                                        "block_on_frustum.step"),
                           1, 2);
  for (const auto& v : r.volumes) EXPECT_NEAR(std::abs(v.verdict.direction[2]), 1, 1e-9) << v.verdict.volume_id;
  EXPECT_EQ(r.volumes[0].verdict.target_surfaces.size(), 3u);
  EXPECT_GT(r.quality.min, 0.5);
  std::printf("frustum under a block: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", r.mesh.hexes.size(), r.quality.min, r.quality.mean);
}

TEST(SweepMesher, ATallBlockBesideALowOneMeetsItsNodesAlongTheStep) {
  // Two bored blocks side by side, 10 and 4 high, each swept down its bore. The low one's top
  // edge, imprinted across the tall one's side, splits that side's corner edges at 4: the tall
  // block's layers follow them (4 over the top 6, then the low block's 2 over 4), not an even
  // 6 over 10 that misses the low block's nodes.
  MeshOptions o;
  o.size = 1.5;
  const auto r = mesh_model(side_by_side(bored(BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 10, 10, 10).Shape(), 5, 5),
                                         bored(BRepPrimAPI_MakeBox(gp_Pnt(10, 0, 0), 10, 10, 4).Shape(), 15, 5), "step.step"),
                            o);
  expect_two_swept_along_their_bores(r);
  for (const auto& v : r.volumes) EXPECT_NEAR(v.verdict.direction[2], -1, 1e-9);  // down the bores
  expect_conformal_and_closed(r);
}

TEST(SweepMesher, NodesBesideASideSplitAtOtherLevelsTakeThatSidesLayers) {
  // The demo's block cut as bench/random_cuts (block, 7 cuts, seed 15) trial 35 cut it. The
  // middle piece, swept along z round the z hole, has its side x = 10.6 split by its neighbours
  // at z = 5.9 and 34.4, so the side's nodes stand at those heights; its source's ring puts a
  // column of nodes 0.05 to 0.4 from that side. Each inner node took its layers from the sides'
  // corners alone (by the inverse square of its distance to each), those far along the side, so
  // the hexes between the side and that column sheared (0.148). From the outline's nodes (their
  // layers already blended between the corners along it), the column takes the side's.
  const Model cut = imported_and_cut(make_two_hole_block(), {"webcut volume 1 with plane xplane offset 50",
                                                             "webcut volume 2 with plane yplane offset 46.0",
                                                             "webcut volume all with plane xplane offset 10.6",
                                                             "webcut volume 3 with plane zplane offset 5.9",
                                                             "webcut volume 3 with plane xplane offset 78.0",
                                                             "webcut volume 1 with plane zplane offset 34.4",
                                                             "webcut volume all with plane xplane offset 58.9"});
  const auto r = all_swept(cut, 0, 10);
  std::printf("beside a side split at other levels: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", r.mesh.hexes.size(),
              r.quality.min, r.quality.mean);
  EXPECT_GT(r.quality.min, 0.6);
}

TEST(SweepMesher, ALigamentOverAHoleTooThinToHalveIsMeshedHalvedEvenSo) {
  // The demo's block cut as bench/random_cuts (block, 7 cuts, seed 3) trial 5 cut it: the piece
  // from z = 21.1 to 32.2 beside the y hole, swept along y, has a ligament 2.2 thick over the
  // hole and a side 11.1 long in two intervals at size 4, too few to halve. Gmsh's quads at the
  // size shift their one row over the ligament by a node (0.204); halved even so, the row is
  // square to it.
  const Model cut = imported_and_cut(make_two_hole_block(), {"webcut volume 1 with plane xplane offset 50",
                                                             "webcut volume 2 with plane xplane offset 59.2",
                                                             "webcut volume all with plane zplane offset 32.2",
                                                             "webcut volume 1 with plane zplane offset 5.2",
                                                             "webcut volume all with plane zplane offset 21.1"});
  const auto r = all_swept(cut, 4, 10);
  std::printf("ligament over a hole: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", r.mesh.hexes.size(), r.quality.min, r.quality.mean);
  EXPECT_GT(r.quality.min, 0.6);
}

TEST(SweepMesher, ASlabBetweenTwoOthersCutAtDifferentPlacesMeetsBothAlongItsSides) {
  // A 2 x 1 x 3 brick cut into three slabs; the bottom one cut again at x = 0.3, the top one at
  // x = -0.3. The middle slab, swept along x, has its sides split by both cuts: the sides on the
  // bottom place their nodes by the bottom pieces' intervals, the sides on the top by the top
  // pieces', so each node takes its share of the way from the sides (uneven: the interval
  // assignment gives the pieces 14 and 6, not 13 and 7). Before, one side placed the layers and
  // the other face cracked.
  Session s;
  s.execute("brick x 2 y 1 z 3");
  s.execute("webcut volume all with plane zplane offset -0.5");
  s.execute("webcut volume all with plane zplane offset 0.5");
  const int below = volume_past(s.model(), -0.5, true), above = volume_past(s.model(), 0.5, false);
  ASSERT_TRUE(below && above);
  cut_and_merge(s, {"webcut volume " + std::to_string(below) + " with plane xplane offset 0.3",
                    "webcut volume " + std::to_string(above) + " with plane xplane offset -0.3"});
  EXPECT_GT(all_swept(s.model(), 0.1, 5).quality.min, 0.9);
}

TEST(SweepMesher, ASweepAcrossAFaceItsNeighbourMeshedAsItsEndFollowsThatFacesNodes) {
  // A 4 x 3 x 2 brick cut in two at x = -0.06, both halves at z = -0.14, one quarter again at
  // y = -0.37. A half's top sweeps along x onto the face between the halves; the other half's top,
  // whose bottom the cut quarter splits, sweeps along y with that face as its side: its nodes
  // there are where the first's end put them (rows placed by its split side), and the second
  // follows them up that face. Before, it took its layers from its own split side: cracked there
  // (1 nonconformal surface).
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume 1 with plane xplane offset -0.06", "webcut volume all with plane zplane offset -0.14",
                                              "webcut volume 3 with plane yplane offset -0.37"});
  EXPECT_GT(all_swept(cut, 0.25, 5).quality.min, 0.9);
}

TEST(SweepMesher, ASweepAlongAFaceItsNeighbourHasAsASideFollowsThatFacesNodes) {
  // A 4 x 3 x 2 brick cut at y = 0.37, one part again at x = -1.06 and its end block at z = 0.65.
  // The part left whole sweeps along x, its layers placed where the cut at x = -1.06 splits its
  // side; the block beside it beyond that cut sweeps along z, the face between them a side of
  // both: its nodes up that face follow the whole part's mesh of it. Before, they followed its
  // own sides' intervals there: cracked (1 nonconformal surface).
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume 1 with plane yplane offset 0.37", "webcut volume 1 with plane xplane offset -1.06",
                                              "webcut volume 1 with plane zplane offset 0.65"});
  EXPECT_GT(all_swept(cut, 0.25, 4).quality.min, 0.75);
}

TEST(SweepMesher, ARowOfNodesAlongPartOfASideStartsAtTheSource) {
  // A 4 x 3 x 2 brick cut at y = 0.08, one part again at x = 0.66 and its end block at z = -0.2.
  // The part left whole sweeps along x; the end blocks' common edge, imprinted on its side from
  // x = 0.66 on, needs a row of its nodes along it, and that row starts at the source: the
  // source's edge is split where the row meets it, as the many-to-one sweep beside it splits
  // its own. Before, the source's nodes were even along that edge: cracked (3 nonconformal
  // surfaces).
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume 1 with plane yplane offset 0.08", "webcut volume 1 with plane xplane offset 0.66",
                                              "webcut volume 3 with plane zplane offset -0.2"});
  EXPECT_GT(all_swept(cut, 0.25, 4).quality.min, 0.9);
}

TEST(SweepMesher, ABoxBesideASweepThatSplitsItsSideMapsFromThatSide) {
  // A 4 x 3 x 2 brick cut at z = 0.27 and 0.01, the slab between cut upright at 30 degrees to x,
  // the top part at z = 0.44. The part between z = 0.27 and 0.44 sweeps down onto the slab's two
  // pieces, so its top has the slanted line across it; the box above maps from that face, taking
  // it. Before, the box mapped along x (its first face) and laid that face whole as its side:
  // cracked (1 nonconformal surface, 36 open edges). (0.761: the slab's piece beyond the line is
  // four-sided with one side 0.063 long, paved with 2 intervals there; before the linking faces
  // were counted in pieces, that side took 6 by how its edge's parts shared their total, and the
  // piece mapped at 0.846.)
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume 1 with plane zplane offset 0.27", "webcut volume 1 with plane zplane offset 0.01",
                                              "webcut volume 3 with plane normal -0.866025 0.5 0 point 0.95 -0.21 0",
                                              "webcut volume all with plane zplane offset 0.44"});
  EXPECT_GT(all_swept(cut, 0.25, 5).quality.min, 0.75);
}

TEST(SweepMesher, ABlockUnderAFaceASweepSplitsSweepsFromThatFace) {
  // A 4 x 3 x 2 brick cut at z = 0.67, the lower part at x = -1.51, both lower parts at z = -0.74,
  // and two parts above that cut upright at 45 degrees. The part above the block in the corner
  // sweeps down from two faces onto the block's top, so that face has the slanted line across
  // it; the block, which sweeps along x (onto its end split by the slanted cut) as well as down
  // from that top, now sweeps down from it, taking its mesh. Before, it went along x and laid its
  // top whole, and the part above could not take it (not meshed).
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume 1 with plane zplane offset 0.67", "webcut volume 1 with plane xplane offset -1.51",
                                              "webcut volume all with plane zplane offset -0.74",
                                              "webcut volume 3 with plane normal -0.707107 0.707107 0 point -1.48 -0.08 0",
                                              "webcut volume 2 with plane normal -0.707107 0.707107 0 point -0.64 -0.21 0"});
  EXPECT_GT(all_swept(cut, 0.25, 7).quality.min, 0.6);
}

TEST(SweepMesher, ATrapezoidWithEndsFarApartInLengthIsNotBalancedAcrossThem) {
  // A 4 x 3 x 2 brick's corner cut off upright at 45 degrees, the rest cut at x = -0.45: a
  // triangle's prism in the corner (legs 0.43) beside a block whose top is a trapezoid with
  // ends 0.43 and 2.88 long. Balanced across those as a four-sided source, the short end got as
  // many intervals as the long, and the triangle 2, 2 and 4: paved, 0.382. Now every corner's
  // quads are about as square as its angle (sin 45 = 0.707).
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume 1 with plane normal 0.707107 0.707107 0 point -0.22 0.84 0",
                                              "webcut volume 2 with plane normal 1 0 0 point -0.45 -0.78 0"});
  EXPECT_GT(all_swept(cut, 0.25, 3).quality.min, 0.7);
}

TEST(SweepMesher, AVolumeWaitsForItsNeighbourAlongTheSweepWhoseOtherEndAnotherLaysAsItsSide) {
  // A 4 x 3 x 2 brick cut seven times (at z = -0.56 and 0.55, upright at x = -1.57 and -0.62, at
  // y = -0.86 and -0.66, and at 45 degrees): 18 volumes. Between y = -0.86 and -0.66 a slab swept
  // along y onto the face at y = -0.66, which the block beyond, swept along x, lays as its side;
  // the slab's other end is the end of the block before it along y. That block went first (the
  // slab's far end not yet laid), then the block beyond, and the slab had two meshes to match
  // (1 nonconformal surface, 4 open edges). It now waits: the slab's far end will be, or is, laid.
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume 1 with plane zplane offset -0.56", "webcut volume 2 with plane normal 0 1 0 point -0.54 -0.86 0",
                                              "webcut volume all with plane normal 1 0 0 point -1.57 0.72 0",
                                              "webcut volume all with plane normal 0 1 0 point 1.02 -0.66 0", "webcut volume all with plane zplane offset 0.55",
                                              "webcut volume 12 with plane normal -0.707107 0.707107 0 point -0.24 0.89 0",
                                              "webcut volume 13 with plane normal 1 0 0 point -0.62 1.07 0"});
  EXPECT_GT(all_swept(cut, 0.25, 18).quality.min, 0.7);
}

TEST(SweepMesher, ASplitIsPassedOnThroughASlabToTheBlockUnderIt) {
  // A 4 x 3 x 2 brick cut at z = 0.56, 0.78 and (all) 0.5, the top part at 45 degrees. The slab
  // between 0.56 and 0.78 sweeps down from the top's two pieces, a thin slab under it (0.5 to
  // 0.56) copies that split onto its bottom, and the block under that now sweeps down from it.
  // Before, the block mapped along x, laying its top whole: cracked (1 nonconformal surface, 56
  // open edges).
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume 1 with plane zplane offset 0.56", "webcut volume 2 with plane zplane offset 0.78",
                                              "webcut volume all with plane zplane offset 0.5",
                                              "webcut volume 3 with plane normal -0.707107 0.707107 0 point 1.33 1.11 0"});
  EXPECT_GT(all_swept(cut, 0.25, 5).quality.min, 0.7);
}

TEST(SweepMesher, ALinkingFaceSplitAtOnePlaceAboveAndAnotherBelowIsCountedInPieces) {
  // A 4 x 3 x 2 brick cut at z = 0.33 (the top then at x = 0.23), y = -0.4 and z = -0.45 (all),
  // and the front bottom block at 45 degrees. The front middle block sweeps down from the top's
  // two pieces onto the bottom's two: its back face is cut by its columns at x = 0.23 and 0.88
  // at every level. Counted by level sums alone, the block behind it got 14 + 4 along its bottom
  // edge, the front block laid 16 + 4 on its part of it (its top edge's 16 carried down):
  // cracked (3 nonconformal surfaces, 12 open edges, 0.344). Now each piece has one count, and
  // each edge along several has their nodes (0.676, the 45-degree corner's patches).
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume 1 with plane zplane offset 0.33", "webcut volume 2 with plane xplane offset 0.23",
                                              "webcut volume all with plane yplane offset -0.4", "webcut volume all with plane zplane offset -0.45",
                                              "webcut volume 1 with plane normal 0.707107 0.707107 0 point 0.09 0.39 0"});
  EXPECT_GT(all_swept(cut, 0.25, 9).quality.min, 0.6);
}

TEST(SweepMesher, ThinSlabsAtFourLevelsOnThreeSidesOfACutGetLayersThatMeet) {
  // A 4 x 3 x 2 brick's corner cut off at 45 degrees and the rest cut at y = -0.07; the front
  // cut at z = -0.55 and -0.46, the back at -0.51 (then at x = -0.38), the corner at -0.6. Every
  // piece sweeps along z, and the levels, 0.04 to 0.09 apart at size 0.25, split each other's
  // sides: each stretch at least 2 layers, the sides of each volume as many. The interval
  // assignment's moves left 5 constraints out (9 nonconformal surfaces, 20 open edges); its
  // integer program meets them all.
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume 1 with plane normal 0.707107 0.707107 0 point 1.33 -0.51 0",
                                              "webcut volume 1 with plane yplane offset -0.07", "webcut volume 1 with plane zplane offset -0.55",
                                              "webcut volume 1 with plane zplane offset -0.46", "webcut volume 3 with plane zplane offset -0.51",
                                              "webcut volume 2 with plane zplane offset -0.6", "webcut volume 6 with plane xplane offset -0.38"});
  const auto r = all_swept(cut, 0.25, 8);
  EXPECT_EQ(r.unmet_interval_constraints, 0);
  EXPECT_GT(r.quality.min, 0.6);
}

TEST(SweepMesher, ATriangleWithANeighboursVertexOnItsSideIsATriangleNotAFourSidedFace) {
  // A 4 x 3 x 2 brick's corner cut off at 45 degrees and the rest cut at x = -1.6, whose edge
  // meets the corner's slanted face halfway along it: the corner's ends are triangles with a
  // vertex on their long side. Balanced as four-sided faces (the vertex taken for a corner),
  // they paved at 0.382; as triangles they get the triangle scheme.
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume all with plane normal -0.707107 0.707107 0 point -1.55 1.09 0",
                                              "webcut volume 1 with plane normal 1 0 0 point -1.6 0.77 0"});
  EXPECT_GT(all_swept(cut, 0.25, 3).quality.min, 0.7);
}

TEST(SweepMesher, AVolumeMeetsTheNodesANeighbourLaidOnACurveWhateverItsCount) {
  // A wall 20 high on a plate 8 thick (40 x 30), its front bulging in a quarter round (radius
  // 6) at one end. The wall sweeps from its back onto its front and the round, and its layers
  // lay their own count across the round's foot, not the curve's own rule; the plate, swept up
  // onto the wall's foot and the bare top beside it, meshes that top fresh. Without the wall's
  // nodes on the curve handed on, the plate's piece met them with the curve's own count and the
  // plate was refused ("... does not meet the next piece's nodes").
  // (The round about (40, 22), so that it meets the plate's side at an angle: tangent there, it
  // would leave the bare top a cusp.)
  const double radius = std::sqrt(40.0), low = 22 - radius;  // through (34, 20), meeting x = 40 at y = low
  BRepBuilderAPI_MakeWire outline;
  outline.Add(BRepBuilderAPI_MakeEdge(gp_Pnt(0, 20, 0), gp_Pnt(34, 20, 0)).Edge());
  outline.Add(BRepBuilderAPI_MakeEdge(GC_MakeArcOfCircle(gp_Pnt(34, 20, 0), gp_Pnt(40 - radius * std::sqrt(0.5), 22 - radius * std::sqrt(0.5), 0),
                                                         gp_Pnt(40, low, 0)).Value()).Edge());
  outline.Add(BRepBuilderAPI_MakeEdge(gp_Pnt(40, low, 0), gp_Pnt(40, 30, 0)).Edge());
  outline.Add(BRepBuilderAPI_MakeEdge(gp_Pnt(40, 30, 0), gp_Pnt(0, 30, 0)).Edge());
  outline.Add(BRepBuilderAPI_MakeEdge(gp_Pnt(0, 30, 0), gp_Pnt(0, 20, 0)).Edge());
  const TopoDS_Shape wall = BRepAlgoAPI_Cut(BRepPrimAPI_MakePrism(BRepBuilderAPI_MakeFace(outline.Wire()).Face(), gp_Vec(0, 0, 20)).Shape(),
                                            BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(12, 19, 10), gp::DY()), 4, 12).Shape())
                                .Shape();
  const TopoDS_Shape plate = BRepPrimAPI_MakeBox(gp_Pnt(0, 0, -8), gp_Pnt(40, 30, 0)).Shape();
  TopoDS_Compound both;
  BRep_Builder b;
  b.MakeCompound(both);
  b.Add(both, wall);
  b.Add(both, plate);
  const auto r = all_swept(imprinted_and_merged(both, "wall_on_plate.step"), 2.5, 2);
  EXPECT_GT(r.quality.min, 0.5);
}

TEST(SweepMesher, HexesSweptBetweenTwoPlanesAt45DegreesAreSmoothedWithinTheirSurfaces) {
  // A 4 x 3 x 2 brick cut by two parallel planes at 45 degrees, then at z = 0.27 and -0.31: the
  // strip between the planes sweeps along z from a pentagon (corners of 45, 90 and 135 degrees),
  // paved, its worst hexes 0.406 as swept. Smoothed after the sweeps, each node inside a volume
  // anywhere and each on a planar surface within it, the worst is 0.600.
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume 1 with plane normal 0.707107 0.707107 0 point -0.2 0.27 0",
                                              "webcut volume 2 with plane normal 0.707107 0.707107 0 point 1.02 0.38 0",
                                              "webcut volume 1 with plane zplane offset 0.27", "webcut volume 3 with plane zplane offset -0.31"});
  const auto r = all_swept(cut, 0.25, 5);
  EXPECT_GT(r.quality.min, 0.55);
  // Each volume's figures are its hexes' after the smoothing.
  double worst = 1;
  for (const auto& v : r.volumes) worst = std::min(worst, v.sj_min);
  EXPECT_DOUBLE_EQ(worst, r.quality.min);
}

TEST(SweepMesher, ASplitSourceEdgeKeepsTheUnevenNodesCarriedOntoIt) {
  // A 4 x 3 x 2 brick cut upright at 45 degrees, both parts at z = -0.18, one lower part at
  // x = -0.03. The upper part on that side sweeps down onto the two lower parts' tops, its source
  // split where x = -0.03 meets the slanted edge; that edge had 4 + 8 nodes carried onto it
  // from the split edge below (as many as the other side's blocks have), and each part of it now
  // takes those. Before, the parts shared its 12 intervals by length (2 + 10) and the slanted
  // face between the upper parts cracked (3 nonconformal surfaces, 40 open edges).
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume all with plane normal -0.707107 0.707107 0 point 0.69 -0.48 0",
                                              "webcut volume all with plane zplane offset -0.18", "webcut volume 1 with plane xplane offset -0.03"});
  EXPECT_GE(all_swept(cut, 0.25, 5).quality.min, 0.5);
}

TEST(SweepMesher, ASweepAlongASideSplitByASlantedCutTakesTheNodesCarriedOntoIt) {
  // A 4 x 3 x 2 brick cut at y = -0.6 and z = -0.53, the two parts beyond y = -0.6 cut upright
  // at 30 and 150 degrees to x. The upper of them sweeps down onto the lower's two pieces, its
  // source split where the slanted cut meets its edge at y = -0.6, x = 1.526; that edge's
  // carried nodes (16 + 2) go to its parts, and the part at y < -0.6 swept along x meets them.
  // Before, the parts shared the edge's intervals by length (14 + 4): cracked (2 nonconformal
  // surfaces, 7 open edges), and at 0.336.
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume 1 with plane normal 0 1 0 point 1.39 -0.6 0", "webcut volume all with plane zplane offset -0.53",
                                              "webcut volume 2 with plane normal -0.866025 0.5 0 point -1.13 1.07 0",
                                              "webcut volume 4 with plane normal 0.866025 0.5 0 point 1.26 -0.14 0"});
  EXPECT_GE(all_swept(cut, 0.25, 6).quality.min, 0.5 - 1e-9);  // its 30 degree corners: sin 30
}

TEST(SweepMesher, ASweepWhoseTargetsOutlineHasAVertexMoreSplitsItsSourceThere) {
  // A 4 x 3 x 2 brick cut in four at x = 0 and y = -0.78, one quarter again at z = 0.61. The two
  // quarters at x < 0 sweep along x: one onto the cut quarter's two faces (many-to-one, its
  // source split at z = 0.61), the other onto a face whose outline has the cut's vertex on the
  // side the two share. That one's source is split there too, as by a target of several faces.
  // Before, its nodes along that side were even: cracked (3 nonconformal surfaces).
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume 1 with plane xplane offset 0", "webcut volume all with plane yplane offset -0.78",
                                              "webcut volume 2 with plane zplane offset 0.61"});
  EXPECT_GT(all_swept(cut, 0.25, 5).quality.min, 0.9);
}

TEST(SweepMesher, ASweepOntoAFaceItsNeighbourHasAsASideTakesThatFacesMesh) {
  // A 4 x 3 x 2 brick's end slab cut off at x = -1.48, the slab cut at y = -0.96 and one part at
  // z = -0.52. The rest of the brick sweeps along y, the slab's faces against it its sides; the
  // blocks of the slab sweep along x onto those faces and take the quads there. Before, one
  // meshed its source afresh: cracked (1 nonconformal surface).
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume 1 with plane xplane offset -1.48", "webcut volume 1 with plane yplane offset -0.96",
                                              "webcut volume 1 with plane zplane offset -0.52"});
  EXPECT_GT(all_swept(cut, 0.25, 4).quality.min, 0.9);
}

TEST(SweepMesher, AVolumeWaitsWhileItsEndIsASideOfANeighbourStillToCome) {
  // A 4 x 3 x 2 brick cut at x = 0.96, both parts at z = 0.73, one upper part at y = 0.81. A block
  // sweeping along x onto a face that the block beside it will sweep along y across goes after
  // that one: the face then has the rows of nodes that the sweep across it lays, and the sweep
  // onto it takes them. Meshed the other way round, the face's free mesh had no rows to follow:
  // cracked (1 nonconformal surface).
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume 1 with plane xplane offset 0.96", "webcut volume all with plane zplane offset 0.73",
                                              "webcut volume 2 with plane yplane offset 0.81"});
  EXPECT_GT(all_swept(cut, 0.25, 5).quality.min, 0.8);
}

TEST(SweepMesher, ASweepCarriesACutThatReachesOneSideOfItsFaceToTheOtherSide) {
  // A 4 x 3 x 2 brick cut at z = 0.62; the lower part at y = -1.11, its front strip at x = 0.23;
  // the upper part at x = -0.51. The lower block sweeps along x; the upper slab beyond x = -0.51
  // sweeps along y across the lower block's top, from above the strip's two parts: it carries
  // the strip's cut at x = 0.23 from the top's front edge to its back edge, which has no vertex
  // there. The block's layers along that back edge must be the slab's nodes, not even ones, and
  // its nodes on the strip's side must follow the sides at the strip's ends, not the bottom's
  // too. Before, both were even or blended: cracked (3 nonconformal surfaces).
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume 1 with plane zplane offset 0.62", "webcut volume 1 with plane yplane offset -1.11",
                                              "webcut volume 2 with plane xplane offset -0.51", "webcut volume 1 with plane xplane offset 0.23"});
  EXPECT_GT(all_swept(cut, 0.25, 5).quality.min, 0.8);
}

TEST(SweepMesher, AFaceASweepCrossesHasAsManyNodesAtEachLevel) {
  // A 4 x 3 x 2 brick cut at y = -0.64; the front part at x = 0.76, its end block at z = -0.59;
  // the back part at z = -0.68. The back slab sweeps along x; the face between it and the front
  // part is cut at x = 0.76 into its end blocks', whose edges there (0.09 and 1.59 long) must
  // have as many intervals together as the face's edge at x = -2 (1.68 long) has, as the sweep
  // carries that edge's nodes there; and the front part, swept along x onto the end blocks, goes
  // after the upper one that sweeps along z across its end. Before, 6 against 2 + 6, and the
  // front part went first: cracked (2 nonconformal surfaces).
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume 1 with plane yplane offset -0.64", "webcut volume 1 with plane xplane offset 0.76",
                                              "webcut volume 2 with plane zplane offset -0.68", "webcut volume 3 with plane zplane offset -0.59"});
  const auto r = all_swept(cut, 0.25, 5);
  EXPECT_EQ(r.unmet_interval_constraints, 0);
  EXPECT_GT(r.quality.min, 0.9);
}

TEST(SweepMesher, ASlabThinnerThanTheSizeHasItsSplitSidesNodesOnItsOtherSideToo) {
  // A 4 x 3 x 2 brick cut at z = 0 and z = -0.03, the upper part at x = 0.87. The slab between,
  // 0.03 thick, sweeps along x: its top is split at x = 0.87, its bottom (the lower block's top)
  // is not. Its thin sides' bottom edges take their top edges' nodes, and the lower block's
  // layers follow them. Before, the slab's layers went from the split top's to the bottom's
  // even ones within 0.03: 0.225.
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume 1 with plane zplane offset 0", "webcut volume 1 with plane zplane offset -0.03",
                                              "webcut volume 2 with plane xplane offset 0.87"});
  EXPECT_GT(all_swept(cut, 0.25, 4).quality.min, 0.9);
}

TEST(SweepMesher, ASourceFaceTakesTheNodesASweepCarriedOntoItsEdge) {
  // A 4 x 3 x 2 brick cut at z = -0.57, the upper part at z = -0.52 and y = 0.62, the slab
  // between at x = -0.06. The slab's part beyond x = -0.06 sweeps along y, its top split at
  // y = 0.62; its thin ends carry that split onto their bottom edges, the slab's other part and
  // the lower block (both swept along x) carry it on to their sources' edges, and their sources'
  // grids put their nodes there. Before, those grids spaced them evenly: 0.199.
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume 1 with plane zplane offset -0.57", "webcut volume 2 with plane zplane offset -0.52",
                                              "webcut volume 3 with plane yplane offset 0.62", "webcut volume 2 with plane xplane offset -0.06"});
  EXPECT_GT(all_swept(cut, 0.25, 5).quality.min, 0.9);
}

TEST(SweepMesher, AStripThinnerThanTheSizeHasItsSplitSidesNodesOnItsOtherSide) {
  // A 4 x 3 x 2 brick cut at z = 0.76 and z = 0.77, the upper part at y = -0.39. The slab between,
  // 0.01 thick, sweeps along x from a strip whose top is split at y = -0.39 and whose bottom is
  // not: the bottom takes the top's nodes (any face narrower than the size, not only a sweep's
  // side), the lower block's grid below follows, and the strip submaps, its inner row following
  // its sides' nodes rather than spaced evenly along its length. Before, Gmsh paved the strip,
  // its bottom's nodes even: 0.022.
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume 1 with plane zplane offset 0.76", "webcut volume 2 with plane zplane offset 0.77",
                                              "webcut volume 3 with plane yplane offset -0.39"});
  EXPECT_GT(all_swept(cut, 0.25, 4).quality.min, 0.9);
}

TEST(SweepMesher, AStripAt45DegreesSplitOnOneSideMapsInParallelograms) {
  // A 4 x 3 x 2 brick cut along z at x + y = 1.05 and 1.04: a strip 0.007 wide at 45 degrees, its
  // ends square to x and y. The part beyond it is cut at x = 1.2, which splits the strip's side
  // there and not its other side. The strip's sides now take as many intervals and the split
  // side's nodes, and it maps in one band of parallelograms (0.707). Before, its sides had 10
  // and 8 and it was paved: a quad lay along it with two corners inside it, 0.016.
  Session s;
  s.execute("brick x 4 y 3 z 2");
  s.execute("webcut volume all with plane normal 0.707107 0.707107 0 point 0 1.05 0");
  s.execute("webcut volume all with plane normal 0.707107 0.707107 0 point 0.42 0.62 0");
  int beyond = 0;
  for (const auto& v : s.model().volumes())
    if (v.centroid[0] + v.centroid[1] > 1.05) beyond = v.id;
  ASSERT_GT(beyond, 0);
  cut_and_merge(s, {"webcut volume " + std::to_string(beyond) + " with plane xplane offset 1.2"});
  const auto r = all_swept(s.model(), 0.25, 4);
  std::printf("strip at 45 degrees: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", r.mesh.hexes.size(), r.quality.min, r.quality.mean);
  EXPECT_GT(r.quality.min, 0.7);
}

TEST(SweepMesher, AModelMeshesTheSameEveryTime) {
  // Node for node and hex for hex, though each time the model is built afresh and its shapes,
  // and Gmsh's, lie at other addresses (bench/random_cuts, slanted, seed 3 trial 22: its .msh
  // differed from run to run, in node numbers and in the last bits of a vertex's node).
  auto meshed = [] {
    const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume 1 with plane normal 1.000000 0.000000 0 point 1.38 -0.86 0",
                                                "webcut volume 1 with plane normal 0.707107 0.707107 0 point -0.14 -0.45 0",
                                                "webcut volume all with plane normal 0.707107 0.707107 0 point 0.81 0.1 0",
                                                "webcut volume 4 with plane normal 0.000000 1.000000 0 point -0.73 -1.07 0",
                                                "webcut volume all with plane normal 0.707107 0.707107 0 point 0.63 0.04 0",
                                                "webcut volume all with plane zplane offset -0.08",
                                                "webcut volume 4 with plane normal -0.707107 0.707107 0 point 1.11 -0.93 0"});
    return all_swept(cut, 0.25, 17);
  };
  const auto first = meshed();
  std::vector<std::unique_ptr<std::vector<double>>> clutter;  // other allocations alive in between
  for (int j = 0; j < 100; ++j) clutter.push_back(std::make_unique<std::vector<double>>(std::size_t(31 + j)));
  const auto second = meshed();
  EXPECT_EQ(second.mesh.nodes, first.mesh.nodes);
  EXPECT_EQ(second.mesh.hexes, first.mesh.hexes);
}

TEST(SweepMesher, ATipACutLeavesNextToACornerTakesOneQuadAfterAnEdgeSwap) {
  // A 4 x 3 x 2 brick cut along z at y = x - 0.51 (which meets x = 2 at y = 1.49, 0.01 below the
  // corner) and y = x + 1.36; one piece at z = 0.53. The band between the two cuts ends in a
  // 45-degree tip cut off by a side 0.01 long, in two intervals: Gmsh's quads gave the tip a ribbon
  // along y = 1.5 and the quad beside it 0.455; an edge swap there gives the tip to two quads.
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume all with plane normal -0.707107 0.707107 0 point 0.32 -0.19 0",
                                              "webcut volume 1 with plane normal -0.707107 0.707107 0 point -1.43 -0.07 0",
                                              "webcut volume 3 with plane zplane offset 0.53"});
  const auto r = all_swept(cut, 0.25, 4);
  std::printf("tip beside a corner: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", r.mesh.hexes.size(), r.quality.min, r.quality.mean);
  EXPECT_GT(r.quality.min, 0.6);
}

TEST(SweepMesher, ASmallTriangleBetweenTwoCutsTakesTwoSwapsInTurn) {
  // A 4 x 3 x 2 brick cut at z = -0.01, then along z at x + y = -0.27 throughout and, in one
  // piece, at y - x = 2.61, x = -1.21 and x + y = -0.12 (bench/random_cuts, slanted, seed 5 trial
  // 10). The triangle the first two cuts leave under the brick's side y = 1.5, 0.66 across, is
  // meshed in 12 quads, the worst 0.382; single swaps lift it to 0.487 and then none does, a pair
  // (the first lowering it) to 0.60.
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume 1 with plane zplane offset -0.01",
                                              "webcut volume all with plane normal 0.707107 0.707107 0 point 0.31 -0.58 0",
                                              "webcut volume 3 with plane normal -0.707107 0.707107 0 point -1.54 1.07 0",
                                              "webcut volume 3 with plane normal 1.000000 0.000000 0 point -1.21 0.29 0",
                                              "webcut volume 3 with plane normal 0.707107 0.707107 0 point 1.05 -1.17 0"});
  const auto r = all_swept(cut, 0.25, 7);
  std::printf("small triangle: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", r.mesh.hexes.size(), r.quality.min, r.quality.mean);
  EXPECT_GT(r.quality.min, 0.55);
}

TEST(SweepMesher, ASplitSourcesOutlineNodesTakeTheirOwnSidesShares) {
  // A 4 x 3 x 2 brick cut at y = 0.25, x = 0.47 and 0.28 (front and back), z = -0.37 throughout,
  // one back block at z = -0.23 and another at z = -0.42. The lower back block beyond x = 0.28
  // sweeps along x from the two blocks' faces (its source split at z = -0.42): the node where
  // that split meets its front side takes the front side's shares (its layers split at
  // x = 0.47, where the blocks in front meet), walking the outline past the split, not across
  // it to the back side's. Before, it blended the back side's even layers in: cracked (2
  // nonconformal surfaces).
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume 1 with plane yplane offset 0.25", "webcut volume 1 with plane xplane offset 0.47",
                                              "webcut volume 2 with plane xplane offset 0.28", "webcut volume all with plane zplane offset -0.37",
                                              "webcut volume 4 with plane zplane offset -0.23", "webcut volume 6 with plane zplane offset -0.42"});
  EXPECT_GT(all_swept(cut, 0.25, 10).quality.min, 0.6);
}

TEST(SweepMesher, ASweepsSidesAlongItHaveTheirNodesAtTheSamePlaces) {
  // A 4 x 3 x 2 brick cut at z = 0.64; the top at y = 0.19, its front part at x = 0.84; the bottom
  // at x = -0.21 and -1.08, the middle block at y = -1.0. The bottom's block beyond x = -0.21
  // sweeps along y; its top's edge at x = -0.21 is split at y = -1.0 (where the middle block
  // meets it), the opposite edge at x = 2 is not, and takes the split's nodes: the layers do not
  // blend from one to the other across the top, which the top's blocks (swept along x) and the
  // middle block (along z) meet. Before, they did: cracked (5 nonconformal surfaces).
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume 1 with plane zplane offset 0.64", "webcut volume 2 with plane yplane offset 0.19",
                                              "webcut volume 1 with plane xplane offset -0.21", "webcut volume 2 with plane xplane offset 0.84",
                                              "webcut volume 1 with plane xplane offset -1.08", "webcut volume 6 with plane yplane offset -1.0"});
  EXPECT_GT(all_swept(cut, 0.25, 7).quality.min, 0.9);
}

TEST(SweepMesher, ASourcePieceUnderATargetTakesTheTargetEdgesPlacedNodes) {
  // A 4 x 3 x 2 brick cut at y = -1.0, the front part at x = -0.57, the back at z = -0.14, the
  // front's far block at y = -1.15, then all at z = -0.13 (a slab 0.01 thick behind). The front
  // block nearest x = -2 sweeps along x onto two faces; the narrower (0.15 wide, under the
  // size) has its long sides' nodes alike, one side split where the thin slab meets it. The
  // source's piece under that face takes its edge's placed nodes, moved down. Before, the piece's
  // edge had even nodes: 0.333.
  const Model cut = brick_cut("x 4 y 3 z 2", {"webcut volume 1 with plane yplane offset -1.0", "webcut volume 1 with plane xplane offset -0.57",
                                              "webcut volume 2 with plane zplane offset -0.14", "webcut volume 3 with plane yplane offset -1.15",
                                              "webcut volume all with plane zplane offset -0.13"});
  EXPECT_GT(all_swept(cut, 0.25, 9).quality.min, 0.6);
}

// The solid the closed polygon of (x, z) points sweeps turned a whole turn about the z axis.
TopoDS_Shape turned_about_z(const std::vector<std::pair<double, double>>& profile) {
  BRepBuilderAPI_MakePolygon polygon;
  for (const auto& [x, z] : profile) polygon.Add(gp_Pnt(x, 0, z));
  polygon.Close();
  return BRepPrimAPI_MakeRevol(BRepBuilderAPI_MakeFace(polygon.Wire()).Face(), gp::OZ()).Shape();
}

TEST(SweepMesher, TwoHalvesChamferedAlikeShareTheirCutsMeshSplitAlongTheChamfersShadow) {
  // A rod of radius 5 and length 20, its ends chamfered 1 x 1, cut through its middle: each
  // half sweeps from the cut onto its end, the disc and the cone round it, so the cut is split
  // along the circle of radius 4 between them. The half meshed second takes the first's mesh of
  // the cut, parted along that circle, which its own split shares. Before, it could not: "the
  // other ends' outlines cut it in 2 pieces".
  const TopoDS_Shape rod = turned_about_z({{0, 0}, {4, 0}, {5, 1}, {5, 19}, {4, 20}, {0, 20}});
  const auto r = two_swept_along_z(imported_and_cut(model_from_shape(rod), "webcut volume all with plane zplane offset 10"), 1);
  for (const auto& v : r.volumes) EXPECT_EQ(v.verdict.target_surfaces.size(), 2u) << v.verdict.volume_id;
  expect_conformal_and_closed(r);
  EXPECT_GT(r.quality.min, 0.5);
  // The cut's nodes on the chamfer's shadow, once each.
  int on_circle = 0;
  for (const auto& p : r.mesh.nodes) on_circle += std::abs(p[2] - 10) < 1e-9 && std::abs(std::hypot(p[0], p[1]) - 4) < 1e-6;
  EXPECT_GE(on_circle, 16);
}

TEST(SweepMesher, ARingInsideARingOnASplitSourceTakesItsHoleNodesAndRingsItsOwnHole) {
  // A tube of radii 2 and 5, 20 long, its bore's mouths chamfered 0.5 x 0.5, cut through its
  // middle: each half's source is split along the chamfer's shadow, a circle of radius 2.5,
  // into a ring under the flat end and a thin ring under the chamfer. The outer ring's scheme
  // puts as many nodes round its hole as round the tube (rows square to both), and the inner
  // ring takes those and as many again round the bore. (Before, the outer ring was left to
  // Gmsh, its hole bounding another piece: 62 nodes round the tube, 32 on the other circles;
  // mean 0.942, now 0.994.)
  const TopoDS_Shape tube = turned_about_z({{2.5, 0}, {5, 0}, {5, 20}, {2.5, 20}, {2, 19.5}, {2, 0.5}});
  const auto r = two_swept_along_z(imported_and_cut(model_from_shape(tube), "webcut volume all with plane zplane offset 10"), 0.5);
  expect_conformal_and_closed(r);
  std::printf("tube chamfered in its bore, halves: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", r.mesh.hexes.size(),
              r.quality.min, r.quality.mean);
  std::map<int, int> on_circle;  // radius * 10 -> nodes of the cut on that circle
  for (const auto& p : r.mesh.nodes)
    if (std::abs(p[2] - 10) < 1e-9)
      for (int radius : {20, 25, 50}) on_circle[radius] += std::abs(std::hypot(p[0], p[1]) - radius / 10.0) < 1e-6;
  EXPECT_GT(on_circle[50], 0);
  EXPECT_EQ(on_circle[25], on_circle[50]);
  EXPECT_EQ(on_circle[20], on_circle[50]);
  EXPECT_GT(r.quality.mean, 0.95);
}

TEST(SweepMesher, SweepsATubeWhoseWallFlaresAtItsFootAlongTheStackOfItsFaces) {
  // A tube of radii 2 and 4 from z = 10 down to z = 2, where its outer wall flares at 45 degrees
  // to radius 6 at z = 0: the cone stands under the cylinder, the circle between them at z = 2.
  // Tapered from the wider end, each node of the outer wall goes up the cone to that circle,
  // then up the cylinder: a layer lies at z = 2. (Before, it could not be swept: the cone does
  // not reach the top.)
  const TopoDS_Shape tube = turned_about_z({{2, 0}, {6, 0}, {4, 2}, {4, 10}, {2, 10}});
  const auto r = all_swept(model_from_shape(tube), 0.5, 1);
  EXPECT_NEAR(std::abs(r.volumes[0].verdict.direction[2]), 1, 1e-9);
  std::printf("tube flared at its foot: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", r.mesh.hexes.size(), r.quality.min,
              r.quality.mean);
  EXPECT_GT(r.quality.min, 0.5);
  // No node outside the wall; nodes on the cone between the layers, and on the circle.
  int on_cone = 0, on_joint = 0;
  for (const auto& p : r.mesh.nodes) {
    const double radius = std::hypot(p[0], p[1]), wall = p[2] < 2 ? 6 - p[2] : 4;
    EXPECT_LE(radius, wall + 1e-6) << "z " << p[2];
    on_cone += p[2] > 1e-9 && p[2] < 2 - 1e-9 && std::abs(radius - wall) < 1e-6;
    on_joint += std::abs(p[2] - 2) < 1e-9 && std::abs(radius - 4) < 1e-6;
  }
  EXPECT_GE(on_cone, 16);
  EXPECT_GE(on_joint, 16);
  expect_volume_of(r.mesh, tube, 0.01);
}

TEST(SweepMesher, ACoreInATubeMeetsItOnTheJointOfTheTubesStackedBore) {
  // A tube up to z = 10 whose bore widens from radius 2 at its foot to 3 at z = 1.7 (a cone),
  // then stands (a cylinder), with a core of radius 3 in it from z = 1.7 up. The tube sweeps
  // tapered from its foot, its bore's nodes climbing the cone and then the cylinder the core
  // shares. The circle at z = 1.7 (the cone's upper edge, the core's lower one) must have as many
  // intervals as the foot's circle the nodes climb from (before: 1 surface nonconformal, 32 open
  // edges), and the layers up the cylinder as many as the core has up it, the size's count for
  // 8.3 (before, the layers' share of the tube's 20: 17 against the core's 16, cracked).
  const TopoDS_Shape tube = turned_about_z({{2, 0}, {6, 0}, {6, 10}, {3, 10}, {3, 1.7}});
  const TopoDS_Shape core = turned_about_z({{0, 1.7}, {3, 1.7}, {3, 10}, {0, 10}});
  const auto r = all_swept(side_by_side(tube, core, "core_in_tube.step"), 0.5, 2);
  std::printf("core in a tube with a stacked bore: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", r.mesh.hexes.size(), r.quality.min,
              r.quality.mean);
  EXPECT_EQ(r.unmet_interval_constraints, 0);
  // (The worst, 0.28, are the paved foot's quads where the bore's circle, as many intervals as
  // the core's of radius 3, meets the wall's of radius 6.)
  EXPECT_GT(r.quality.min, 0.25);
}

TEST(SweepMesher, AFrustumCutOffBesideItsAxisTapersWithItsNodesUpTheHyperbolasOfTheCut) {
  // A frustum (radius 3 at z = 0 to 1 at z = 2) with the part of it at y < 0.5 cut off: the cut
  // face meets the cone along two hyperbolas, each from a vertex of the base to one of the top.
  // The nodes at those vertices go up the hyperbolas, on the cone and the cut both (before,
  // straight across: refused, 0.018 off the cone); the others on the cone are put onto it in
  // each layer, as on any face not a plane (their arcs, 161 and 120 degrees round, do not
  // meet along its rulings: straight across, 0.010 off it). The worst, 0.30, are where the cut
  // meets the top's circle at 60 degrees, the cone sloping at 45.
  const TopoDS_Shape frustum = BRepPrimAPI_MakeCone(3, 1, 2).Shape();
  const TopoDS_Shape part = BRepAlgoAPI_Common(frustum, BRepPrimAPI_MakeBox(gp_Pnt(-5, 0.5, -1), 10, 10, 4).Shape()).Shape();
  const auto r = all_swept(model_from_shape(part), 0.5, 1);
  EXPECT_NEAR(std::abs(r.volumes[0].verdict.direction[2]), 1, 1e-9);
  EXPECT_GT(r.quality.min, 0.25);
  int on_both = 0;  // nodes on the cut and the cone between the ends
  for (const auto& p : r.mesh.nodes) {
    const double radius = std::hypot(p[0], p[1]), cone = 3 - p[2];
    EXPECT_LE(radius, cone + 1e-6);
    on_both += std::abs(p[1] - 0.5) < 1e-9 && std::abs(radius - cone) < 1e-6 && p[2] > 1e-6 && p[2] < 2 - 1e-6;
  }
  EXPECT_GE(on_both, 2);
  std::printf("frustum cut beside its axis: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", r.mesh.hexes.size(), r.quality.min,
              r.quality.mean);
}

TEST(SweepMesher, ABossFilletedToItsFlangeAndCutHalfwayUpTheFilletMeshesBothParts) {
  // A boss (radii 2 and 4, up to z = 10) on a flange (radius 8, 2 thick), bored through, the
  // boss's foot filleted with radius 1, cut where the fillet is at 45 degrees (z = 2.293): the
  // flange sweeps up onto its top and the fillet's lower half, the boss down from its top along
  // its cylinder and then the fillet's upper half, a stack. (Cut where the fillet meets the
  // flange, the fillet's foot would be a wedge of no angle; where it meets the boss, the flange's
  // end would turn square to the sweep. Before, the boss could not be swept: "surface 9 is not
  // parallel to the sweep", the fillet.)
  TopoDS_Shape part = turned_about_z({{2, 0}, {8, 0}, {8, 2}, {4, 2}, {4, 10}, {2, 10}});
  BRepFilletAPI_MakeFillet fillet(part);
  for (TopExp_Explorer ex(part, TopAbs_EDGE); ex.More(); ex.Next()) {
    const BRepAdaptor_Curve c(TopoDS::Edge(ex.Current()));
    if (c.GetType() == GeomAbs_Circle && std::abs(c.Circle().Radius() - 4) < 1e-9 && std::abs(c.Circle().Location().Z() - 2) < 1e-9)
      fillet.Add(1, TopoDS::Edge(ex.Current()));
  }
  part = fillet.Shape();
  const auto r = two_swept_along_z(imported_and_cut(model_from_shape(part), "webcut volume all with plane zplane offset 2.2929"), 0.4);
  expect_conformal_and_closed(r);
  std::printf("boss filleted to its flange, cut up the fillet: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", r.mesh.hexes.size(),
              r.quality.min, r.quality.mean);
  // The boss's worst 0.694, at its foot, where the fillet leaves the cut at 45 degrees; the
  // flange's 0.450, under the fillet's lower half, where the layers bend to the end's slope.
  for (const auto& v : r.volumes) EXPECT_GT(v.sj_min, v.verdict.target_surfaces.size() == 1 ? 0.65 : 0.4) << v.verdict.volume_id;
  expect_volume_of(r.mesh, part, 0.01);
}

TEST(SweepMesher, MeshesTheSharedElbowWholeCutAtItsBendItsFilletsAndItsChamfers) {
  // HexMe's i09o_m9, a pipe elbow between two flanges (data/decompositions/i09o_m9_elbow_and_
  // flanges.jou): cut at the bend's ends, halfway down each boss's fillet (radius 4, where it
  // slopes at 45 degrees) and at the top of each bore's chamfer. The bend turns about its axis;
  // each boss sweeps from the bend along its cylinder, then its fillet's upper half, a stack;
  // each flange from the chamfer's top onto its face, the fillet's lower half and its
  // countersinks' cones, a curved end; each slab under it, tapered, widens its bore by the
  // chamfer. That slab takes the flange's mesh of the cut, whose slivers at the eight corners
  // where the fillet's foot crosses the side walls (at 11.4 degrees, the worst hexes, 0.22)
  // smoothing would straighten at the slab's far face alone, twisting the hexes between: the
  // target is smoothed only where the hexes get no worse (before: at size 3.5, both slabs
  // refused for inverted hexes).
  const auto path = test::shared_data("cad/hexme/i09o_m9.step");
  HEXPEN_REQUIRE_SHARED(path);
  const Model cut = shared_imported_and_cut(path, {"webcut volume all with plane zplane offset 40", "webcut volume all with plane yplane offset -65",
                                           "webcut volume all with plane zplane offset 9.1716",
                                           "webcut volume all with plane yplane offset -95.8284",
                                           "webcut volume all with plane zplane offset 2.5",
                                           "webcut volume all with plane yplane offset -102.5"});
  for (const double size : {3.5, 1.5}) {
    MeshOptions o;
    o.size = size;
    const auto r = mesh_model(cut, o);
    ASSERT_EQ(r.volumes.size(), 7u);
    for (const auto& v : r.volumes) EXPECT_TRUE(v.verdict.sweepable) << "size " << size << ": " << v.verdict.reason;
    EXPECT_EQ(r.nonconformal_surfaces, 0);
    EXPECT_EQ(r.open_edges, 0);
    std::printf("elbow at size %.1f: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", size, r.mesh.hexes.size(), r.quality.min, r.quality.mean);
    if (size > 2) continue;
    for (const auto& v : r.volumes) EXPECT_GT(v.sj_min, 0.2) << v.verdict.volume_id;
    EXPECT_GT(r.quality.mean, 0.95);
  }
}

TEST(SweepMesher, MeshesTheSharedPumpNutsHalvesOntoTheirChamfersAndTheFilletsInTheirBore) {
  // The pump nut (OCCT Pump_Nut) cut through the middle of its thickness: each half sweeps from
  // the cut onto its end, the flat ring, the six cones at its corners and the fillet round the
  // bore's mouth (radius 1 on a bore of 15). The second half takes the first's mesh of the cut,
  // parted along the chamfer's shadow. The line down the bore's edge only touches the fillet:
  // it ends where the fillet starts, 1 from the end. (It missed it, and went on to the end's
  // plane, to the sharp corner the fillet rounds, sqrt 2 - 1 = 0.414 off it: both halves were
  // refused for their nodes off the fillet.)
  const auto path = test::shared_data("cad/occt/Pump_Nut.brep");
  HEXPEN_REQUIRE_SHARED(path);
  const auto r = all_swept(shared_imported_and_cut(path, {"webcut volume all with plane yplane offset 270.523"}), 2, 2);
  std::printf("pump nut halves: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", r.mesh.hexes.size(), r.quality.min, r.quality.mean);
  // Nodes on the bore (radius 15 about x = 81.301, z = 0) stop 1 short of either end.
  int at_fillets = 0;
  for (const auto& p : r.mesh.nodes) {
    if (std::abs(std::hypot(p[0] - 81.301, p[2]) - 15) > 1e-3) continue;
    EXPECT_GT(p[1], 263.023 + 1 - 1e-3);
    EXPECT_LT(p[1], 278.023 - 1 + 1e-3);
    at_fillets += std::abs(p[1] - 264.023) < 1e-3 || std::abs(p[1] - 277.023) < 1e-3;
  }
  EXPECT_GE(at_fillets, 2 * 40);
}

TEST(SweepMesher, TurnsABentPipeAlongItsTori) {
  // A ring of radii 3 and 5 about (20, 0, 0): the pipe's walls are two tori.
  const gp_Ax2 plane(gp_Pnt(20, 0, 0), gp_Dir(0, 1, 0));
  BRepBuilderAPI_MakeFace ring(BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(gp_Circ(plane, 5)).Edge()).Wire());
  ring.Add(TopoDS::Wire(BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(gp_Circ(plane, 3)).Edge()).Wire().Reversed()));
  MeshOptions o;
  o.size = 0.8;
  const auto r = mesh_model(bend(ring.Face()), o);
  ASSERT_EQ(r.volumes.size(), 1u);
  ASSERT_TRUE(r.volumes[0].verdict.sweepable) << r.volumes[0].verdict.reason;
  std::printf("bent pipe: %zu hexes, scaled Jacobian min %.3f mean %.3f\n", r.mesh.hexes.size(), r.quality.min, r.quality.mean);
  EXPECT_GT(r.quality.min, 0.5);
  // Every node lies in the wall: between the radii from the tube's centre circle.
  for (const auto& p : r.mesh.nodes) {
    const double from_centre = std::hypot(std::hypot(p[0], p[1]) - 20, p[2]);
    EXPECT_GE(from_centre, 3 - 1e-6);
    EXPECT_LE(from_centre, 5 + 1e-6);
  }
  const double volume = mesh_volume(r.mesh);
  const double exact = M_PI * (25 - 9) * 20 * M_PI / 2;
  EXPECT_NEAR(volume, exact, 0.01 * exact);  // the faceted circles lose a little
}

}  // namespace
}  // namespace hexpen::core
