#include "core/atomic_file.h"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <system_error>

#include "core/error.h"

namespace fs = std::filesystem;

namespace inkflow {

void check_output_path(const std::string& path) {
  if (path.empty()) throw InputError("output path", "is empty");
  const fs::path p(path);
  std::error_code ec;
  if (fs::is_directory(p, ec)) throw InputError(path, "is a folder, expected a file path");
  fs::path dir = p.parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir, ec))
    throw InputError(path, "folder " + dir.string() + " does not exist");
  if (access(dir.c_str(), W_OK) != 0)
    throw InputError(path, "folder " + dir.string() + " is not writable");
}

namespace {

/// A fresh temporary name beside path, keeping its extension last.
fs::path temporary_beside(const std::string& path) {
  static std::atomic<int> counter{0};
  const fs::path p(path);
  fs::path dir = p.parent_path();
  if (dir.empty()) dir = ".";
  std::string name = ".";
  name += p.stem().string();
  name += ".tmp";
  name += std::to_string(getpid());
  name += '_';
  name += std::to_string(counter++);
  name += p.extension().string();  // format-by-extension writers need it last
  return dir / name;
}

}  // namespace

void write_atomically(const std::string& path,
                      const std::function<void(const std::string&)>& write) {
  check_output_path(path);
  const fs::path p(path);
  const fs::path tmp = temporary_beside(path);
  std::error_code ec;
  try {
    write(tmp.string());
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  if (!fs::exists(tmp, ec)) throw InputError(path, "could not be written");
  fs::rename(tmp, p, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(path, "could not be written (" + ec.message() + ")");
  }
}

OutputSet::~OutputSet() {
  std::error_code ec;
  for (const auto& f : files_) fs::remove(f.first, ec);
}

std::string OutputSet::add(const std::string& path) {
  check_output_path(path);
  for (const auto& f : files_)
    if (fs::path(f.second).lexically_normal() == fs::path(path).lexically_normal())
      throw InputError(path, "is named twice as an output");
  files_.emplace_back(temporary_beside(path).string(), path);
  return files_.back().first;
}

void OutputSet::commit() {
  std::error_code ec;
  for (const auto& f : files_)
    if (!fs::exists(f.first, ec)) throw InputError(f.second, "could not be written");
  while (!files_.empty()) {
    const auto f = files_.front();
    fs::rename(f.first, f.second, ec);
    if (ec) throw InputError(f.second, "could not be written (" + ec.message() + ")");
    files_.erase(files_.begin());
  }
}

}  // namespace inkflow
