#pragma once
// The one error contract of every `culture` command: what went wrong decides the exit status,
// and only this file maps one to the other (README "Exit status").
//
//   0  success
//   1  Fault::Input     the input is wrong: a culture with errors, a culture that cannot be
//                       studied, a damaged, foreign or mismatched results store
//   2  Fault::Usage     the command line is wrong: an unknown option or name, a value out of
//                       range, options that contradict or do nothing together
//      Fault::Io        the system refused: a file that cannot be read or written ("cannot
//                       write" is always 2), a full disk, threads that cannot be created
//   3  Fault::Internal  a bug: an exception nobody expected
//
// Libraries throw base::Error with its fault; the driver prints "culture CMD: error: MESSAGE"
// and exits with exit_status(fault).

#include <cstdint>
#include <stdexcept>
#include <string>

namespace culture::base {

enum class Fault : std::uint8_t { Input, Usage, Io, Internal };

constexpr int exit_status(Fault fault) {
    switch (fault) {
    case Fault::Input:
        return 1;
    case Fault::Usage:
    case Fault::Io:
        return 2;
    case Fault::Internal:
        return 3;
    }
    return 3;
}

class Error : public std::runtime_error {
  public:
    Error(Fault fault, const std::string& message) : std::runtime_error(message), fault_(fault) {}
    Fault fault() const { return fault_; }
    int exit_status() const { return base::exit_status(fault_); }

  private:
    Fault fault_;
};

// Shorthands for the throw sites.
struct UsageError : Error {
    explicit UsageError(const std::string& message) : Error(Fault::Usage, message) {}
};
struct InputError : Error {
    explicit InputError(const std::string& message) : Error(Fault::Input, message) {}
};
struct IoError : Error {
    explicit IoError(const std::string& message) : Error(Fault::Io, message) {}
};

} // namespace culture::base
