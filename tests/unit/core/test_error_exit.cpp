// Exit codes (docs/user-guide.md 7): input 1, internal 2, I/O and memory 3, numerical stop 4,
// signals 128 + N; the machine's faults are never reported as internal errors.
#include "core/error.hpp"
#include "core/error_exit.hpp"

#include <csignal>
#include <filesystem>
#include <gtest/gtest.h>
#include <new>
#include <stdexcept>
#include <system_error>

using namespace shockfrac;

namespace {
template <class E>
core::ErrorReport report(const E& e) {
  return core::describe_error(std::make_exception_ptr(e));
}
} // namespace

TEST(ErrorExit, EachKindHasItsCode) {
  EXPECT_EQ(report(InputError("fluid.grid.h: ...")).code, 1);
  EXPECT_EQ(report(Error("3 of 5 runs failed")).code, 1);
  EXPECT_EQ(report(std::logic_error("bug")).code, 2);
  EXPECT_EQ(report(std::logic_error("bug")).kind, "internal error");
  EXPECT_EQ(report(IOError("cannot open 'x' for writing")).code, 3);
  EXPECT_EQ(report(OutOfMemory("the case needs ...")).code, 3);
  EXPECT_EQ(report(std::bad_alloc()).code, 3);
  EXPECT_EQ(report(NumericalError("rho < 0 at ...")).code, 4);
  EXPECT_EQ(report(Interrupted("SIGINT received", SIGINT)).code, 130);
  EXPECT_EQ(report(Interrupted("SIGTERM received", SIGTERM)).code, 143);
}

TEST(ErrorExit, FileSystemErrorsNameOperationAndPath) {
  const std::filesystem::filesystem_error e("cannot create directories", "/proc/forbidden/out",
                                            std::make_error_code(std::errc::permission_denied));
  const auto r = report(e);
  EXPECT_EQ(r.code, 3);
  EXPECT_EQ(r.kind, "error");
  EXPECT_NE(r.message.find("cannot create directories '/proc/forbidden/out'"), std::string::npos)
      << r.message;
  EXPECT_NE(r.message.find("ermission denied"), std::string::npos) << r.message;
}
