#include "core/session.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/cad_io.hpp"
#include "core/imprint_merge.hpp"
#include "core/model_impl.hpp"
#include "core/webcut.hpp"

#include <BRepPrimAPI_MakeBox.hxx>

namespace hexpen::core {
namespace {

std::string cut_message(const CutResult& cut) {
  return "cut volume" + std::string(cut.cut_volumes.size() > 1 ? "s " : " ") + join_ids(cut.cut_volumes) +
         "; new volume" + (cut.new_volumes.size() > 1 ? "s " : " ") + join_ids(cut.new_volumes);
}

bool is_cutting_tool(const Command& c) {
  return std::holds_alternative<WebcutExtendCommand>(c) || std::holds_alternative<WebcutSweepPolylineCommand>(c) ||
         std::holds_alternative<WebcutSweepCircleCommand>(c) ||
         std::holds_alternative<WebcutRevolveCommand>(c) || std::holds_alternative<WebcutAlongCommand>(c) ||
         std::holds_alternative<WebcutLoopCommand>(c) || std::holds_alternative<WebcutLoftCommand>(c);
}

CutResult run_cutting_tool(const Model& model, const Command& command) {
  if (const auto* c = std::get_if<WebcutExtendCommand>(&command))
    return webcut_with_extended_surface(model, c->volumes.ids, c->surface);
  if (const auto* c = std::get_if<WebcutSweepPolylineCommand>(&command))
    return webcut_with_swept_polyline(model, c->volumes.ids, c->polyline, c->direction);
  if (const auto* c = std::get_if<WebcutSweepCircleCommand>(&command))
    return webcut_with_swept_circle(model, c->volumes.ids, c->centre, c->axis, c->radius, c->direction);
  if (const auto* c = std::get_if<WebcutRevolveCommand>(&command))
    return c->profile_is_surface ? webcut_with_revolved_surface(model, c->volumes.ids, c->profile, c->axis_curve)
                                 : webcut_with_revolved_curve(model, c->volumes.ids, c->profile, c->axis_curve);
  if (const auto* c = std::get_if<WebcutAlongCommand>(&command))
    return webcut_with_surface_along_curve(model, c->volumes.ids, c->surface, c->curve);
  if (const auto* c = std::get_if<WebcutLoopCommand>(&command))
    return webcut_with_loop(model, c->volumes.ids, c->curves);
  const auto& loft = std::get<WebcutLoftCommand>(command);
  return webcut_with_loft(model, loft.volumes.ids, loft.sections);
}

}  // namespace

Session::Session(const std::string& journal_path, const std::string& base_dir)
    : base_dir_(base_dir), journal_path_(journal_path) {
  if (journal_path.empty()) return;
  journal_ = std::fopen(journal_path.c_str(), "a");
  if (!journal_) throw CommandError(journal_path + ": cannot open the journal: " + std::strerror(errno));
}

Session::~Session() {
  if (journal_) std::fclose(journal_);
}

std::string Session::resolve(const std::string& path) const {
  if (base_dir_.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (std::filesystem::path(base_dir_) / path).string();
}

void Session::journal(const std::string& text) {
  history_.push_back(text);
  if (!journal_) return;
  // Flushed to the kernel and to the disk: a kill -9 or a power cut loses no finished command.
  if (std::fprintf(journal_, "%s\n", text.c_str()) < 0 || std::fflush(journal_) != 0)
    throw CommandError(journal_path_ + ": cannot write the journal: " + std::strerror(errno));
  ::fdatasync(fileno(journal_));
}

CommandOutcome Session::execute(const std::string& line, const std::string& where) {
  std::string text = line;
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  std::size_t first = text.find_first_not_of(" \t");
  text = first == std::string::npos ? "" : text.substr(first);
  const std::string prefix = where.empty() ? "" : where + ": ";
  try {
    Command command = parse_command(text);
    auto start = std::chrono::steady_clock::now();
    CommandOutcome outcome = run(command, text);
    outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return outcome;
  } catch (const CommandError& e) {
    throw CommandError(prefix + "'" + text + "': " + e.what());
  } catch (const ModelError& e) {
    throw CommandError(prefix + "'" + text + "': " + e.what());
  }
}

Model Session::preview(const std::string& line) const {
  try {
    const Command command = parse_command(line);
    if (const auto* c = std::get_if<WebcutPlaneCommand>(&command))
      return webcut_with_plane(model_, c->volumes.ids, c->plane).model;
    if (is_cutting_tool(command)) return run_cutting_tool(model_, command).model;
    throw CommandError("only cuts can be previewed");
  } catch (const CommandError& e) {
    throw CommandError("'" + line + "': " + e.what());
  } catch (const ModelError& e) {
    throw CommandError("'" + line + "': " + e.what());
  }
}

CommandOutcome Session::run(const Command& command, const std::string& text) {
  CommandOutcome out{text, "", 0};
  // Each branch computes the next model without touching model_, then commits it at the end.
  Model next;
  bool changes_model = true;
  if (const auto* c = std::get_if<ImportCommand>(&command)) {
    Model imported = import_cad(resolve(c->path));
    next = model_;
    const auto before = next.volume_ids();
    next.impl().add_solids(imported.impl().compound());
    std::vector<int> added;
    for (int id : next.volume_ids())
      if (std::find(before.begin(), before.end(), id) == before.end()) added.push_back(id);
    out.message = "imported volume" + std::string(added.size() > 1 ? "s " : " ") + join_ids(added);
  } else if (const auto* c = std::get_if<BrickCommand>(&command)) {
    next = model_;
    const auto before = next.volume_ids();
    gp_Pnt corner(-c->x / 2, -c->y / 2, -c->z / 2);
    next.impl().add_solids(BRepPrimAPI_MakeBox(corner, c->x, c->y, c->z).Shape());
    out.message = "created volume " + std::to_string(next.volume_ids().back());
  } else if (const auto* c = std::get_if<WebcutPlaneCommand>(&command)) {
    CutResult cut = webcut_with_plane(model_, c->volumes.ids, c->plane);
    next = std::move(cut.model);
    out.message = cut_message(cut);
  } else if (is_cutting_tool(command)) {
    CutResult cut = run_cutting_tool(model_, command);
    next = std::move(cut.model);
    out.message = cut_message(cut);
  } else if (std::holds_alternative<ImprintCommand>(command) ||
             std::holds_alternative<MergeCommand>(command)) {
    bool imprint = std::holds_alternative<ImprintCommand>(command);
    ImprintMergeResult r = imprint ? imprint_all(model_) : merge_all(model_);
    next = std::move(r.model);
    out.message = std::string(imprint ? "imprinted" : "merged") + ": shared surfaces " +
                  std::to_string(r.shared_before) + " -> " + std::to_string(r.shared_after);
  } else if (const auto* c = std::get_if<ExportCommand>(&command)) {
    const std::string path = resolve(c->path);
    if (c->format == "step") export_step(model_, path);
    else export_brep(model_, path);
    out.message = "wrote " + path;
    changes_model = false;
  } else if (std::holds_alternative<UndoCommand>(command) || std::holds_alternative<RedoCommand>(command)) {
    const bool undo = std::holds_alternative<UndoCommand>(command);
    auto& from = undo ? undo_ : redo_;
    auto& to = undo ? redo_ : undo_;
    if (from.empty()) throw CommandError(undo ? "nothing to undo" : "nothing to redo");
    journal(text);
    to.push_back(std::move(model_));
    model_ = std::move(from.back());
    from.pop_back();
    out.message = undo ? "undone" : "redone";
    return out;
  }
  journal(text);  // first: if the journal cannot be written, the model stays as it was
  if (changes_model) {
    undo_.push_back(std::move(model_));
    redo_.clear();
    model_ = std::move(next);
  }
  return out;
}

std::vector<CommandOutcome> run_journal(Session& session, const std::string& path,
                                        const std::function<void(const CommandOutcome&)>& on_done) {
  std::ifstream in(path);
  if (!in) throw CommandError(path + ": cannot open the journal: " + std::strerror(errno));
  std::vector<CommandOutcome> outcomes;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (is_blank_or_comment(line)) continue;
    outcomes.push_back(session.execute(line, path + ":" + std::to_string(line_no)));
    if (on_done) on_done(outcomes.back());
  }
  return outcomes;
}

}  // namespace hexpen::core
