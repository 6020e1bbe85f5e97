#pragma once
// The one error type of the pipeline. Every layer that can fail on user input or
// on the state of a run throws it; the CLI prints what() and exits with exitCode().
#include <stdexcept>
#include <string>

namespace fracture {

enum class ErrorKind {
  Input = 2,      // bad scene, mesh or option: the user must change the input
  Unstable = 3,   // the stability monitor stopped the run
  Output = 4,     // an output could not be written (unwritable folder, full disk)
  Budget = 5,     // a resource budget was reached
  Interrupted = 6 // SIGINT/SIGTERM
};

class Error : public std::runtime_error {
public:
  Error(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  ErrorKind kind() const { return kind_; }
  int exitCode() const { return static_cast<int>(kind_); }

private:
  ErrorKind kind_;
};

inline Error inputError(const std::string& message) { return Error(ErrorKind::Input, message); }

}  // namespace fracture
