#include "core/project_history.h"

namespace inkflow {

namespace {
std::string text_of(const Project& p) {
  return p.to_json().dump();
}
}  // namespace

ProjectHistory::ProjectHistory(Project project)
    : current_(std::move(project)), saved_(text_of(current_)) {}

void ProjectHistory::apply(const std::string& label, const std::function<void(Project&)>& edit) {
  Project next = current_;
  edit(next);
  if (text_of(next) == text_of(current_)) return;
  undo_.push_back({label, std::move(current_)});
  current_ = std::move(next);
  redo_.clear();
  ++revision_;
}

bool ProjectHistory::undo() {
  if (undo_.empty()) return false;
  Entry e = std::move(undo_.back());
  undo_.pop_back();
  redo_.push_back({e.label, std::move(current_)});
  current_ = std::move(e.project);
  ++revision_;
  return true;
}

bool ProjectHistory::redo() {
  if (redo_.empty()) return false;
  Entry e = std::move(redo_.back());
  redo_.pop_back();
  undo_.push_back({e.label, std::move(current_)});
  current_ = std::move(e.project);
  ++revision_;
  return true;
}

std::string ProjectHistory::undo_label() const {
  return undo_.empty() ? "" : undo_.back().label;
}
std::string ProjectHistory::redo_label() const {
  return redo_.empty() ? "" : redo_.back().label;
}

bool ProjectHistory::modified() const {
  return text_of(current_) != saved_;
}

void ProjectHistory::save(const std::string& path) {
  write_project(path, current_);
  saved_ = text_of(current_);
}

}  // namespace inkflow
