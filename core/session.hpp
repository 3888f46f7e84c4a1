#pragma once
// A decomposition session: executes commands atomically on the model, keeps undo and redo, and
// appends every command that succeeded to the journal, flushed to disk before execute() returns,
// so a crash loses nothing that was done. Everything a user does goes through here.
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/command.hpp"
#include "core/model.hpp"

namespace hexpen::core {

struct CommandOutcome {
  std::string text;     // the command as executed (and journalled)
  std::string message;  // what it did, for the log: "volume 1 cut into 1 and 2"
  double seconds = 0;
};

class Session {
 public:
  // `journal_path` empty: no journal. Otherwise the file is appended to, one line per command.
  // Relative paths in commands are taken relative to `base_dir` (empty: the working directory).
  explicit Session(const std::string& journal_path = "", const std::string& base_dir = "");
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // Parses and runs one command line. On failure throws CommandError whose message starts with
  // `where` (e.g. "cut.jou:7") when given, and the model, undo history and journal are as before.
  CommandOutcome execute(const std::string& line, const std::string& where = "");

  // The model a cutting command (webcut of any kind) would make, without running it: no
  // journal, no history. For the viewer's preview of the sub-volumes before the user commits.
  // Throws CommandError as execute() would, and for commands that are not cuts.
  Model preview(const std::string& line) const;
  const Model& model() const { return model_; }
  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  const std::vector<std::string>& history() const { return history_; }

 private:
  CommandOutcome run(const Command& command, const std::string& text);
  std::string resolve(const std::string& path) const;
  void journal(const std::string& text);

  Model model_;
  std::vector<Model> undo_, redo_;  // whole models: OpenCASCADE shapes are shared, so cheap
  std::vector<std::string> history_;
  std::string base_dir_;
  std::FILE* journal_ = nullptr;
  std::string journal_path_;
};

// Runs every command of a journal file in `session` (give the session the journal's folder as
// base_dir so the journal's relative paths work from anywhere). Throws CommandError naming
// FILE:LINE on the first failing command; the commands before it stay done. `on_done`, when
// given, hears of each command as soon as it is done (and journalled).
std::vector<CommandOutcome> run_journal(Session& session, const std::string& path,
                                        const std::function<void(const CommandOutcome&)>& on_done = {});

}  // namespace hexpen::core
