// Error types. A CaseError always names where the bad input came from (file, line, key) and what
// was expected, so that the user can fix it without reading the source.
#pragma once

#include <stdexcept>
#include <string>

namespace dem {

/// Bad user input: the message is complete and ready to print.
class CaseError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// A failure at run time that is not the user's input (I/O, numerical blow-up).
class RunError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// A file that could not be written (a full disk, a file-size limit, a lost mount): the
/// message names the file and the system's reason. The run that meets it stops; the driver adds
/// what is intact.
class WriteError : public RunError {
  public:
    using RunError::RunError;
};

} // namespace dem
