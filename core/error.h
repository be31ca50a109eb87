// diffloc: error types shared by every reader and command.
#pragma once

#include <stdexcept>
#include <string>

namespace diffloc {

// Thrown by every reader (mesh, scenario, observations, poses) and by option validation when the
// input is wrong: a missing or malformed file, a NaN, a parameter out of range. The message names
// the file (and line or key where there is one) and what is wrong. The command line maps it to
// exit code 2; any other exception is an internal error (exit code 1).
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// For the `IsValid(std::string* error)` of every options struct: stores `why` in *error (when
// error is not null) and returns false.
inline bool InvalidBecause(std::string* error, const std::string& why) {
  if (error) *error = why;
  return false;
}

}  // namespace diffloc
