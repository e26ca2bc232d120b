// Output files (sky/model/output_file.h): only regular files are replaced, writability is tried
// by creating a file, the target appears whole or not at all, killed writers' temporaries are
// removed by the next successful write and live writers' are not.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "sky/model/output_file.h"

namespace sky::model {
namespace {

namespace fs = std::filesystem;

class OutputFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sky-output-" + std::to_string(::getpid()) + "-" +
                                        std::to_string(std::random_device{}()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(dir_, fs::perms::owner_all, ec);
    fs::remove_all(dir_, ec);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string checkError(const std::string& p) const {
    try {
      checkOutputPath("--out", p);
    } catch (const std::invalid_argument& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
      EXPECT_EQ(m.find("filesystem error"), std::string::npos) << m;
      return m;
    }
    return "ACCEPTED";
  }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  static std::string read(const std::string& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  fs::path dir_;
};

TEST_F(OutputFileTest, OnlyRegularFilesAreReplaced) {
  EXPECT_EQ(checkError(path("new.exr")), "ACCEPTED");
  EXPECT_TRUE(entries().empty());  // the trial file is gone
  std::ofstream(path("old.exr")) << "old";
  EXPECT_EQ(checkError(path("old.exr")), "ACCEPTED");
  EXPECT_EQ(checkError("/dev/null"),
            "--out /dev/null: is not a regular file (a device, FIFO or socket): only regular files are replaced");
  fs::create_symlink(path("old.exr"), path("link.exr"));
  EXPECT_EQ(checkError(path("link.exr")),
            "--out " + path("link.exr") + ": is a symbolic link: only regular files are replaced (name its target)");
  fs::create_directory(path("d.exr"));
  EXPECT_EQ(checkError(path("d.exr")), "--out " + path("d.exr") + ": is a directory, not a file");
  EXPECT_EQ(checkError(path("") + "/"), "--out " + path("") + "/: names a directory, not a file");
  ASSERT_EQ(::mkfifo(path("fifo.exr").c_str(), 0644), 0);
  EXPECT_NE(checkError(path("fifo.exr")).find("is not a regular file"), std::string::npos);
  std::ofstream(path("ro.exr")) << "keep";
  fs::permissions(path("ro.exr"), fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  EXPECT_EQ(checkError(path("ro.exr")), "--out " + path("ro.exr") + ": is read-only: not replaced");
  EXPECT_EQ(checkError(path("missing/x.exr")), "--out " + path("missing/x.exr") + ": directory " + path("missing") +
                                                   " does not exist");
  EXPECT_EQ(checkError(path("old.exr/x.exr")), "--out " + path("old.exr/x.exr") + ": cannot be written (Not a directory)");
  // As root access(W_OK) passes on /proc; creating a file there does not.
  EXPECT_EQ(checkError("/proc/x.exr"), "--out /proc/x.exr: cannot create a file in /proc (No such file or directory)");
  EXPECT_NE(checkError("/proc/self/status").find("--out /proc/self/status: "), std::string::npos);
  EXPECT_EQ(checkError(""), "--out '': needs a file name");
  // Nothing above was touched.
  EXPECT_EQ(read(path("old.exr")), "old");
  EXPECT_EQ(read(path("ro.exr")), "keep");
  EXPECT_TRUE(fs::is_symlink(path("link.exr")));
}

TEST_F(OutputFileTest, TwoOutputsNamingOneFileAreAnError) {
  fs::create_directory(path("sub"));
  EXPECT_NO_THROW(checkDistinctOutputs({{"--out", path("a.exr")}, {"--stats", path("a.json")}}));
  try {
    checkDistinctOutputs({{"--stats", path("x.exr")}, {"--out", path("sub/../x.exr")}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "--stats " + path("x.exr") + " and --out " + path("sub/../x.exr") + " name the same file");
  }
}

TEST_F(OutputFileTest, CommitReplacesKeepingTheModeAndUncommittedLeavesNothing) {
  std::ofstream(path("a.csv")) << "old";
  fs::permissions(path("a.csv"), fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  {
    OutputFile f("--out", path("a.csv"));
    f.write("new");
    EXPECT_EQ(read(path("a.csv")), "old");  // not yet
    f.commit();
  }
  EXPECT_EQ(read(path("a.csv")), "new");
  EXPECT_EQ(fs::status(path("a.csv")).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  {
    OutputFile f("--out", path("b.csv"));
    f.write("half");
  }  // an exception before commit: the destructor removes the temporary
  EXPECT_EQ(entries(), std::vector<std::string>{"a.csv"});
}

TEST_F(OutputFileTest, StaleTemporariesGoAndLiveOnesStay) {
  // A killed writer's temporary (no lock held), one of another target, one a live writer holds.
  const std::string stale = path(".sky-tmp-999999.0-out.exr"), other = path(".sky-tmp-999999.1-other.exr");
  const std::string live = path(".sky-tmp-999998.0-out.exr");
  std::ofstream(stale) << "partial";
  std::ofstream(other) << "partial";
  std::ofstream(live) << "writing";
  const int fd = ::open(live.c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);  // another open file description: as another process's
  writeOutputFile("--out", path("out.exr"), "done");
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(other));
  EXPECT_TRUE(fs::exists(live));
  ::close(fd);
  writeOutputFile("--out", path("out.exr"), "again");
  EXPECT_FALSE(fs::exists(live));
  EXPECT_EQ(read(path("out.exr")), "again");
}

TEST_F(OutputFileTest, TheTargetIsCheckedAgainAtCommit) {
  // /dev/full (which made `sky-ref slab --out /dev/full` exit 0) is refused up front.
  EXPECT_NE(checkError("/dev/full").find("is not a regular file"), std::string::npos);
  // A directory that appeared at the target while the work ran is not renamed over.
  OutputFile f("--out", path("late.exr"));
  f.write("x");
  fs::create_directory(path("late.exr"));
  try {
    f.commit();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "--out " + path("late.exr") + ": is a directory, not a file");
  }
}

}  // namespace
}  // namespace sky::model
