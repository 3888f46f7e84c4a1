// webcut + imprint + merge against the raw OpenCASCADE booleans they are built on, on the real
// parts of ../shared/data/cad. Target (issue 6): hexpen's commands take at most 1.5x the raw
// boolean time. Run: build/bench/bench_core  (the ratio is raw / hexpen per part, read off the
// two rows of a part).
// And the medial object with its grouping and cut suggestions, from reading the file on, as
// `hexpen analyze` does. Target (issue 7): at most 2 s for a 100-face part (i07o_m7: 112 faces).
// One run per part: the first part run in the process pays for touching fresh memory (page
// faults, a fifth of a cold run's time), the later ones reuse what the earlier ones freed; run
// `--benchmark_filter=Analyze.*/2/` for i07o_m7 cold, as `hexpen analyze` runs it.
#include <benchmark/benchmark.h>

#include <BRepAlgoAPI_BuilderAlgo.hxx>
#include <BRepAlgoAPI_Splitter.hxx>
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <Bnd_Box.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS_Face.hxx>
#include <gp_Pln.hxx>

#include <filesystem>
#include <string>

#include "core/cad_io.hpp"
#include "core/cut_suggestions.hpp"
#include "core/imprint_merge.hpp"
#include "core/medial_object.hpp"
#include "core/model_impl.hpp"
#include "core/webcut.hpp"

namespace {

using namespace hexpen::core;

const char* kParts[] = {"hexme/i01o_m1.step", "hexme/i03o_m3.step", "hexme/i07o_m7.step",
                        "hexme/i08o_m8.step", "occt/CrankArm.brep", "occt/Pump_Nut.brep"};

std::string part_path(int i) {
  return (std::filesystem::path(HEXPEN_SHARED_DATA) / "cad" / kParts[i]).string();
}

// The cut plane: normal x through the bounding box's centre, nudged off symmetry.
Plane centre_plane(const Model& model) {
  auto s = model.summary();
  Plane p;
  p.normal = {1, 0, 0};
  // Through the box's centre in y and z too: a sheet centred on (x, 0, 0) misses a part that
  // lies far from the origin (Pump_Nut does), and a raw split that cuts nothing is no yardstick.
  p.point = {(s.bbox[0] + s.bbox[3]) / 2 + 0.0123 * (s.bbox[3] - s.bbox[0]), (s.bbox[1] + s.bbox[4]) / 2,
             (s.bbox[2] + s.bbox[5]) / 2};
  return p;
}

void BM_RawOcctSplitAndFuse(benchmark::State& state) {
  const std::string path = part_path(static_cast<int>(state.range(0)));
  if (!std::filesystem::exists(path)) return state.SkipWithError(("needs ../shared: " + path).c_str());
  Plane plane = centre_plane(import_cad(path));
  for (auto _ : state) {
    // A fresh copy each time, as for hexpen's row: OpenCASCADE's booleans add p-curves and
    // tolerances to the shapes they are given, so a repeated run on the same shapes is faster.
    state.PauseTiming();
    Model model = import_cad(path);
    TopoDS_Shape solids = model.impl().compound();
    Bnd_Box box;
    BRepBndLib::Add(solids, box);
    double size = std::sqrt(box.SquareExtent());
    TopoDS_Face sheet = BRepBuilderAPI_MakeFace(
        gp_Pln(gp_Pnt(plane.point[0], plane.point[1], plane.point[2]), gp_Dir(1, 0, 0)), -2 * size,
        2 * size, -2 * size, 2 * size);
    state.ResumeTiming();
    TopTools_ListOfShape args, tools;
    for (TopExp_Explorer ex(solids, TopAbs_SOLID); ex.More(); ex.Next()) args.Append(ex.Current());
    tools.Append(sheet);
    BRepAlgoAPI_Splitter split;
    split.SetArguments(args);
    split.SetTools(tools);
    split.SetRunParallel(false);
    split.Build();
    TopTools_ListOfShape pieces;
    for (TopExp_Explorer ex(split.Shape(), TopAbs_SOLID); ex.More(); ex.Next()) pieces.Append(ex.Current());
    BRepAlgoAPI_BuilderAlgo fuse;  // the imprint
    fuse.SetArguments(pieces);
    fuse.SetRunParallel(false);
    fuse.SetNonDestructive(true);
    fuse.Build();
    BRepAlgoAPI_BuilderAlgo glue;  // the merge
    glue.SetArguments(pieces);
    glue.SetGlue(BOPAlgo_GlueFull);
    glue.SetRunParallel(false);
    glue.SetNonDestructive(true);
    glue.Build();
    if (pieces.Extent() < 2) return state.SkipWithError("the raw split cut nothing");
    benchmark::DoNotOptimize(glue.Shape());
  }
  state.SetLabel(kParts[state.range(0)]);
}

void BM_HexpenWebcutImprintMerge(benchmark::State& state) {
  const std::string path = part_path(static_cast<int>(state.range(0)));
  if (!std::filesystem::exists(path)) return state.SkipWithError(("needs ../shared: " + path).c_str());
  Plane plane = centre_plane(import_cad(path));
  for (auto _ : state) {
    // A fresh copy each time, outside the timing: measured volumes are cached inside a model.
    state.PauseTiming();
    Model fresh = import_cad(path);
    state.ResumeTiming();
    CutResult cut = webcut_with_plane(fresh, {}, plane);
    ImprintMergeResult imprinted = imprint_all(cut.model);
    ImprintMergeResult merged = merge_all(imprinted.model);
    benchmark::DoNotOptimize(merged.shared_after);
  }
  state.SetLabel(kParts[state.range(0)]);
}

void BM_AnalyzeMedialObject(benchmark::State& state) {
  const std::string path = part_path(static_cast<int>(state.range(0)));
  if (!std::filesystem::exists(path)) return state.SkipWithError(("needs ../shared: " + path).c_str());
  std::size_t samples = 0, sheets = 0;
  for (auto _ : state) {
    const Model model = import_cad(path);
    samples = sheets = 0;
    for (int id : model.volume_ids()) {
      const MedialSummary m = medial_object(model, id);
      benchmark::DoNotOptimize(suggest_cuts(model, m));
      samples += m.samples, sheets += m.sheets.size();
    }
  }
  state.counters["samples"] = double(samples);
  state.counters["sheets"] = double(sheets);
  state.SetLabel(kParts[state.range(0)]);
}

BENCHMARK(BM_AnalyzeMedialObject)->DenseRange(0, 5)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_RawOcctSplitAndFuse)->DenseRange(0, 5)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HexpenWebcutImprintMerge)->DenseRange(0, 5)->Unit(benchmark::kMillisecond);

}  // namespace
