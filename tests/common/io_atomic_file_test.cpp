#include "common/io/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace mpsfsi {
namespace {

namespace fs = std::filesystem;

// A fresh, empty scratch directory per test.
fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("mpsfsi_io_atomic_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::size_t entries(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicFile, WritesExactContentAndLeavesNoTemporary) {
  const fs::path d = scratch("exact");
  std::string content = "line 1\n";
  content += std::string("\0binary\xff", 8);  // embedded NUL and a high byte survive
  write_file_atomic(d / "x.txt", content);
  EXPECT_EQ(slurp(d / "x.txt"), content);
  EXPECT_EQ(entries(d), 1u);  // only x.txt: the temporary was renamed, not copied
  fs::remove_all(d);
}

TEST(AtomicFile, ReplacesAnExistingFile) {
  const fs::path d = scratch("replace");
  write_file_atomic(d / "x.txt", "a much longer first version\n");
  write_file_atomic(d / "x.txt", "v2\n");
  EXPECT_EQ(slurp(d / "x.txt"), "v2\n");
  EXPECT_EQ(entries(d), 1u);
  fs::remove_all(d);
}

TEST(AtomicFile, MissingDirectoryThrowsIoErrorAndLeavesNoFile) {
  const fs::path d = scratch("missing");
  const fs::path f = d / "no_such_dir" / "x.vtu";
  try {
    write_file_atomic(f, "data");
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(f.string()), std::string::npos) << m;             // names the path
    EXPECT_NE(m.find("No such file or directory"), std::string::npos) << m;  // errno text
    EXPECT_NE(m.find("--out"), std::string::npos) << m;                // and a fix
    EXPECT_EQ(e.error_number(), ENOENT);
  }
  EXPECT_FALSE(fs::exists(d / "no_such_dir"));
  EXPECT_EQ(entries(d), 0u);
  fs::remove_all(d);
}

TEST(AtomicFile, ParentThatIsAFileThrowsIoError) {
  const fs::path d = scratch("notdir");
  write_file_atomic(d / "plain", "x");
  EXPECT_THROW(write_file_atomic(d / "plain" / "x.csv", "data"), IoError);
  EXPECT_EQ(entries(d), 1u);  // still only "plain"
  fs::remove_all(d);
}

TEST(AtomicFile, DirectoryThatRefusesWritesThrowsIoError) {
  // sysfs refuses new files even for root (where permission bits do not stop
  // writes), so this covers CI containers that run as root.
  const fs::path sys = "/sys";
  if (!fs::is_directory(sys)) GTEST_SKIP() << "no /sys on this machine";
  const fs::path f = sys / "mpsfsi_io_test.json";
  try {
    write_file_atomic(f, "{}");
    fs::remove(f);
    GTEST_SKIP() << "/sys accepted a new file here; nothing refuses writes";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(f));
}

TEST(AtomicFile, ReadOnlyDirectoryThrowsIoErrorAndLeavesNoFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "running as root: permission bits do not stop root from writing";
  const fs::path d = scratch("readonly");
  const fs::path ro = d / "ro";
  fs::create_directories(ro);
  ::chmod(ro.c_str(), 0555);
  try {
    write_file_atomic(ro / "x.json", "{}");
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_EQ(e.error_number(), EACCES);
    EXPECT_NE(std::string(e.what()).find("permission"), std::string::npos) << e.what();
  }
  EXPECT_EQ(entries(ro), 0u);
  ::chmod(ro.c_str(), 0755);
  fs::remove_all(d);
}

TEST(AtomicFile, MessageNamesPathReasonAndFix) {
  const IoError e("out/x.vtu", "write", ENOSPC);
  EXPECT_STREQ(e.what(),
               "cannot write 'out/x.vtu': No space left on device; free disk space or choose another --out");
}

TEST(AtomicFile, WithWriterRenamesTheWritersFile) {
  const fs::path d = scratch("with");
  fs::path seen;
  write_file_atomic_with(d / "y.vtu", [&](const fs::path& tmp) {
    seen = tmp;
    std::ofstream(tmp) << "written by a library\n";
  });
  EXPECT_EQ(slurp(d / "y.vtu"), "written by a library\n");
  EXPECT_EQ(seen.parent_path(), d);  // same directory, so the rename is atomic
  EXPECT_NE(seen.filename(), fs::path("y.vtu"));
  EXPECT_EQ(entries(d), 1u);
  fs::remove_all(d);
}

TEST(AtomicFile, WithWriterThatFailsLeavesNothing) {
  const fs::path d = scratch("withfail");
  write_file_atomic(d / "y.vtu", "old\n");
  EXPECT_THROW(write_file_atomic_with(d / "y.vtu",
                                      [](const fs::path& tmp) {
                                        std::ofstream(tmp) << "half";
                                        throw std::runtime_error("encoder failed");
                                      }),
               IoError);
  EXPECT_EQ(slurp(d / "y.vtu"), "old\n");  // the old content survives
  EXPECT_EQ(entries(d), 1u);               // and the temporary is gone
  // A writer that writes nothing is a failure too.
  EXPECT_THROW(write_file_atomic_with(d / "z.vtu", [](const fs::path&) {}), IoError);
  EXPECT_FALSE(fs::exists(d / "z.vtu"));
  EXPECT_EQ(entries(d), 1u);
  fs::remove_all(d);
}

TEST(AtomicFile, EnsureDirectoryCreatesParentsAndRejectsFiles) {
  const fs::path d = scratch("ensure");
  ensure_directory(d / "a" / "b");
  EXPECT_TRUE(fs::is_directory(d / "a" / "b"));
  ensure_directory(d / "a" / "b");  // idempotent
  write_file_atomic(d / "f", "x");
  EXPECT_THROW(ensure_directory(d / "f"), IoError);
  fs::remove_all(d);
}

}  // namespace
}  // namespace mpsfsi
