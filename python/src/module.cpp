// PYBIND11_MODULE(_culture): the compiled half of the `culture` package. Each part of the API is
// bound in its own file (bindings.h lists them); culture/__init__.py is the documented front.

#include "bindings.h"
#include "culture/dialogue/strategy.h"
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
    m.def("strategies", &culture::dialogue::strategy_names,
          "The strategy names, built-ins first (as `culture play --strategy` takes them).");
    m.def("strategy_description", &culture::dialogue::strategy_description, py::arg("name"),
          "One line on what a strategy does.");
}
