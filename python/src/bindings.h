#pragma once
// What the binding files of culture._culture share: the compiled culture as Python holds it, the
// agent object, and the conversions of Python arguments (agents, budgets, strategies) that every
// entry point reads the same way. Each bind_*() adds one part of the API to the module.

#include "culture/experiment/experiment.h"
#include "culture/model/culture.h"

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <string>
#include <vector>

namespace culture::python {

namespace py = pybind11;

// A compiled culture and what playing on it needs (the dialogue tables, strategies and a worker
// per motion), built on first use. Held by shared_ptr: agents and dialogues keep it alive. The
// engine cache is touched only with the GIL held; batch play releases the GIL after taking the
// (immutable) context and makes its own workers.
class CultureHandle {
  public:
    CultureHandle(model::Culture culture, std::vector<std::string> verifier_sources);
    CultureHandle(const CultureHandle&) = delete;
    CultureHandle& operator=(const CultureHandle&) = delete;

    const model::Culture& model() const { return culture_; }
    const std::vector<std::string>& verifier_sources() const { return sources_; }

    // The context of a motion (nullopt: the culture's first). Throws std::invalid_argument when
    // the culture has no such motion.
    const experiment::Context& context(std::optional<model::ArgumentId> motion);
    experiment::Worker& worker(std::optional<model::ArgumentId> motion);
    // A motion's name (empty or None: the first) as its id; ValueError naming the motions.
    std::optional<model::ArgumentId> motion_id(const std::optional<std::string>& name) const;

  private:
    struct Engine {
        std::unique_ptr<experiment::Context> context;
        std::unique_ptr<experiment::Worker> worker;
    };
    Engine& engine(std::optional<model::ArgumentId> motion);

    model::Culture culture_;
    std::vector<std::string> sources_;
    std::map<std::optional<model::ArgumentId>, Engine> engines_;
};
using CulturePtr = std::shared_ptr<CultureHandle>;

// An agent of a culture: its description read through the culture's feature names and domains.
struct AgentObject {
    CulturePtr culture;
    model::Agent agent;
};
using AgentPtr = std::shared_ptr<AgentObject>;

// An agent argument: an Agent, a name or spec as `culture play --pro` takes it ("belle",
// "belle:age=61"), or a dict of feature values ({"age": 60, "health": "minor"}).
AgentPtr to_agent(const CulturePtr& culture, py::handle value, const char* role);
// Agent objects of `culture`, one per agent.
py::list agent_list(const CulturePtr& culture, std::vector<model::Agent> agents);
// The descriptions of agents as an (n, features) int32 array (rows in feature order).
pybind11::array_t<std::int32_t> agent_array(const CulturePtr& culture, const py::sequence& agents);
// A feature value as Python shows it: an int, a bool, or an enum value's name.
py::object value_object(const model::Culture& culture, model::FeatureId feature,
                        model::Value value);

// A budget argument for one player: None (the agent's own, else the culture's, else unlimited),
// an int 0..kMaxBudget, "unlimited" or math.inf.
std::int32_t to_budget(const model::Culture& culture, py::handle value, const model::Agent* agent);
// budget=... as play() takes it: one budget for both, or a (pro, opp) pair.
std::array<py::handle, 2> per_role(py::handle value);

// "pro" / "opp", "convinced" / "conceded": how roles and ends read in Python.
py::str role_str(model::Role role);

void bind_compile(py::module_& m);
py::class_<CultureHandle, CulturePtr> bind_culture(py::module_& m);
void bind_play(py::module_& m);
// Culture.play and Culture.play_many (play.cpp) on the class bind_culture made.
void bind_play_methods(py::class_<CultureHandle, CulturePtr>& culture);
void bind_solve(py::module_& m);
void bind_results(py::module_& m);
void bind_study(py::module_& m);
void bind_sim(py::module_& m);

} // namespace culture::python
