// culture.Culture and culture.Agent: a compiled culture (its features, arguments, expansion,
// exports, sample agents and population) and the conversions of agent and budget arguments.

#include "bindings.h"
#include "culture/agents/agent_spec.h"
#include "culture/agents/population.h"
#include "culture/dialogue/player.h"
#include "culture/explain/explain.h"
#include "culture/explain/values.h"
#include "culture/export/export.h"
#include "culture/random/random_culture.h"

#include <cmath>
#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <stdexcept>

namespace culture::python {

CultureHandle::CultureHandle(model::Culture culture, std::vector<std::string> verifier_sources)
    : culture_(std::move(culture)), sources_(std::move(verifier_sources)) {}

CultureHandle::Engine& CultureHandle::engine(std::optional<model::ArgumentId> motion) {
    auto found = engines_.find(motion);
    if (found != engines_.end()) {
        return found->second;
    }
    Engine e;
    e.context = std::make_unique<experiment::Context>(culture_, motion);
    e.worker = std::make_unique<experiment::Worker>(*e.context);
    return engines_.emplace(motion, std::move(e)).first->second;
}

const experiment::Context& CultureHandle::context(std::optional<model::ArgumentId> motion) {
    return *engine(motion).context;
}

experiment::Worker& CultureHandle::worker(std::optional<model::ArgumentId> motion) {
    return *engine(motion).worker;
}

std::optional<model::ArgumentId>
CultureHandle::motion_id(const std::optional<std::string>& name) const {
    if (!name || name->empty()) {
        return std::nullopt;
    }
    const std::optional<model::ArgumentId> id = culture_.find_argument(*name);
    if (!id || !culture_.arguments[*id].motion) {
        std::string motions;
        for (const model::Argument& a : culture_.arguments) {
            if (a.motion) {
                motions += (motions.empty() ? "" : ", ") + a.name;
            }
        }
        throw py::value_error(fmt::format("'{}' is not a motion (motions: {})", *name, motions));
    }
    return id;
}

py::str role_str(model::Role role) {
    static const py::str pro("pro"), opp("opp");
    return role == model::Role::Pro ? pro : opp;
}

py::object value_object(const model::Culture& culture, model::FeatureId feature,
                        model::Value value) {
    const model::Feature& f = culture.features[feature];
    switch (f.kind) {
    case model::FeatureKind::Bool:
        return py::bool_(value != 0);
    case model::FeatureKind::Enum:
        return py::str(f.values.at(static_cast<std::size_t>(value)));
    case model::FeatureKind::Int:
        break;
    }
    return py::int_(value);
}

namespace {

template <class T> T take(agents::Parsed<T> parsed, const char* role) {
    if (auto* error = std::get_if<agents::SpecError>(&parsed)) {
        throw py::value_error(role[0] != 0 ? fmt::format("{}: {}", role, error->message)
                                           : error->message);
    }
    return std::get<T>(std::move(parsed));
}

// A Python value as `culture play` would read it after `feature=`.
std::string value_text(py::handle value) {
    if (py::isinstance<py::bool_>(value)) {
        return value.cast<bool>() ? "true" : "false";
    }
    if (py::isinstance<py::int_>(value) || py::isinstance<py::str>(value)) {
        return py::str(value).cast<std::string>();
    }
    throw py::type_error(fmt::format("a feature value is an int, a bool or an enum value's name, "
                                     "not {}",
                                     py::repr(value).cast<std::string>()));
}

model::Agent agent_from_dict(const model::Culture& culture, const py::dict& values,
                             std::string name, const char* role) {
    std::vector<std::string> texts;
    for (auto [key, value] : values) {
        texts.push_back(py::str(key).cast<std::string>() + "=" + value_text(value));
    }
    const std::vector<std::string_view> assignments(texts.begin(), texts.end());
    const model::Agent* base = agents::find_in_pool(culture.agents, name);
    return take(agents::make_agent(culture, std::move(name), assignments, base), role);
}

AgentPtr make_agent_object(const CulturePtr& culture, model::Agent agent) {
    return std::make_shared<AgentObject>(AgentObject{culture, std::move(agent)});
}

} // namespace

py::list agent_list(const CulturePtr& culture, std::vector<model::Agent> agents) {
    py::list out;
    for (model::Agent& a : agents) {
        out.append(make_agent_object(culture, std::move(a)));
    }
    return out;
}

namespace {

py::dict agent_values(const AgentObject& a) {
    const model::Culture& c = a.culture->model();
    py::dict out;
    for (model::FeatureId f = 0; f < c.features.size(); ++f) {
        out[py::str(c.features[f].name)] = value_object(c, f, a.agent.values[f]);
    }
    return out;
}

} // namespace

py::array_t<std::int32_t> agent_array(const CulturePtr& culture, const py::sequence& agents) {
    const std::size_t features = culture->model().features.size();
    py::array_t<std::int32_t> out({agents.size(), features});
    auto rows = out.mutable_unchecked<2>();
    for (std::size_t i = 0; i < agents.size(); ++i) {
        const AgentPtr a = to_agent(culture, agents[i], "");
        for (std::size_t f = 0; f < features; ++f) {
            rows(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(f)) = a->agent.values[f];
        }
    }
    return out;
}

namespace {

// Each base or expanded attack as a row (attacker, target) of an (n, 2) uint32 array.
py::array_t<std::uint32_t> attack_array(const std::vector<model::Attack>& attacks) {
    py::array_t<std::uint32_t> out({attacks.size(), std::size_t{2}});
    auto rows = out.mutable_unchecked<2>();
    for (std::size_t i = 0; i < attacks.size(); ++i) {
        rows(static_cast<py::ssize_t>(i), 0) = attacks[i].attacker;
        rows(static_cast<py::ssize_t>(i), 1) = attacks[i].target;
    }
    return out;
}

std::string feature_kind(const model::Feature& f) {
    switch (f.kind) {
    case model::FeatureKind::Enum:
        return "enum";
    case model::FeatureKind::Bool:
        return "bool";
    case model::FeatureKind::Int:
        break;
    }
    return "int";
}

void bind_agent(py::module_& m) {
    py::class_<AgentObject, AgentPtr>(m, "Agent",
                                      "An agent of a culture: a name and one value per feature.")
        .def_property_readonly(
            "name", [](const AgentObject& a) { return a.agent.name; }, "The agent's name.")
        .def_property_readonly(
            "display_name", [](const AgentObject& a) { return explain::display_name(a.agent); },
            "How explanations name the agent (\"City bus\").")
        .def_property_readonly(
            "budget", [](const AgentObject& a) { return a.agent.budget; },
            "The agent's own privacy budget, or None when it declares none.")
        .def_property_readonly("values", &agent_values,
                               "The description: {feature: value}, values as int, bool or the "
                               "enum value's name.")
        .def_property_readonly(
            "array",
            [](const AgentObject& a) {
                return py::array_t<std::int32_t>(static_cast<py::ssize_t>(a.agent.values.size()),
                                                 a.agent.values.data());
            },
            "The description as an int32 array in feature order (enum values by rank, bools "
            "0/1), as batch play takes it.")
        .def(
            "__getitem__",
            [](const AgentObject& a, const std::string& feature) {
                const model::Culture& c = a.culture->model();
                const std::optional<model::FeatureId> f = c.find_feature(feature);
                if (!f) {
                    throw py::key_error(fmt::format("no feature '{}' (features: {})", feature,
                                                    agents::feature_names(c)));
                }
                return value_object(c, *f, a.agent.values[*f]);
            },
            py::arg("feature"))
        .def("__eq__",
             [](const AgentObject& a, const AgentObject& b) {
                 return a.culture == b.culture && a.agent.name == b.agent.name &&
                        a.agent.values == b.agent.values && a.agent.budget == b.agent.budget;
             })
        .def("__hash__", [](const AgentObject& a) { return py::hash(py::str(a.agent.name)); })
        .def("__repr__", [](const AgentObject& a) {
            return fmt::format("Agent('{}', {})", a.agent.name,
                               explain::format_values(a.culture->model(), a.agent.values));
        });
}

void bind_model_types(py::module_& m) {
    py::class_<model::Feature>(m, "Feature", "A feature of the culture's agents.")
        .def_readonly("name", &model::Feature::name)
        .def_property_readonly("kind", &feature_kind, "\"int\", \"bool\" or \"enum\".")
        .def_readonly("values", &model::Feature::values,
                      "An enum's value names by rank (bool: false, true; int: empty).")
        .def_readonly("min", &model::Feature::min)
        .def_readonly("max", &model::Feature::max)
        .def_readonly("cost", &model::Feature::cost, "Privacy cost of disclosing it.")
        .def_readonly("default", &model::Feature::default_value,
                      "The value an agent that does not give it takes (by rank), or None.")
        .def_readonly("label", &model::Feature::label)
        .def_readonly("unit", &model::Feature::unit)
        .def("__repr__", [](const model::Feature& f) {
            return fmt::format("Feature('{}', {}, cost {})", f.name, feature_kind(f), f.cost);
        });
    py::class_<model::Argument>(m, "Argument", "An argument of the base culture.")
        .def_readonly("name", &model::Argument::name)
        .def_readonly("sentence", &model::Argument::sentence)
        .def_readonly("motion", &model::Argument::motion)
        .def_readonly("hypothesis_cost", &model::Argument::hypothesis_cost)
        .def_readonly("fact_cost", &model::Argument::fact_cost)
        .def_readonly("hypothesis_discloses", &model::Argument::hypothesis_discloses,
                      "Feature ids disclosed by raising the hypothesis.")
        .def_readonly("fact_discloses", &model::Argument::fact_discloses,
                      "Feature ids disclosed by stating the fact.")
        .def("__repr__", [](const model::Argument& a) {
            return fmt::format("Argument('{}'{})", a.name, a.motion ? ", motion" : "");
        });
}

} // namespace

AgentPtr to_agent(const CulturePtr& culture, py::handle value, const char* role) {
    if (py::isinstance<AgentObject>(value)) {
        AgentPtr a = value.cast<AgentPtr>();
        if (a->culture != culture) {
            throw py::value_error(fmt::format("{}{}agent '{}' belongs to another culture", role,
                                              role[0] != 0 ? ": " : "", a->agent.name));
        }
        return a;
    }
    const model::Culture& c = culture->model();
    if (py::isinstance<py::str>(value)) {
        return make_agent_object(
            culture, take(agents::parse_agent_spec(c, value.cast<std::string>(), c.agents), role));
    }
    if (py::isinstance<py::dict>(value)) {
        return make_agent_object(culture, agent_from_dict(c, value.cast<py::dict>(), role, role));
    }
    throw py::type_error(fmt::format("{}: an agent is an Agent, a name or spec (\"belle\", "
                                     "\"belle:age=61\") or a dict of feature values, not {}",
                                     role, py::repr(value).cast<std::string>()));
}

std::int32_t to_budget(const model::Culture& culture, py::handle value, const model::Agent* agent) {
    if (value.is_none()) {
        const std::optional<std::int32_t> own =
            agent != nullptr ? culture.budget_of(*agent) : culture.default_budget;
        return own.value_or(dialogue::kUnlimitedBudget);
    }
    if (py::isinstance<py::float_>(value) && std::isinf(value.cast<double>()) &&
        value.cast<double>() > 0) {
        return dialogue::kUnlimitedBudget;
    }
    std::string text;
    if (!py::isinstance<py::int_>(value) && !py::isinstance<py::bool_>(value) &&
        PyIndex_Check(value.ptr()) != 0) { // a NumPy integer
        const py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(value.ptr()));
        if (!index) {
            throw py::error_already_set();
        }
        return to_budget(culture, index, agent);
    }
    if (py::isinstance<py::int_>(value) && !py::isinstance<py::bool_>(value)) {
        const long long n = value.cast<long long>();
        if (n >= 0 && n <= model::kMaxBudget) {
            return static_cast<std::int32_t>(n);
        }
        text = std::to_string(n);
    } else if (py::isinstance<py::str>(value)) {
        text = value.cast<std::string>();
    } else {
        throw py::type_error(fmt::format("a budget is an int, \"unlimited\" or math.inf, not {}",
                                         py::repr(value).cast<std::string>()));
    }
    auto parsed = dialogue::parse_budget(text);
    if (auto* error = std::get_if<std::string>(&parsed)) {
        throw py::value_error("budget: " + *error);
    }
    return std::get<std::int32_t>(parsed);
}

