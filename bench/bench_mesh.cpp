// Meshing speed: the goal is at least 200k hexes per second. Meshes the demo's decomposition
// (the two-hole block cut between its holes) at two sizes and counts hexes per second, all of
// mesh_model() and the sweep alone (without the Gmsh meshing of the source faces). Then a model
// of many volumes, a plate of 16 holes cut into 8 slabs between them, for what grows with the
// count of volumes (the meshing order, the interval assignment, end meshes carried through).
// Run: build/bench/bench_mesh
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/cad_io.hpp"
#include "core/session.hpp"
#include "core/sweep_mesher.hpp"
#include "core/perforated_plate.hpp"
#include "core/two_hole_block.hpp"

namespace {

using namespace hexpen::core;

// `part` through a STEP file into a session, cut with each of `webcuts`, imprinted and merged,
// as a journal would.
Model cut_and_merged(const Model& part, const std::string& name, const std::vector<std::string>& webcuts) {
  const auto step = std::filesystem::temp_directory_path() / ("hexpen_bench_mesh_" + name + ".step");
  export_step(part, step.string());
  Session s;
  s.execute("import \"" + step.string() + "\"");
  for (const auto& c : webcuts) s.execute(c);
  for (const char* c : {"imprint volume all", "merge volume all"}) s.execute(c);
  return s.model();
}

const Model& decomposed_block() {
  static const Model model = cut_and_merged(make_two_hole_block(), "block", {"webcut volume 1 with plane xplane offset 50"});
  return model;
}

void BM_MeshTwoHoleBlock(benchmark::State& state) {
  MeshOptions o;
  o.size = state.range(0) / 10.0;
  // Built, and Gmsh loaded (about 0.2 s, once a process), before the clock starts.
  mesh_model(decomposed_block(), MeshOptions{});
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
    const Model plate = make_perforated_plate(16);
    const auto box = plate.summary().bbox;
    std::vector<std::string> cuts;
    for (int k = 1; k < 8; ++k)
      cuts.push_back("webcut volume all with plane xplane offset " + std::to_string(box[0] + (box[3] - box[0]) * k / 8));
    return cut_and_merged(plate, "plate", cuts);
  }();
  return model;
}

void BM_MeshSlicedPlate(benchmark::State& state) {
  MeshOptions o;
  o.size = state.range(0) / 10.0;
  mesh_model(sliced_plate(), MeshOptions{});  // built, and Gmsh loaded, before the clock starts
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
