#pragma once
/// The kinds of failure of the DEM library that a caller acts on differently: bad input (fix the
/// file or option), a refused limit (a value that would size memory, time, threads or files
/// beyond run_limits.hpp and the like), an I/O failure (a file that cannot be opened, read or
/// written), an unstable run (overlap or non-finite state during the simulation). Catch the kind
/// (`catch (const auger::dem::InputError& e)`); what() is the message, which names file, line and
/// key as it did before the kinds existed. A stop on request is RunStopped (run_stop.hpp), not an
/// error; internal programming errors stay std::logic_error.
///
/// Each thrown error is also the std exception its site threw before (std::invalid_argument for
/// a checked value, std::runtime_error for a file reader's finding), so that existing
/// `catch (const std::invalid_argument&)` and `catch (const std::runtime_error&)` still hold. The
/// kinds are therefore tags beside that one std::exception base, not std exceptions themselves:
/// a second std::exception base would make `catch (const std::exception&)` miss them.
#include <stdexcept>
#include <string>

namespace auger::dem {

/// Every typed error of the library.
struct Error {
  virtual ~Error() = default;
  virtual const char* what() const noexcept = 0;
};
/// A scenario, sweep, calibration, STL, checkpoint or start-state file, or an option or argument,
/// says something wrong or impossible.
struct InputError : Error {};
/// An input value beyond a documented limit (run_limits.hpp, mesh and particle limits).
struct LimitError : InputError {};
/// A file or folder that cannot be opened, read, written or renamed (missing, a folder, no
/// permission, disk full).
struct IoError : Error {};
/// The simulation went unstable during a run: an overlap beyond the limit or non-finite state.
struct UnstableRun : Error {};

/// What a site throws: the kind over the std exception Std.
template <class Kind, class Std>
class Raised : public Std, public Kind {
 public:
  explicit Raised(const std::string& what) : Std(what) {}
  explicit Raised(const char* what) : Std(what) {}
  const char* what() const noexcept override { return Std::what(); }
};

/// The names the sites throw, with the std base they keep: BadInput<std::invalid_argument>(...).
template <class Std>
using BadInput = Raised<InputError, Std>;
template <class Std>
using OverLimit = Raised<LimitError, Std>;
using IoFailure = Raised<IoError, std::runtime_error>;
using Unstable = Raised<UnstableRun, std::runtime_error>;

/// For a reader that adds the file and line to a checked value's error `cause`: throws `what` as a
/// std::runtime_error (what the readers throw): a LimitError stays one, anything else (a checked
/// value's std::invalid_argument) becomes an InputError.
[[noreturn]] inline void rethrow_as_input(const std::exception& cause, const std::string& what) {
  if (dynamic_cast<const LimitError*>(&cause)) throw OverLimit<std::runtime_error>(what);
  throw BadInput<std::runtime_error>(what);
}

}  // namespace auger::dem
