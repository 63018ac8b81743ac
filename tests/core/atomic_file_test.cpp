#include "core/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/json_io.h"

namespace fs = std::filesystem;

namespace inkflow {
namespace {

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("inkflow_atomic_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

TEST(AtomicFile, FailedWriteLeavesNothing) {
  const fs::path dir = temp_dir();
  const fs::path target = dir / "out.json";
  EXPECT_THROW(write_atomically(target.string(),
                                [](const std::string& tmp) {
                                  std::ofstream(tmp) << "partial";
                                  throw ProcessingError("boom");
                                }),
               ProcessingError);
  EXPECT_FALSE(fs::exists(target));
  EXPECT_TRUE(fs::is_empty(dir)) << "temporary file left behind";
  fs::remove_all(dir);
}

TEST(AtomicFile, MissingFolderIsAnInputError) {
  EXPECT_THROW(check_output_path("/nonexistent_inkflow_dir/x.json"), InputError);
}

TEST(JsonIo, SyntaxErrorNamesLine) {
  const fs::path dir = temp_dir();
  const fs::path f = dir / "bad.json";
  std::ofstream(f) << "{\n  \"a\": 1,\n  \"b\": ]\n}\n";
  try {
    read_json_file(f.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(JsonIo, NestingDeeperThanTheLimitIsRefusedBeforeParsing) {
  EXPECT_EQ(json_nesting_depth(R"({"a": [[1], {"b": "[[[[["}]})"), 3);  // strings skipped
  const fs::path dir = temp_dir();
  const fs::path f = dir / "deep.json";
  // 100,000 arrays deep (issue 18: a stack overflow before).
  std::ofstream(f) << std::string(100000, '[') << std::string(100000, ']');
  try {
    read_json_file(f.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("deeper than 64"), std::string::npos) << e.what();
  }
  std::ofstream(f) << std::string(kMaxJsonDepth, '[') << std::string(kMaxJsonDepth, ']');
  EXPECT_NO_THROW(read_json_file(f.string()));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace inkflow
