#pragma once
// Typed errors, each mapped to one of the exit codes of DESIGN.md by the tele3d command.
#include <stdexcept>
#include <string>

namespace t3d {

enum ExitCode : int { kExitOk = 0, kExitInternal = 1, kExitUsage = 2, kExitBadInput = 3 };

// Bad or inconsistent input data (exit code 3). The message names the file and the problem.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& path, const std::string& problem)
      : std::runtime_error(path.empty() ? problem : path + ": " + problem), path_(path) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Invalid options or parameters given by the user (exit code 2).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A failure of a device backend (CUDA error, backend not built); internal error (exit code 1).
class DeviceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The CUDA backend was asked for where it cannot run (built without CUDA, no GPU present): the
// option cannot be honoured, so the command line reports it as a usage error (exit code 2).
class BackendUnavailableError : public DeviceError {
 public:
  using DeviceError::DeviceError;
};

}  // namespace t3d
