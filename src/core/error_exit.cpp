// report_error: user and environment errors (input, I/O, memory, numerical stop, signal) are
// named as such; only an unexpected exception is an internal error.
#include "core/error_exit.hpp"

#include "core/error.hpp"
#include "core/exit_codes.hpp"

#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <ios>
#include <new>

namespace shockfrac::core {
namespace {

ErrorReport print(const char* kind, const std::string& message, int code) {
  return {code, kind, message};
}

// "cannot create directories 'a/b': Permission denied" from std::filesystem's own wording.
std::string describe(const std::filesystem::filesystem_error& e) {
  std::string operation = e.what();
  const auto colon = operation.find(": ");
  if (operation.starts_with("filesystem error") && colon != std::string::npos)
    operation = operation.substr(colon + 2);
  operation = operation.substr(0, operation.find(':'));
  std::string paths;
  for (const auto* p : {&e.path1(), &e.path2()})
    if (!p->empty()) paths += fmt::format("{}'{}'", paths.empty() ? "" : " -> ", p->string());
  return fmt::format("{} {}: {}", operation, paths, e.code().message());
}

} // namespace

ErrorReport describe_error(std::exception_ptr error) {
  try {
    std::rethrow_exception(error);
  } catch (const Interrupted& e) {
    return print("interrupted", e.what(), exit_code::interrupted(e.signal()));
  } catch (const NumericalError& e) {
    return print("error", e.what(), exit_code::numerical_stop);
  } catch (const EnvironmentError& e) {
    return print("error", e.what(), exit_code::io_error);
  } catch (const Error& e) {
    return print("error", e.what(), exit_code::input_error);
  } catch (const std::filesystem::filesystem_error& e) {
    return print("error", describe(e), exit_code::io_error);
  } catch (const std::ios_base::failure& e) {
    return print("error", fmt::format("reading or writing a file failed: {}", e.what()),
                 exit_code::io_error);
  } catch (const std::bad_alloc&) {
    return print("error", "out of memory (a larger allocation than the memory left)",
                 exit_code::io_error);
  } catch (const std::exception& e) {
    return print("internal error", e.what(), exit_code::internal_error);
  } catch (...) {
    return print("internal error", "an unknown exception", exit_code::internal_error);
  }
}

int report_error(std::exception_ptr error) {
  const ErrorReport r = describe_error(error);
  std::fprintf(stderr, "shockfrac: %s: %s\n", r.kind.c_str(), r.message.c_str());
  return r.code;
}

} // namespace shockfrac::core
