#pragma once
// A study's progress hook (culture/study/runner.h) that reports to Python while the run holds no
// GIL: it takes the GIL at most every kProgressInterval (and for the first and the last unit),
// runs Python's signal handlers (Ctrl-C raises KeyboardInterrupt there) and calls the callable
// progress(done, total). Whatever either raises stops the run cleanly (the units finished are
// committed: `resume=True` completes the store) and is raised again by rethrow_if_raised() once
// the run has returned.

#include "culture/study/runner.h"

#include <chrono>
#include <exception>
#include <pybind11/pybind11.h>

namespace culture::python {

inline constexpr auto kProgressInterval = std::chrono::milliseconds(100);

class PythonProgress {
  public:
    // `callback`: a callable(done, total), or None for the signal handlers alone.
    explicit PythonProgress(pybind11::object callback) : callback_(std::move(callback)) {}
    // The hook; valid while this object lives. Called without the GIL.
    study::ProgressHook hook();
    // With the GIL held, after the run: raises what the callback or a signal handler raised.
    void rethrow_if_raised();

  private:
    pybind11::object callback_;
    std::chrono::steady_clock::time_point last_{};
    std::exception_ptr raised_;
};

} // namespace culture::python
