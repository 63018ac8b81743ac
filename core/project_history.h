// A project edited by hand, with undo and redo (issue 17): every edit is
// applied to a copy of the project, which becomes current; undo and redo
// step through the copies, so an undone project is the one before, value
// for value, and saves to the same bytes. Save writes the project file
// atomically (write_project: the format a text editor shows).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/project.h"

namespace inkflow {

class ProjectHistory {
 public:
  /// project: as read (or made); it counts as saved.
  explicit ProjectHistory(Project project);

  const Project& project() const { return current_; }
  /// Applies edit to a copy of the current project and makes the copy
  /// current (redo is cleared); label names the edit ("scribble", "whirl").
  /// An edit that changes nothing (the same JSON) is not recorded.
  void apply(const std::string& label, const std::function<void(Project&)>& edit);
  /// Steps back (forward); false when there is nothing to undo (redo).
  bool undo();
  bool redo();
  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  /// The label of the edit undo (redo) would take back (bring back), or "".
  std::string undo_label() const;
  std::string redo_label() const;
  /// Changes with every apply, undo and redo (for caches of what depends on
  /// the project).
  int revision() const { return revision_; }
  /// Whether the project differs from the one last saved (or read).
  bool modified() const;
  /// Writes the project to path atomically (write_project) and counts it as saved.
  void save(const std::string& path);

 private:
  struct Entry {
    std::string label;
    Project project;
  };
  Project current_;
  std::vector<Entry> undo_, redo_;
  std::string saved_;  ///< JSON text of the saved project
  int revision_ = 0;
};

}  // namespace inkflow
