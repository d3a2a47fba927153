// Error types: InputError for bad user input (names key, value, expectation), IOError and
// OutOfMemory for a file system or memory that cannot serve the run, NumericalError for a
// simulation that went non-finite or left the EOS's admissible range, Interrupted for a run stopped
// by a signal.
#pragma once

#include <stdexcept>
#include <string>

namespace shockfrac {

/// Base of every error shockfrac throws on purpose.
class Error : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// A case file, trace or command-line value that is not what was expected.
class InputError : public Error {
public:
  using Error::Error;
};

/// An option value a module's validate() refuses: `key` is its case-file path
/// ("solid.material.nu"), `message` what was expected; io adds the file and line.
class OptionError : public InputError {
public:
  OptionError(const std::string& key, const std::string& message)
      : InputError(key + ": " + message), key_(key), message_(message) {}
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }

private:
  std::string key_, message_;
};

/// A state that is non-finite or outside the admissible range (rho <= 0, p + p_inf <= 0, ...).
class NumericalError : public Error {
public:
  using Error::Error;
};

/// The machine's fault, not the case's: a file system or memory that cannot serve the run.
class EnvironmentError : public Error {
public:
  using Error::Error;
};

/// A file or folder that could not be read, written, created or renamed (names path and operation).
class IOError : public EnvironmentError {
public:
  using EnvironmentError::EnvironmentError;
};

/// Not enough memory for a case: refused by the preflight, or an allocation that failed anyway.
class OutOfMemory : public EnvironmentError {
public:
  using EnvironmentError::EnvironmentError;
};

/// A run stopped by SIGINT or SIGTERM (its outputs and a summary with status interrupted kept).
class Interrupted : public Error {
public:
  Interrupted(const std::string& message, int signal) : Error(message), signal_(signal) {}
  int signal() const { return signal_; }

private:
  int signal_;
};

} // namespace shockfrac
