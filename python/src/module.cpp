// PYBIND11_MODULE(_culture): the compiled half of the `culture` package. Each part of the API is
// bound in its own file (bindings.h lists them); culture/__init__.py is the documented front.

#include "bindings.h"
#include "culture/base/error.h"
#include "culture/dialogue/strategy.h"
#include "culture/results/store.h"
#include "culture/version.h"

#include <pybind11/stl.h>

PYBIND11_MODULE(_culture, m) {
    namespace py = pybind11;
    using namespace culture::python;
    m.doc() = "The compiled core of the culture package (use `import culture`).";
    m.attr("__version__") = culture::kVersion;
    bind_compile(m);
    py::class_<CultureHandle, CulturePtr> culture = bind_culture(m);
    bind_play_methods(culture);
    bind_play(m);
    bind_solve(m);
    bind_results(m);
    bind_study(m);
    bind_sim(m);
    // The library's errors by fault (results::StoreError has its own class, bind_results):
    // a usage error is a ValueError, an I/O fault an OSError, bad input a ValueError.
    py::register_exception_translator([](std::exception_ptr failure) {
        try {
            if (failure) {
                std::rethrow_exception(failure);
            }
        } catch (const culture::results::StoreError&) {
            throw;
        } catch (const culture::base::Error& e) {
            switch (e.fault()) {
            case culture::base::Fault::Io:
                PyErr_SetString(PyExc_OSError, e.what());
                return;
            case culture::base::Fault::Internal:
                PyErr_SetString(PyExc_RuntimeError, e.what());
                return;
            case culture::base::Fault::Input:
            case culture::base::Fault::Usage:
                PyErr_SetString(PyExc_ValueError, e.what());
                return;
            }
        }
    });
    m.def("strategies", &culture::dialogue::strategy_names,
          "The strategy names, built-ins first (as `culture play --strategy` takes them).");
    m.def("strategy_description", &culture::dialogue::strategy_description, py::arg("name"),
          "One line on what a strategy does.");
}
