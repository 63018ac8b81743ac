// No partial outputs: write to a temporary file beside the target, then rename.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace inkflow {

/// Throws InputError naming path when its folder does not exist or is not
/// writable, or when path is an existing folder. Call before long work.
void check_output_path(const std::string& path);

/// Calls write(temp_path) with a temporary path in the same folder that keeps
/// path's extension (so format-by-extension writers work), then renames it onto
/// path. If write throws or leaves no file, the temporary file is removed and
/// an InputError naming path is thrown (the original exception passes through).
void write_atomically(const std::string& path,
                      const std::function<void(const std::string&)>& write);

/// Writes bytes to path (normally a temporary from write_atomically or
/// OutputSet) and checks every write and the close: a failure (disk full,
/// EFBIG, EIO) throws WriteError naming final_name (default: path) and the
/// system's reason; a file that cannot be created throws InputError.
void write_bytes_checked(const std::string& path, const void* data, std::size_t size,
                         const std::string& final_name = "");
inline void write_bytes_checked(const std::string& path, const std::string& bytes,
                                const std::string& final_name = "") {
  write_bytes_checked(path, bytes.data(), bytes.size(), final_name);
}

/// message with every temporary path this process made (write_atomically,
/// OutputSet) replaced by the output it stands for, so an error raised by a
/// writer that was handed a temporary names the user's path.
std::string with_output_names(const std::string& message);

/// Several outputs of one run that appear together or not at all: each is
/// written to a temporary path beside it; commit() renames them all onto
/// their paths. Destroyed uncommitted (an exception on the way), it removes
/// the temporaries and leaves every existing output as it was.
class OutputSet {
 public:
  OutputSet() = default;
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  ~OutputSet();
  /// Checks path (check_output_path) and returns the temporary path (same
  /// folder, same extension) to write it to.
  std::string add(const std::string& path);
  /// Renames every temporary onto its path. Throws InputError naming the
  /// first output that is missing or cannot be renamed (the rest are removed).
  void commit();

 private:
  std::vector<std::pair<std::string, std::string>> files_;  ///< (temporary, final)
};

}  // namespace inkflow