std::array<py::handle, 2> per_role(py::handle value) {
    if (py::isinstance<py::tuple>(value) || py::isinstance<py::list>(value)) {
        const py::sequence pair = value.cast<py::sequence>();
        if (pair.size() != 2) {
            throw py::value_error("a (pro, opp) pair needs exactly two items");
        }
        return {pair[0].ptr(), pair[1].ptr()};
    }
    return {value, value};
}

py::class_<CultureHandle, CulturePtr> bind_culture(py::module_& m) {
    bind_agent(m);
    bind_model_types(m);
    py::class_<CultureHandle, CulturePtr> culture(
        m, "Culture", "A compiled culture: made by culture.compile().", py::dynamic_attr());
    culture.def_property_readonly("name", [](const CultureHandle& c) { return c.model().name; })
        .def_property_readonly("description",
                               [](const CultureHandle& c) { return c.model().description; })
        .def_property_readonly("source_path",
                               [](const CultureHandle& c) { return c.model().source_path; })
        .def_property_readonly(
            "accounting",
            [](const CultureHandle& c) {
                return c.model().accounting == model::Accounting::PerArgument ? "per_argument"
                                                                              : "per_feature";
            },
            "How privacy is charged: \"per_argument\" (tau per utterance) or \"per_feature\".")
        .def_property_readonly(
            "default_budget", [](const CultureHandle& c) { return c.model().default_budget; },
            "The culture's budget (None: unlimited).")
        .def_property_readonly(
            "features", [](const CultureHandle& c) { return c.model().features; },
            "The features, in declaration order (ids are list indices).")
        .def_property_readonly(
            "arguments", [](const CultureHandle& c) { return c.model().arguments; },
            "The base arguments, in declaration order (ids are list indices).")
        .def_property_readonly(
            "attacks", [](const CultureHandle& c) { return attack_array(c.model().attacks); },
            "The base attacks as an (n, 2) uint32 array of argument ids (attacker, target).")
        .def_property_readonly(
            "node_names",
            [](const CultureHandle& c) {
                std::vector<std::string> names;
                names.reserve(c.model().nodes.size());
                for (model::NodeId n = 0; n < c.model().nodes.size(); ++n) {
                    names.push_back(c.model().node_name(n));
                }
                return names;
            },
            "The expansion's node names (\"Older.H.pro\"), in canonical order: node id = index, "
            "as `culture dump --af` numbers them (`culture export --format i23` adds 1).")
        .def("_node_columns",
             [](const CultureHandle& c) {
                 const model::Culture& k = c.model();
                 const auto n = static_cast<py::ssize_t>(k.nodes.size());
                 py::array_t<std::uint32_t> argument(n);
                 py::array_t<bool> fact(n);
                 py::array_t<std::uint8_t> role(n);
                 py::array_t<std::int32_t> cost(n);
                 for (py::ssize_t i = 0; i < n; ++i) {
                     const auto id = static_cast<model::NodeId>(i);
                     const model::Node& node = k.nodes[id];
                     argument.mutable_at(i) = node.argument;
                     fact.mutable_at(i) = node.form == model::Form::Fact;
                     role.mutable_at(i) = node.role == model::Role::Pro ? 0 : 1;
                     cost.mutable_at(i) = k.charged_cost(id);
                 }
                 return py::make_tuple(argument, fact, role, cost);
             })
        .def_property_readonly(
            "node_attacks",
            [](const CultureHandle& c) { return attack_array(c.model().node_attacks); },
            "The expansion's attacks as an (n, 2) uint32 array of node ids (attacker, target).")
        .def(
            "export",
            [](const CultureHandle& c, const std::string& format) {
                if (format == "af") {
                    return exporter::write_af(c.model());
                }
                if (format == "json") {
                    return exporter::write_json(
                        c.model(), c.verifier_sources().empty() ? nullptr : &c.verifier_sources());
                }
                const std::optional<exporter::Format> f = exporter::parse_format(format);
                if (!f) {
                    throw py::value_error(fmt::format(
                        "unknown format '{}' (formats: i23, apx, dot, json, af)", format));
                }
                return exporter::write(c.model(), *f);
            },
            py::arg("format"),
            "The expanded framework as `culture export --format FORMAT` writes it (i23, apx, "
            "dot, json), or `af`: the text of `culture dump --af`.")
        .def_property_readonly(
            "agents", [](const CulturePtr& c) { return agent_list(c, c->model().agents); },
            "The sample agents declared in the culture.")
        .def(
            "agent",
            [](const CulturePtr& c, py::object spec, std::optional<std::string> name) {
                if (py::isinstance<py::dict>(spec)) {
                    return make_agent_object(c, agent_from_dict(c->model(), spec.cast<py::dict>(),
                                                                name.value_or("agent"), ""));
                }
                AgentPtr a = to_agent(c, spec, "");
                if (name) {
                    model::Agent renamed = a->agent;
                    renamed.name = *name;
                    return make_agent_object(c, std::move(renamed));
                }
                return a;
            },
            py::arg("spec"), py::arg("name") = py::none(),
            "An agent from a dict of feature values ({\"age\": 60, \"health\": \"minor\"}; a "
            "feature left out takes its default), a sample agent's name, or a spec as `culture "
            "play --pro` takes it (\"belle:age=61\": belle with one value changed). A dict "
            "with the name of a sample agent changes that agent's values.")
        .def(
            "draw_agents",
            [](const CulturePtr& c, std::size_t n, std::uint64_t seed, std::uint64_t trial) {
                return agent_list(c, take(agents::draw_population(c->model(), n, seed, trial), ""));
            },
            py::arg("n"), py::arg("seed") = 1, py::arg("trial") = 0,
            "n agents (agent0, agent1, ...) drawn from the culture's population as the study "
            "draws trial `trial` of a run seeded `seed`; agents 0 and 1 of trial 0 are `culture "
            "play --seed SEED`'s drawn proponent and opponent.")
        .def("agent_array", &agent_array, py::arg("agents"),
             "The descriptions of agents as an (n, features) int32 array, for play_many().")
        .def(
            "omega",
            [](const CulturePtr& c, py::handle pro, py::handle opp,
               std::optional<std::string> motion) {
                const AgentPtr a = to_agent(c, pro, "pro"), b = to_agent(c, opp, "opp");
                experiment::Worker& w = c->worker(c->motion_id(motion));
                return role_str(w.omega(w.verdicts(a->agent.values, b->agent.values)));
            },
            py::arg("pro"), py::arg("opp"), py::arg("motion") = py::none(),
            "omega: the winner under full information (\"pro\" or \"opp\"), as the REPL's "
            "`objective` and a dialogue's omega give it.")
        .def(
            "_omega_matrix",
            [](const CulturePtr& c, const py::sequence& agents, std::optional<std::string> motion) {
                const py::array_t<std::int32_t> values = agent_array(c, agents);
                const auto n = static_cast<py::ssize_t>(agents.size());
                const auto features = static_cast<std::size_t>(c->model().features.size());
                experiment::Worker& w = c->worker(c->motion_id(motion));
                py::array_t<std::int8_t> out({n, n});
                auto cells = out.mutable_unchecked<2>();
                for (py::ssize_t i = 0; i < n; ++i) {
                    for (py::ssize_t j = 0; j < n; ++j) {
                        if (i == j) {
                            cells(i, j) = -1;
                            continue;
                        }
                        const std::span<const std::int32_t> pro(values.data(i, 0), features);
                        const std::span<const std::int32_t> opp(values.data(j, 0), features);
                        cells(i, j) = w.omega(w.verdicts(pro, opp)) == model::Role::Pro ? 0 : 1;
                    }
                }
                return out;
            },
            py::arg("agents"), py::arg("motion") = py::none())
        .def("__repr__", [](const CultureHandle& c) {
            return fmt::format("<Culture '{}': {} features, {} arguments, {} nodes, {} attacks>",
                               c.model().name, c.model().features.size(),
                               c.model().arguments.size(), c.model().nodes.size(),
                               c.model().node_attacks.size());
        });
    m.def(
        "random_culture",
        [](std::uint64_t seed, std::uint32_t arguments, std::uint32_t attacks,
           const std::string& convention) {
            random::RandomCultureOptions options;
            if (convention != "authors" && convention != "paper") {
                throw py::value_error(
                    fmt::format("convention: '{}' is not one (authors, paper)", convention));
            }
            options.convention =
                convention == "paper" ? random::Convention::Paper : random::Convention::Authors;
            options.arguments = arguments;
            options.attack_samples = attacks;
            return std::make_shared<CultureHandle>(random::random_culture(seed, options),
                                                   std::vector<std::string>{});
        },
        py::arg("seed"), py::arg("arguments") = 50, py::arg("attacks") = 400,
        py::arg("convention") = "authors",
        "The paper's random culture of a seed, as `culture study random` generates trial "
        "cultures (runtime/SEMANTICS.md, section 5): `arguments` including the motion, "
        "`attacks` samples (authors) or distinct attacks (paper).");
    return culture;
}

} // namespace culture::python
