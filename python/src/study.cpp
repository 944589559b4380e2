// culture._culture.run_study: `culture study random|culture|tournament` from Python, on the same
// engine (study::run_study), its options read from keyword arguments and checked by the same
// study::validate. The GIL is released while it runs; progress and Ctrl-C come through the
// runner's progress hook (progress.h).

#include "culture/study/study.h"

#include "bindings.h"
#include "progress.h"

#include <fmt/format.h>
#include <pybind11/stl.h>

namespace culture::python {

namespace {

study::Kind kind_of(const std::string& name) {
    if (name == "random") {
        return study::Kind::Random;
    }
    if (name == "culture") {
        return study::Kind::Culture;
    }
    if (name == "tournament") {
        return study::Kind::Tournament;
    }
    throw py::value_error(
        fmt::format("kind: '{}' is not a study kind (random, culture, tournament)", name));
}

// The options of `culture study KIND` from keyword arguments named as the options are (without
// the dashes, `-` as `_`); an unknown name is an error naming the known ones.
study::StudyOptions options_of(study::Kind kind, const py::dict& given) {
    study::StudyOptions o;
    o.kind = kind;
    o.trials = kind == study::Kind::Random ? 1900 : 1; // the CLI's defaults
    o.quiet = true; // no progress bar on stderr: culture.study() reports progress itself
    for (auto [key, value] : given) {
        const std::string name = py::str(key);
        if (value.is_none()) {
            continue;
        }
        if (name == "out") {
            o.out = py::str(value);
        } else if (name == "seed") {
            o.seed = value.cast<std::uint64_t>();
        } else if (name == "trials") {
            o.trials = value.cast<std::int64_t>();
        } else if (name == "agents") {
            o.agents = value.cast<std::int64_t>();
        } else if (name == "budgets") {
            o.budgets = py::str(value);
        } else if (name == "strategies") {
            o.strategies = value.cast<std::vector<std::string>>();
        } else if (name == "threads") {
            o.threads = value.cast<unsigned>();
        } else if (name == "shard") {
            o.shard = py::str(value);
        } else if (name == "resume") {
            o.resume = value.cast<bool>();
        } else if (name == "unrestricted") {
            o.unrestricted = value.cast<bool>();
        } else if (name == "convention") {
            const std::string c = py::str(value);
            if (c != "authors" && c != "paper") {
                throw py::value_error(fmt::format("convention: '{}' (authors, paper)", c));
            }
            o.convention = c == "paper" ? random::Convention::Paper : random::Convention::Authors;
        } else if (name == "arguments") {
            o.arguments = value.cast<std::int64_t>();
        } else if (name == "attacks") {
            o.attacks = value.cast<std::int64_t>();
        } else if (name == "y1") {
            o.y1 = value.cast<double>();
        } else if (name == "y2") {
            o.y2 = value.cast<double>();
        } else if (name == "budget") {
            o.budget = py::str(value);
        } else if (name == "budget_pro") {
            o.budget_pro = py::str(value);
        } else if (name == "budget_opp") {
            o.budget_opp = py::str(value);
        } else {
            throw py::type_error(fmt::format(
                "study() got an unexpected option '{}' (options: out, seed, trials, agents, "
                "budgets, strategies, threads, shard, resume, unrestricted, convention, "
                "arguments, attacks, y1, y2, budget, budget_pro, budget_opp)",
                name));
        }
    }
    return o;
}

std::pair<std::int64_t, std::int64_t> run(const std::string& kind_name,
                                          const std::optional<CulturePtr>& culture,
                                          const py::dict& given, const py::object& progress) {
    study::StudyOptions o = options_of(kind_of(kind_name), given);
    const model::Culture* model = nullptr;
    if (o.kind != study::Kind::Random) {
        if (!culture || !*culture) {
            throw py::value_error(fmt::format("a {} study needs culture=", kind_name));
        }
        model = &(*culture)->model();
        o.culture_file = model->source_path;
    }
    if (auto problem = study::validate(o)) {
        throw py::value_error(*problem);
    }
    if (model != nullptr) {
        if (auto problem = study::check_culture(*model, o.culture_file)) {
            throw py::value_error(*problem);
        }
    }
    PythonProgress reporter(progress);
    o.progress = reporter.hook();
    int status = 0;
    std::exception_ptr failure;
    {
        py::gil_scoped_release unlocked;
        try {
            status = study::run_study(o, model);
        } catch (...) {
            failure = std::current_exception(); // raised with the GIL held: StoreError etc.
        }
    }
    if (failure) {
        std::rethrow_exception(failure);
    }
    reporter.rethrow_if_raised(); // KeyboardInterrupt: the store is whole and resumable
    if (status != 0) {
        throw std::runtime_error("the study failed (its error is on stderr)");
    }
    const auto [begin, end] = study::shard_range(o.trials, o.shard_index, o.shard_count);
    return {begin, end};
}

} // namespace

void bind_study(py::module_& m) {
    m.def("run_study", &run, py::arg("kind"), py::arg("culture"), py::arg("options"),
          py::arg("progress") = py::none(),
          "Runs `culture study KIND` with these options into options['out']; returns the "
          "shard's trials (begin, end). progress(done, total): the trials this run computes, "
          "at most ten times a second; what it raises (and Ctrl-C) stops the run, the trials "
          "done committed.");
}

} // namespace culture::python
