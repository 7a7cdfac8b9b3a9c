#include "mog/io/file_io.hpp"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/model/input_error.hpp"

namespace mog::io {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class FileIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mog_file_io_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::size_t entries() const { return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), {})); }
  fs::path dir_;
};

TEST_F(FileIo, WritesAtomicallyAndReadsBack) {
  const std::string path = (dir_ / "out.txt").string();
  write_file_atomic(path, "hello");
  EXPECT_EQ(read_text_file(path), "hello");
  write_file_atomic(path, "replaced");
  EXPECT_EQ(read_text_file(path), "replaced");
  EXPECT_EQ(entries(), 1u);  // no temporary left behind
}

TEST_F(FileIo, FailedWriteLeavesNothing) {
  try {
    write_file_atomic((dir_ / "missing" / "out.txt").string(), "x");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("does not exist"));
  }
  EXPECT_THROW(write_file_atomic(dir_.string(), "x"), InputError);  // a folder
  EXPECT_THROW(write_file_atomic("/proc/mog_cannot_write_here", "x"), InputError);
  EXPECT_EQ(entries(), 0u);
}

TEST_F(FileIo, EnsureWritableFileWritesNothing) {
  EXPECT_NO_THROW(ensure_writable_file((dir_ / "later.json").string()));
  EXPECT_THROW(ensure_writable_file((dir_ / "no" / "later.json").string()), InputError);
  EXPECT_THROW(ensure_writable_file(dir_.string()), InputError);
  EXPECT_EQ(entries(), 0u);
}

TEST_F(FileIo, ReadErrorsNameTheFile) {
  try {
    (void)read_text_file((dir_ / "nope.json").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.source(), HasSubstr("nope.json"));
    EXPECT_THAT(e.what(), HasSubstr("cannot open"));
  }
  EXPECT_THROW((void)read_text_file(dir_.string()), InputError);
  EXPECT_THROW((void)read_text_file(""), InputError);
}

TEST_F(FileIo, EnsureWritableDirectory) {
  const std::string sub = (dir_ / "a" / "b").string();
  ensure_writable_directory(sub);
  EXPECT_TRUE(fs::is_directory(sub));
  const std::string file = (dir_ / "f").string();
  std::ofstream(file) << "x";
  EXPECT_THROW(ensure_writable_directory(file), InputError);
  EXPECT_THROW(ensure_writable_directory(file + "/child"), InputError);
}

}  // namespace
}  // namespace mog::io
