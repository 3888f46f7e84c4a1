// Meshing speed: the goal is at least 200k hexes per second. Meshes the demo's decomposition
// (the two-hole block cut between its holes) at two sizes and counts hexes per second, all of
// mesh_model() and the sweep alone (without the Gmsh meshing of the source faces). Then a model
// of many volumes, a plate of 16 holes cut into 8 slabs between them, for what grows with the
// count of volumes (the meshing order, the interval assignment, end meshes carried through).
// Run: build/bench/bench_mesh
#include <benchmark/benchmark.h>

#include <filesystem>

#include "core/cad_io.hpp"
#include "core/session.hpp"
#include "core/sweep_mesher.hpp"
#include "core/perforated_plate.hpp"
#include "core/two_hole_block.hpp"

namespace {

using namespace hexpen::core;

const Model& decomposed_block() {
  static const Model model = [] {
    const auto step = std::filesystem::temp_directory_path() / "hexpen_bench_mesh_block.step";
    export_step(make_two_hole_block(), step.string());
    Session s;
    s.execute("import \"" + step.string() + "\"");
    s.execute("webcut volume 1 with plane xplane offset 50");
    s.execute("imprint volume all");
    s.execute("merge volume all");
    return s.model();
  }();
  return model;
}

void BM_MeshTwoHoleBlock(benchmark::State& state) {
  MeshOptions o;
  o.size = state.range(0) / 10.0;
  double hexes = 0, seconds = 0, sweep_seconds = 0;
  for (auto _ : state) {
    const auto r = mesh_model(decomposed_block(), o);
    hexes += r.mesh.hexes.size();
    seconds += r.seconds;
    sweep_seconds += r.seconds - r.seconds_surfaces;
  }
  state.counters["hexes"] = hexes / state.iterations();
  state.counters["hexes_per_s"] = hexes / seconds;
  state.counters["sweep_hexes_per_s"] = hexes / sweep_seconds;
}
BENCHMARK(BM_MeshTwoHoleBlock)->Arg(47)->Arg(12)->Unit(benchmark::kMillisecond);

const Model& sliced_plate() {
  static const Model model = [] {
    const auto step = std::filesystem::temp_directory_path() / "hexpen_bench_mesh_plate.step";
    export_step(make_perforated_plate(16), step.string());
    Session s;
    s.execute("import \"" + step.string() + "\"");
    const auto box = s.model().summary().bbox;
    for (int k = 1; k < 8; ++k)
      s.execute("webcut volume all with plane xplane offset " + std::to_string(box[0] + (box[3] - box[0]) * k / 8));
    s.execute("imprint volume all");
    s.execute("merge volume all");
    return s.model();
  }();
  return model;
}

void BM_MeshSlicedPlate(benchmark::State& state) {
  MeshOptions o;
  o.size = state.range(0) / 10.0;
  sliced_plate();  // built before the clock starts
  double hexes = 0, seconds = 0, surface_seconds = 0;
  int volumes = 0, unmet = 0, nonconformal = 0;
  for (auto _ : state) {
    const auto r = mesh_model(sliced_plate(), o);
    hexes += r.mesh.hexes.size();
    seconds += r.seconds;
    surface_seconds += r.seconds_surfaces;
    volumes = int(r.volumes.size()), unmet = r.unmet_interval_constraints, nonconformal = r.nonconformal_surfaces;
  }
  state.counters["volumes"] = volumes;
  state.counters["hexes"] = hexes / state.iterations();
  state.counters["hexes_per_s"] = hexes / seconds;
  state.counters["surface_share"] = surface_seconds / seconds;
  state.counters["unmet_constraints"] = unmet;
  state.counters["nonconformal"] = nonconformal;
}
BENCHMARK(BM_MeshSlicedPlate)->Arg(40)->Arg(20)->Unit(benchmark::kMillisecond);

}  // namespace
