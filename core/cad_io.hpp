#pragma once
// Reading and writing CAD files: STEP, IGES and BREP, chosen by the file's extension.
#include <string>

#include "core/model.hpp"

namespace hexpen::core {

// Reads every solid of a STEP (.step/.stp), IGES (.iges/.igs) or BREP (.brep/.brp) file, heals
// it (ShapeFix), unifies faces and edges that lie on the same surface or curve, and turns
// closed shells into solids. Throws ModelError naming the file when it cannot.
Model import_cad(const std::string& path);

// Writes one solid per volume; volumes that share a face share it in the file too.
// Throws ModelError naming the file on failure.
void export_step(const Model& model, const std::string& path);
void export_brep(const Model& model, const std::string& path);

}  // namespace hexpen::core
