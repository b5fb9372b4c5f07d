// Typed errors and the one table of exit codes (docs/exit-codes.md repeats it).
#pragma once
#include <stdexcept>
#include <string>

namespace gw {

// Exit codes of every greenwater executable. Keep docs/exit-codes.md in step.
enum class Exit : int {
  ok = 0,
  usage = 2,        // bad command line (unknown option, missing argument)
  bad_input = 3,    // case/ship/scenario file: missing or unknown key, value out of range
  bad_file = 4,     // HDF5/mesh file unreadable, corrupt, wrong schema or version, broken mesh
  numerical = 5,    // a solver failed (singular matrix, CFL limit not met, NaN)
  io = 6,           // cannot write output (permissions, disk full)
  internal = 70,    // a bug: an invariant of the code itself failed
};

class Error : public std::runtime_error {
 public:
  Error(Exit code, const std::string& msg) : std::runtime_error(msg), code_(code) {}
  Exit code() const noexcept { return code_; }

 private:
  Exit code_;
};

// A value in an input file or on the command line is missing, unknown or out of range.
// Message: "<file>: <field>: <what was expected>".
class BadInput : public Error {
 public:
  BadInput(const std::string& file, const std::string& field, const std::string& expected)
      : Error(Exit::bad_input, file + ": " + field + ": " + expected), file_(file), field_(field) {}
  const std::string& file() const noexcept { return file_; }
  const std::string& field() const noexcept { return field_; }

 private:
  std::string file_, field_;
};

// A data file (HDF5, mesh) is unreadable, corrupt, of the wrong schema/version or broken.
// rebuild names the make target that regenerates it, when there is one.
class BadFile : public Error {
 public:
  BadFile(const std::string& file, const std::string& what, const std::string& rebuild = "")
      : Error(Exit::bad_file,
              file + ": " + what + (rebuild.empty() ? "" : " (rebuild it with `" + rebuild + "`)")) {}
};

class NumericalFailure : public Error {
 public:
  explicit NumericalFailure(const std::string& msg) : Error(Exit::numerical, msg) {}
};

class IoError : public Error {
 public:
  IoError(const std::string& file, const std::string& what) : Error(Exit::io, file + ": " + what) {}
};

class InternalError : public Error {
 public:
  explicit InternalError(const std::string& msg) : Error(Exit::internal, "internal error: " + msg) {}
};

}  // namespace gw
