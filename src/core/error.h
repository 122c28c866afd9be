// Relievo's error hierarchy: every failure the user can cause or meet is one of these, caught once in
// each main and turned into a one-line message and a documented exit code.
#pragma once

#include <stdexcept>
#include <string>

#include "core/printable.h"

namespace relievo {

/// Exit codes of every Relievo program.
enum ExitCode : int {
  kExitSuccess = 0,
  kExitUsage = 1,     ///< bad command line
  kExitBadInput = 2,  ///< missing, garbled or unusable input
  kExitFailure = 3,   ///< anything else: I/O, geometry, GL
};

/// Base of all Relievo errors. what() is one line, suitable for stderr as is: the message goes through
/// printable(), so bytes quoted from an input (a file name, a token) cannot break the line or act on
/// the terminal.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(printable(message)) {}
  explicit Error(const char* message) : Error(std::string(message)) {}
  /// The process exit code this error maps to.
  virtual int exit_code() const noexcept { return kExitFailure; }
};

/// The command line itself is wrong (unknown option, bad value syntax).
class UsageError : public Error {
 public:
  using Error::Error;
  int exit_code() const noexcept override { return kExitUsage; }
};

/// An input file or value is missing, garbled or unusable: "<file>: <reason>".
class InputError : public Error {
 public:
  using Error::Error;
  InputError(const std::string& path, const std::string& reason) : Error(path + ": " + reason) {}
  int exit_code() const noexcept override { return kExitBadInput; }
};

/// Checks that a parameter lies in [lo, hi] (NaN never does).
/// @throws InputError "<name> must lie in [lo, hi], got <value>"
inline void check_range(float value, float lo, float hi, const std::string& name) {
  if (!(value >= lo && value <= hi))
    throw InputError(name + " must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                     std::to_string(value));
}

/// Reading or writing a file failed for a reason other than its content (permissions, disk full).
class IoError : public Error {
 public:
  using Error::Error;
  IoError(const std::string& path, const std::string& reason) : Error(path + ": " + reason) {}
};

/// A geometric computation could not produce a valid result.
class GeometryError : public Error {
 public:
  using Error::Error;
};

/// OpenGL, EGL or GLFW failed (context creation, shader compilation, framebuffer).
class GlError : public Error {
 public:
  using Error::Error;
};

}  // namespace relievo
