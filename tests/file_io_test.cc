// Atomic writes (tirefit/io/file_io.h): one file, and several all or
// nothing. Each case checks the files' contents and that no temporary file
// is left in the folder.

#include "tirefit/io/file_io.h"
#include "io/file_text.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace tirefit {
namespace {

class FileIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir() + "file_io_test.XXXXXX";
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  std::string Path(const std::string& name) const { return dir_ + "/" + name; }
  std::string Read(const std::string& name) const {
    std::string text;
    EXPECT_TRUE(ReadFileToString(Path(name), &text).ok()) << name;
    return text;
  }
  std::vector<std::string> Names() const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
      names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }
  std::string dir_;
};

TEST_F(FileIoTest, WritesSeveralFiles) {
  ASSERT_TRUE(WriteFileAtomically(Path("b.json"), "old").ok());
  ASSERT_TRUE(WriteFilesAtomically({{Path("a.tir"), "tir"}, {Path("b.json"), "{}"}}).ok());
  EXPECT_EQ(Read("a.tir"), "tir");
  EXPECT_EQ(Read("b.json"), "{}");
  EXPECT_EQ(Names(), (std::vector<std::string>{"a.tir", "b.json"}));
  EXPECT_TRUE(WriteFilesAtomically({}).ok());
}

TEST_F(FileIoTest, FilesWrittenToSyncLaterAreWholeAndSyncedOnceAfter) {
  // FileSync::kLater renames unsynced files into place: a reader sees them
  // whole at once; SyncFileSystems then flushes their file system (once
  // for the two, through their folder) and names a path whose folder it
  // cannot open.
  ASSERT_TRUE(WriteFileAtomically(Path("b.json"), "old").ok());
  const std::string big(size_t{3} << 20, 'x');
  ASSERT_TRUE(WriteFilesAtomically({{Path("a.tir"), big}, {Path("b.json"), "{}"}}, FileSync::kLater).ok());
  EXPECT_EQ(Read("a.tir"), big);
  EXPECT_EQ(Read("b.json"), "{}");
  EXPECT_EQ(Names(), (std::vector<std::string>{"a.tir", "b.json"}));
  EXPECT_TRUE(SyncFileSystems({Path("a.tir"), Path("b.json")}).ok());
  EXPECT_TRUE(SyncFileSystems({}).ok());
  const Status status = SyncFileSystems({Path("a.tir"), Path("gone/b.json")});
  EXPECT_EQ(status.code(), StatusCode::kIoError);
  EXPECT_EQ(status.message(),
            Path("gone/b.json") + ": cannot sync its folder: No such file or directory");
}

TEST_F(FileIoTest, WritesNoneWhenOneCannotBeWritten) {
  ASSERT_TRUE(WriteFileAtomically(Path("a.tir"), "old").ok());
  // The second file's folder does not exist: the first keeps its text.
  Status status = WriteFilesAtomically({{Path("a.tir"), "new"}, {Path("no/b.json"), "{}"}});
  EXPECT_EQ(status.code(), StatusCode::kIoError);
  EXPECT_EQ(status.message(), Path("no/b.json") +
                                  ": cannot create a temporary file beside it: No such file or "
                                  "directory");
  EXPECT_EQ(Read("a.tir"), "old");
  EXPECT_EQ(Names(), (std::vector<std::string>{"a.tir"}));
  // A destination that is a folder fails only at its rename: refused
  // before any file is written.
  ASSERT_EQ(mkdir(Path("folder").c_str(), 0755), 0);
  status = WriteFilesAtomically({{Path("a.tir"), "new"}, {Path("folder"), "{}"}});
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(status.message(), Path("folder") + ": is a directory, not a file");
  EXPECT_EQ(Read("a.tir"), "old");
  // One file named twice, also as another spelling of its path.
  status = WriteFilesAtomically({{Path("a.tir"), "1"}, {dir_ + "/./a.tir", "2"}});
  EXPECT_EQ(status.code(), StatusCode::kInvalidInput);
  EXPECT_EQ(status.message(), dir_ + "/./a.tir: named for two outputs");
  EXPECT_EQ(Read("a.tir"), "old");
  EXPECT_EQ(Names(), (std::vector<std::string>{"a.tir", "folder"}));
}

TEST_F(FileIoTest, AMappedFileShortenedWhileReadIsAFailedCopyNotACrash) {
  // 2 MiB: mapped (FileText maps files of 1 MiB or more). Shortened to 1 kB
  // by "another process", its rows past the new end are refused by Copy;
  // reading them through the mapping would raise SIGBUS.
  const std::string path = Path("big.csv");
  ASSERT_TRUE(WriteFileAtomically(path, std::string(size_t{2} << 20, '1')).ok());
  FileText file;
  ASSERT_TRUE(file.Open(path).ok());
  ASSERT_TRUE(file.mapped());
  char bytes[100];
  ASSERT_TRUE(file.Copy(1 << 20, sizeof(bytes), bytes));
  EXPECT_EQ(std::string(bytes, sizeof(bytes)), std::string(sizeof(bytes), '1'));
  ASSERT_EQ(truncate(path.c_str(), 1024), 0);
  EXPECT_FALSE(file.Copy(1 << 20, sizeof(bytes), bytes));
  EXPECT_FALSE(file.Copy(1000, sizeof(bytes), bytes));  // crosses the new end
  EXPECT_TRUE(file.Copy(0, sizeof(bytes), bytes));
}

}  // namespace
}  // namespace tirefit
