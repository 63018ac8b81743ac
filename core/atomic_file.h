// No partial outputs: write to a temporary file beside the target, then rename.
#pragma once

#include <functional>
#include <string>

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

}  // namespace inkflow
