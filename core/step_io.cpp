#include "core/step_io.hpp"

#include <IFSelect_ReturnStatus.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <STEPControl_Reader.hxx>
#include <STEPControl_Writer.hxx>
#include <TopExp_Explorer.hxx>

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

}  // namespace

Model read_step(const std::string& path) {
  silence_occt_messages();
  if (!std::filesystem::is_regular_file(path)) throw ModelError(path + ": no such file");
  STEPControl_Reader reader;
  if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
    throw ModelError(path + ": not a readable STEP file");
  if (reader.TransferRoots() == 0) throw ModelError(path + ": STEP file holds no shape");
  auto impl = std::make_unique<Model::Impl>();
  impl->shape = reader.OneShape();
  if (impl->shape.IsNull() || !TopExp_Explorer(impl->shape, TopAbs_SOLID).More())
    throw ModelError(path + ": STEP file holds no solid");
  return Model(std::move(impl));
}

void write_step(const Model& model, const std::string& path) {
  silence_occt_messages();
  if (model.empty()) throw ModelError(path + ": nothing to write, the model is empty");
  STEPControl_Writer writer;
  Interface_Static::SetCVal("write.step.schema", "AP214IS");
  if (writer.Transfer(model.impl().shape, STEPControl_AsIs) != IFSelect_RetDone)
    throw ModelError(path + ": could not translate the model to STEP");
  if (writer.Write(path.c_str()) != IFSelect_RetDone)
    throw ModelError(path + ": could not write the STEP file");
}

}  // namespace hexpen::core
