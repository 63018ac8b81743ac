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

// Issue 18: every write and the close are checked. /dev/full fails each write
// with ENOSPC: a WriteError naming the output the user asked for.
TEST(AtomicFile, AFullDiskIsAWriteErrorNamingTheOutput) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const std::string bytes(100000, 'x');
  try {
    write_bytes_checked("/dev/full", bytes, "strokes.json");
    FAIL() << "no error";
  } catch (const WriteError& e) {
    EXPECT_EQ(e.output(), "strokes.json");
    EXPECT_NE(std::string(e.what()).find("No space left"), std::string::npos) << e.what();
  }
}

// A writer handed a temporary raises an error naming it; the message the user
// sees names the output instead.
TEST(AtomicFile, MessagesNameTheOutputNotTheTemporary) {
  const fs::path dir = temp_dir();
  const std::string target = (dir / "film.mp4").string();
  std::string seen, tmp_name;
  try {
    write_atomically(target, [&](const std::string& tmp) {
      tmp_name = tmp;
      throw InputError(tmp, "could not be opened for writing");
    });
  } catch (const InputError& e) {
    seen = with_output_names(e.what());
  }
  EXPECT_NE(tmp_name, target);
  EXPECT_EQ(seen, target + ": could not be opened for writing");
  EXPECT_TRUE(fs::is_empty(dir));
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
