#pragma once
// hexpen's command language: one command per line, Cubit's syntax where hex-meshing users know
// it. Every UI action becomes one of these, so a journal of them replays a session exactly.
//
//   import "PATH"                                         STEP, IGES or BREP, by extension
//   brick x DX [y DY z DZ]                                 box centred at the origin (Cubit)
//   webcut volume <ids|all> with plane xplane|yplane|zplane [offset D]
//   webcut volume <ids|all> with plane normal NX NY NZ point PX PY PZ
//   webcut volume <ids|all> with sheet extended from surface N
//   webcut volume <ids|all> with sheet swept from polyline X Y Z X Y Z ... along DX DY DZ
//   webcut volume <ids|all> with sheet swept from circle centre X Y Z axis AX AY AZ radius R along DX DY DZ
//   webcut volume <ids|all> with sheet revolved from curve N about curve M   (M circular)
//   webcut volume <ids|all> with sheet revolved from surface N about curve M
//   webcut volume <ids|all> with sweep surface N along curve M
//   webcut volume <ids|all> with loop curve A B C ...                       (a closed loop)
//   webcut volume <ids|all> with loft polyline X Y Z ... polyline X Y Z ... (two or more)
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
#include "core/webcut.hpp"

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
struct WebcutExtendCommand { VolumeSelection volumes; int surface = 0; };
struct WebcutSweepPolylineCommand { VolumeSelection volumes; Polyline polyline; Point3 direction{}; };
struct WebcutSweepCircleCommand { VolumeSelection volumes; Point3 centre{}, axis{}; double radius = 0; Point3 direction{}; };
struct WebcutRevolveCommand {
  VolumeSelection volumes;
  bool profile_is_surface = false;
  int profile = 0;     // curve or surface ID
  int axis_curve = 0;  // a circular curve
};
struct WebcutAlongCommand { VolumeSelection volumes; int surface = 0, curve = 0; };
struct WebcutLoopCommand { VolumeSelection volumes; std::vector<int> curves; };
struct WebcutLoftCommand { VolumeSelection volumes; std::vector<Polyline> sections; };
struct ImprintCommand {};
struct MergeCommand {};
struct ExportCommand { std::string format; std::string path; };  // format "step" or "brep"
struct UndoCommand {};
struct RedoCommand {};

using Command = std::variant<ImportCommand, BrickCommand, WebcutPlaneCommand, WebcutExtendCommand,
                             WebcutSweepPolylineCommand, WebcutSweepCircleCommand, WebcutRevolveCommand, WebcutAlongCommand,
                             WebcutLoopCommand, WebcutLoftCommand, ImprintCommand, MergeCommand,
                             ExportCommand, UndoCommand, RedoCommand>;

// Parses one non-blank, non-comment line; throws CommandError saying what was expected.
Command parse_command(const std::string& line);

// True for lines that hold no command (blank or comment).
bool is_blank_or_comment(const std::string& line);

// "0.25", "-1e-07": a number as commands write it (9 significant digits, tiny values as 0).
std::string number_text(double v);
// "3 4 7": IDs as commands and messages write them.
std::string join_ids(const std::vector<int>& ids);
// "all" or the IDs: the <ids|all> of a command.
std::string selection_text(const VolumeSelection& volumes);

}  // namespace hexpen::core
