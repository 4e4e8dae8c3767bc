#pragma once
/// What the harness shares with the command line: the one-line user-facing error, and the
/// command line as typed (recorded in manifests and reports).

#include <stdexcept>
#include <string>

namespace kinsim::harness {

/// A user-facing failure: main prints "kinsim: <what>" and exits 1.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The command line as typed, recorded in manifests.
const std::string& command_line();
void set_command_line(int argc, char** argv);

}  // namespace kinsim::harness
