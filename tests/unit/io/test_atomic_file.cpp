// I/O failures are IOErrors naming the path and the operation (issue 19), and the previous
// complete file survives a failed rewrite.
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "support/temp_dir.hpp"

#include <fstream>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sstream>

using namespace shockfrac;
namespace fs = std::filesystem;
using testing::HasSubstr;

namespace {
std::string io_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const IOError& e) {
    return e.what();
  }
  return "no IOError";
}
} // namespace

TEST(AtomicFile, FolderUnderARegularFileIsAnIOError) {
  // Root ignores permission bits, so the unwritable folder lies under a regular file.
  const fs::path dir = test::scratch_dir("atomic_io");
  fs::create_directories(dir);
  std::ofstream(dir / "plain") << "x";
  const auto e = io_error_of([&] { io::write_text_atomically(dir / "plain/out/a.txt", "a"); });
  EXPECT_THAT(e, HasSubstr("cannot create the folder"));
  EXPECT_THAT(e, HasSubstr((dir / "plain/out").string()));
}

TEST(AtomicFile, FullDiskIsAnIOErrorAndKeepsThePreviousFile) {
  const fs::path dir = test::scratch_dir("atomic_full");
  fs::create_directories(dir);
  io::write_text_atomically(dir / "kept.txt", "complete");
  // Writes to /dev/full fail with ENOSPC: a symlink as the .partial sends them there.
  fs::remove(dir / "kept.txt.partial");
  fs::create_symlink("/dev/full", dir / "kept.txt.partial");
  const auto e =
      io_error_of([&] { io::write_text_atomically(dir / "kept.txt", std::string(1 << 16, 'x')); });
  EXPECT_THAT(e, HasSubstr("writing '" + (dir / "kept.txt.partial").string() + "' failed"));
  EXPECT_THAT(e, HasSubstr("No space left on device"));
  std::stringstream kept;
  kept << std::ifstream(dir / "kept.txt").rdbuf();
  EXPECT_EQ(kept.str(), "complete");
}
