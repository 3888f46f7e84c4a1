#include "core/cad_io.hpp"

#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Reader.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <STEPControl_Reader.hxx>
#include <STEPControl_Writer.hxx>
#include <ShapeFix_Shape.hxx>
#include <XSControl_Reader.hxx>
#include <ShapeFix_Solid.hxx>
#include <ShapeUpgrade_UnifySameDomain.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>

#include <algorithm>
#include <filesystem>

#include "core/model_impl.hpp"

namespace hexpen::core {
namespace {

// OCCT's translators print progress to stdout by default; hexpen's stdout carries results only.
void silence_occt_messages() {
  static const bool once = [] {
    Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_Printer));
    return true;
  }();
  (void)once;
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// STEP and IGES readers share XSControl_Reader's interface.
TopoDS_Shape read_exchange_file(XSControl_Reader&& reader, const std::string& path, const char* format) {
  if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
    throw ModelError(path + ": not a readable " + format + " file");
  if (reader.TransferRoots() == 0) throw ModelError(path + ": " + format + " file holds no shape");
  return reader.OneShape();
}

bool is_step(const std::string& ext) { return ext == ".step" || ext == ".stp"; }
bool is_iges(const std::string& ext) { return ext == ".iges" || ext == ".igs"; }

// STEP or IGES: read through a translator (XSControl_Reader), not as OCCT's own BREP.
bool is_exchange_format(const std::string& path) {
  const std::string ext = lower_extension(path);
  return is_step(ext) || is_iges(ext);
}

TopoDS_Shape read_raw(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (is_step(ext)) return read_exchange_file(STEPControl_Reader(), path, "STEP");
  if (is_iges(ext)) return read_exchange_file(IGESControl_Reader(), path, "IGES");
  if (ext == ".brep" || ext == ".brp") {
    TopoDS_Shape shape;
    BRep_Builder builder;
    if (!BRepTools::Read(shape, path.c_str(), builder))
      throw ModelError(path + ": not a readable BREP file");
    return shape;
  }
  throw ModelError(path + ": unknown CAD format '" + ext + "' (use .step, .stp, .iges, .igs, .brep)");
}

// Solids of the shape, and solids made of its closed shells that belong to none.
TopoDS_Compound solids_of(const TopoDS_Shape& shape) {
  TopoDS_Compound out;
  BRep_Builder builder;
  builder.MakeCompound(out);
  int n = 0;
  for (TopExp_Explorer ex(shape, TopAbs_SOLID); ex.More(); ex.Next(), ++n) builder.Add(out, ex.Current());
  for (TopExp_Explorer ex(shape, TopAbs_SHELL, TopAbs_SOLID); ex.More(); ex.Next()) {
    const TopoDS_Shell& shell = TopoDS::Shell(ex.Current());
    if (!BRep_Tool::IsClosed(shell)) continue;
    TopoDS_Solid solid = ShapeFix_Solid().SolidFromShell(shell);
    if (!solid.IsNull()) builder.Add(out, solid), ++n;
  }
  return out;
}

void write_shape_checked(const Model& model, const std::string& path) {
  if (model.empty()) throw ModelError(path + ": nothing to write, the model is empty");
  auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent))
    throw ModelError(path + ": no such directory " + parent.string());
}

}  // namespace

Model import_cad(const std::string& path) {
  silence_occt_messages();
  if (!std::filesystem::is_regular_file(path)) throw ModelError(path + ": no such file");
  try {
    TopoDS_Shape shape = read_raw(path);
    if (shape.IsNull()) throw ModelError(path + ": file holds no shape");
    // STEP and IGES shapes come healed: their transfer ends in OCCT's shape processing, whose
    // sequence (XSTEPResource's FromSTEP/FromIGES.exec.op) is ShapeFix_Shape. A second pass
    // changed none of the shared STEP parts and cost 0.13 s of i07o_m7's 1.9 s analysis.
    if (!is_exchange_format(path)) {
      ShapeFix_Shape fix(shape);
      fix.Perform();
      shape = fix.Shape();
    }
    ShapeUpgrade_UnifySameDomain unify(shape, /*UnifyEdges=*/true, /*UnifyFaces=*/true,
                                       /*ConcatBSplines=*/false);
    unify.Build();
    TopoDS_Compound solids = solids_of(unify.Shape());
    if (!TopExp_Explorer(solids, TopAbs_SOLID).More())
      throw ModelError(path + ": file holds no solid (and no closed shell to make one)");
    return model_from_shape(solids);
  } catch (const Standard_Failure& e) {
    throw ModelError(path + ": OpenCASCADE could not read it: " + e.GetMessageString());
  }
}

void export_step(const Model& model, const std::string& path) {
  silence_occt_messages();
  write_shape_checked(model, path);
  STEPControl_Writer writer;
  Interface_Static::SetCVal("write.step.schema", "AP214IS");
  if (writer.Transfer(model.impl().compound(), STEPControl_AsIs) != IFSelect_RetDone)
    throw ModelError(path + ": could not translate the model to STEP");
  if (writer.Write(path.c_str()) != IFSelect_RetDone)
    throw ModelError(path + ": could not write the STEP file");
}

void export_brep(const Model& model, const std::string& path) {
  write_shape_checked(model, path);
  if (!BRepTools::Write(model.impl().compound(), path.c_str()))
    throw ModelError(path + ": could not write the BREP file");
}

}  // namespace hexpen::core
