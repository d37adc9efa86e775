#pragma once
// One exception type for bad input. The message is complete on its own: it names the
// file or command, the keyword, the value given and what is allowed, so the host only
// has to print it (OpenFOAM FatalError, LIGGGHTS error->all) and stop.
#include <stdexcept>
#include <string>

namespace soilcfd {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A fault met during the run (grains lost, say), found on every rank alike: the message
// is complete on its own and names what was seen and what to do.
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace soilcfd
