#include "progress.h"

#include <utility>

namespace culture::python {

namespace py = pybind11;

study::ProgressHook PythonProgress::hook() {
    return [this](std::int64_t done, std::int64_t total) {
        const auto now = std::chrono::steady_clock::now();
        if (done != 0 && done != total && now - last_ < kProgressInterval) {
            return true; // the bounded rate: no GIL taken
        }
        last_ = now;
        const py::gil_scoped_acquire gil;
        try {
            if (PyErr_CheckSignals() != 0) {
                throw py::error_already_set(); // KeyboardInterrupt, from Ctrl-C
            }
            if (!callback_.is_none()) {
                callback_(done, total);
            }
            return true;
        } catch (...) {
            raised_ = std::current_exception();
            return false;
        }
    };
}

void PythonProgress::rethrow_if_raised() {
    if (raised_) {
        std::rethrow_exception(std::exchange(raised_, nullptr));
    }
}

} // namespace culture::python
