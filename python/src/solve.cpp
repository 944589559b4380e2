// culture._culture.solve: the argumentation engine behind `culture solve`, over an edge list.
// Arguments are 0..n-1 (NumPy's indices; `culture solve` and i23 files count from 1). The
// package's culture.solve() (culture/_solve.py) adds networkx graphs and the result type.

#include "culture/argu/solve.h"

#include "bindings.h"
#include "culture/argu/task.h"

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

namespace culture::python {

namespace {

py::array_t<std::uint32_t> extension_array(const argu::Extension& e) {
    return py::array_t<std::uint32_t>(static_cast<py::ssize_t>(e.size()), e.data());
}

argu::Framework framework_of(std::int64_t n, const py::handle& edges) {
    if (n < 0 || static_cast<std::uint64_t>(n) > std::numeric_limits<std::uint32_t>::max()) {
        throw py::value_error(fmt::format("n_args: {} is not a number of arguments", n));
    }
    using Array = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;
    Array list = Array::ensure(edges);
    if (!list || (list.size() > 0 && (list.ndim() != 2 || list.shape(1) != 2))) {
        throw py::value_error("attacks: an (m, 2) array of (attacker, target) pairs");
    }
    std::vector<argu::Attack> attacks;
    attacks.reserve(static_cast<std::size_t>(list.size() / 2));
    const std::int64_t* cells = list.data();
    for (py::ssize_t i = 0; i + 1 < list.size(); i += 2) {
        const std::int64_t from = cells[i], to = cells[i + 1];
        if (from < 0 || from >= n || to < 0 || to >= n) {
            throw py::value_error(
                fmt::format("attacks[{}] = ({}, {}): arguments are 0..{}", i / 2, from, to, n - 1));
        }
        attacks.push_back({static_cast<argu::NodeId>(from), static_cast<argu::NodeId>(to)});
    }
    return argu::Framework(static_cast<std::uint32_t>(n), attacks);
}

py::object solve(std::int64_t n, const py::handle& edges, const std::string& task_name,
                 std::optional<std::int64_t> arg, std::optional<std::size_t> limit) {
    const std::optional<argu::Task> task = argu::parse_task(task_name);
    if (!task) {
        std::string names;
        for (argu::Task t : argu::supported_tasks()) {
            names += (names.empty() ? "" : ", ") + argu::task_name(t);
        }
        throw py::value_error(fmt::format("unknown task '{}' (tasks: {})", task_name, names));
    }
    const argu::Framework af = framework_of(n, edges);
    if (task->needs_argument()) {
        if (!arg) {
            throw py::value_error(fmt::format("{} needs an argument (arg=)", task_name));
        }
        if (*arg < 0 || *arg >= n) {
            throw py::value_error(fmt::format("arg: {} is not an argument (0..{})", *arg, n - 1));
        }
        argu::Decision d;
        {
            py::gil_scoped_release unlocked;
            d = argu::decide(af, *task, static_cast<argu::NodeId>(*arg));
        }
        py::object witness = py::none();
        if (d.witness) {
            witness = extension_array(*d.witness);
        }
        return py::make_tuple(d.accepted, witness);
    }
    if (task->mode == argu::Mode::SomeExtension) {
        std::optional<argu::Extension> e;
        {
            py::gil_scoped_release unlocked;
            e = argu::some_extension(af, task->semantics);
        }
        return e ? py::object(extension_array(*e)) : py::object(py::none());
    }
    std::vector<argu::Extension> all;
    {
        py::gil_scoped_release unlocked;
        argu::each_extension(af, task->semantics, [&](const argu::Extension& e) {
            all.push_back(e);
            return !limit || all.size() < *limit;
        });
    }
    py::list out;
    for (const argu::Extension& e : all) {
        out.append(extension_array(e));
    }
    return out;
}

} // namespace

void bind_solve(py::module_& m) {
    m.def("solve", &solve, py::arg("n_args"), py::arg("attacks"), py::arg("task"),
          py::arg("arg") = py::none(), py::arg("limit") = py::none(),
          "DC/DS: (accepted, witness or None); SE: an extension or None; EE: every extension. "
          "Extensions are ascending uint32 arrays of 0-based argument ids.");
    m.def(
        "tasks",
        [] {
            std::vector<std::string> names;
            for (argu::Task t : argu::supported_tasks()) {
                names.push_back(argu::task_name(t));
            }
            return names;
        },
        "The ICCMA tasks solve() takes, as `culture solve --problems` lists them.");
}

} // namespace culture::python
