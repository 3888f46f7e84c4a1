#pragma once
#include <string>

#include "core/model.hpp"

namespace hexpen::core {

// Reads every solid of a STEP file; throws ModelError naming the file when it cannot.
Model read_step(const std::string& path);
// Writes the model as one STEP file (AP214); throws ModelError naming the file on failure.
void write_step(const Model& model, const std::string& path);

}  // namespace hexpen::core
