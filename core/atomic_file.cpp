#include "core/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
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

std::mutex temporaries_mutex;
std::map<std::string, std::string>& temporaries() {  // temporary -> output
  static std::map<std::string, std::string> m;
  return m;
}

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
  const fs::path tmp = dir / name;
  std::lock_guard<std::mutex> lock(temporaries_mutex);
  temporaries()[tmp.string()] = path;
  return tmp;
}

}  // namespace

void write_bytes_checked(const std::string& path, const void* data, std::size_t size,
                         const std::string& final_name) {
  const std::string& name = final_name.empty() ? path : final_name;
  auto failed = [&name](int err) {
    return WriteError(name, std::string("could not be written completely: ") + std::strerror(err) +
                                " (the old file, if any, is kept)");
  };
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw InputError(name, std::string("cannot be created: ") + std::strerror(errno));
  const char* p = static_cast<const char*>(data);
  std::size_t left = size;
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      ::close(fd);
      throw failed(err);
    }
    p += n, left -= static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) throw failed(errno);
}

std::string with_output_names(const std::string& message) {
  std::string m = message;
  std::lock_guard<std::mutex> lock(temporaries_mutex);
  for (auto it = temporaries().rbegin(); it != temporaries().rend(); ++it) {  // longest first
    const std::string &tmp = it->first, &out = it->second;
    for (std::size_t at = m.find(tmp); at != std::string::npos; at = m.find(tmp, at + out.size()))
      m.replace(at, tmp.size(), out);
  }
  return m;
}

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
