#pragma once
// hexpen's command language: one command per line, Cubit's syntax where hex-meshing users know
// it. Every UI action becomes one of these, so a journal of them replays a session exactly.
//
//   import "PATH"                                         STEP, IGES or BREP, by extension
//   brick x DX [y DY z DZ]                                 box centred at the origin (Cubit)
//   webcut volume <ids|all> with plane xplane|yplane|zplane [offset D]
//   webcut volume <ids|all> with plane normal NX NY NZ point PX PY PZ
//   imprint volume all
//   merge volume all
//   export step "PATH"      export brep "PATH"
//   undo                    redo
//
// <ids> is a list of volume IDs separated by spaces or commas, with ranges "2 to 5".
// '#' starts a comment; blank lines are skipped.
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "core/plane.hpp"

namespace hexpen::core {

// A command that cannot be parsed or run; the message names the journal line when there is one.
class CommandError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct VolumeSelection {
  std::vector<int> ids;  // empty means all
  bool all() const { return ids.empty(); }
};

struct ImportCommand { std::string path; };
struct BrickCommand { double x = 0, y = 0, z = 0; };
struct WebcutPlaneCommand { VolumeSelection volumes; Plane plane; };
struct ImprintCommand {};
struct MergeCommand {};
struct ExportCommand { std::string format; std::string path; };  // format "step" or "brep"
struct UndoCommand {};
struct RedoCommand {};

using Command = std::variant<ImportCommand, BrickCommand, WebcutPlaneCommand, ImprintCommand,
                             MergeCommand, ExportCommand, UndoCommand, RedoCommand>;

// Parses one non-blank, non-comment line; throws CommandError saying what was expected.
Command parse_command(const std::string& line);

// True for lines that hold no command (blank or comment).
bool is_blank_or_comment(const std::string& line);

}  // namespace hexpen::core
