// Culture.play, Culture.play_many and culture.Dialogue.
//
// play() runs the experiment fast path (experiment::Worker: verifier bits, FastDialogue, omega)
// and keeps the path; what needs the knowledge-based engine (each move's disclosures, the
// explanation `culture play` prints, its JSON) is computed on first access by replaying the same
// dialogue with dialogue::Dialogue, which plays the same moves (fast_path_test checks it on
// thousands of random dialogues; the replay checks it again here). So a call that only wants
// the outcome pays only for the outcome.

#include "bindings.h"
#include "culture/dialogue/dialogue.h"
#include "culture/explain/explain.h"
#include "culture/explain/json.h"
#include "culture/explain/of_dialogue.h"

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <thread>

namespace culture::python {

namespace {

using dialogue::FastResult;

struct Players {
    AgentPtr pro, opp;
    std::array<std::int32_t, 2> budgets{};
    std::array<std::string, 2> strategies;
    std::uint64_t seed = 1;
    std::optional<model::ArgumentId> motion;
};

class DialogueObject {
  public:
    DialogueObject(CulturePtr culture, Players players, FastResult result, model::Role omega,
                   std::span<const model::NodeId> path)
        : culture_(std::move(culture)), players_(std::move(players)), result_(result),
          omega_(omega), path_(path.begin(), path.end()) {}

    const Players& players() const { return players_; }
    const FastResult& result() const { return result_; }
    model::Role omega() const { return omega_; }
    const std::vector<model::NodeId>& path() const { return path_; }
    const model::Culture& culture() const { return culture_->model(); }

    const explain::Transcript& transcript() {
        if (!transcript_) {
            replay();
        }
        return *transcript_;
    }
    const std::vector<dialogue::MoveRecord>& records() {
        transcript();
        return records_;
    }

  private:
    // The same dialogue on the knowledge-based engine, for what only it records.
    void replay() {
        const model::Culture& c = culture();
        const experiment::Context& ctx = culture_->context(players_.motion);
        dialogue::DialogueConfig config;
        config.motion = players_.motion;
        config.seed = players_.seed;
        const dialogue::Strategy& sp = ctx.strategy(players_.strategies[0]);
        const dialogue::Strategy& so = ctx.strategy(players_.strategies[1]);
        dialogue::Dialogue d(
            ctx.tables(), dialogue::make_player(players_.pro->agent, players_.budgets[0], &sp),
            dialogue::make_player(players_.opp->agent, players_.budgets[1], &so), config);
        d.run();
        std::vector<model::NodeId> nodes;
        for (const dialogue::MoveRecord& r : d.moves()) {
            nodes.push_back(r.node);
        }
        if (nodes != path_ || d.winner() != result_.winner) {
            throw std::logic_error("internal error: the knowledge-based dialogue differs from "
                                   "the fast path's (please report it with the culture)");
        }
        transcript_ =
            explain::transcript_of(d,
                                   explain::explain_player(players_.pro->agent, players_.budgets[0],
                                                           players_.strategies[0]),
                                   explain::explain_player(players_.opp->agent, players_.budgets[1],
                                                           players_.strategies[1]));
        records_ = d.moves();
        (void)c;
    }

    CulturePtr culture_;
    Players players_;
    FastResult result_;
    model::Role omega_;
    std::vector<model::NodeId> path_;
    std::optional<explain::Transcript> transcript_;
    std::vector<dialogue::MoveRecord> records_;
};

std::string_view end_str(dialogue::EndKind end) {
    return dialogue::end_kind_name(end);
}

py::dict move_dict(const model::Culture& c, const dialogue::MoveRecord& r) {
    py::dict out;
    out["player"] = role_str(r.mover);
    out["node"] = r.node;
    out["name"] = c.node_name(r.node);
    out["cost"] = r.cost;
    out["spent_after"] = r.spent_after;
    py::dict disclosed;
    for (const dialogue::Disclosure& d : r.disclosed) {
        if (d.fresh) {
            disclosed[py::str(c.features[d.feature].name)] = value_object(c, d.feature, d.value);
        }
    }
    out["disclosed"] = disclosed;
    return out;
}

// The strategy names of a play call, checked (ValueError listing the names there are).
std::array<std::string, 2> strategy_names(const experiment::Context& ctx, py::handle strategy) {
    const std::array<py::handle, 2> given = per_role(strategy);
    std::array<std::string, 2> names{given[0].cast<std::string>(), given[1].cast<std::string>()};
    for (const std::string& name : names) {
        ctx.strategy(name); // throws std::invalid_argument naming the strategies
    }
    return names;
}

std::shared_ptr<DialogueObject> play(const CulturePtr& c, py::handle pro, py::handle opp,
                                     py::handle strategy, py::handle budget, std::uint64_t seed,
                                     const std::optional<std::string>& motion) {
    Players p;
    p.pro = to_agent(c, pro, "pro");
    p.opp = to_agent(c, opp, "opp");
    p.motion = c->motion_id(motion);
    const std::array<py::handle, 2> budgets = per_role(budget);
    p.budgets = {to_budget(c->model(), budgets[0], &p.pro->agent),
                 to_budget(c->model(), budgets[1], &p.opp->agent)};
    const experiment::Context& ctx = c->context(p.motion);
    p.strategies = strategy_names(ctx, strategy);
    p.seed = seed;
    experiment::Worker& w = c->worker(p.motion);
    const std::span<const base::Word> bits = w.verdicts(p.pro->agent.values, p.opp->agent.values);
    const model::Role omega = w.omega(bits);
    const FastResult r =
        w.play(bits, p.budgets, ctx.strategy(p.strategies[0]), ctx.strategy(p.strategies[1]), seed,
               {p.pro->agent.values, p.opp->agent.values});
    return std::make_shared<DialogueObject>(c, std::move(p), r, omega, w.last_moves());
}

// The descriptions of play_many's pros or opps: an (n, features) int32 array, checked against
// the domains, or a sequence of agents.
py::array_t<std::int32_t, py::array::c_style> descriptions(const CulturePtr& c, py::handle agents,
                                                           const char* what) {
    const model::Culture& k = c->model();
    if (!py::isinstance<py::array>(agents)) {
        return agent_array(c, agents.cast<py::sequence>());
    }
    using Array = py::array_t<std::int32_t, py::array::c_style | py::array::forcecast>;
    Array values = Array::ensure(agents);
    if (!values || values.ndim() != 2 ||
        static_cast<std::size_t>(values.shape(1)) != k.features.size()) {
        throw py::value_error(
            fmt::format("{}: an array of descriptions has shape (n, {})", what, k.features.size()));
    }
    auto rows = values.unchecked<2>();
    for (py::ssize_t i = 0; i < values.shape(0); ++i) {
        for (py::ssize_t f = 0; f < values.shape(1); ++f) {
            const model::Feature& feature = k.features[static_cast<std::size_t>(f)];
            if (rows(i, f) < feature.min || rows(i, f) > feature.max) {
                throw py::value_error(fmt::format("{}[{}]: {} = {} is outside {}..{}", what, i,
                                                  feature.name, rows(i, f), feature.min,
                                                  feature.max));
            }
        }
    }
    return values;
}

// One column of per-pair inputs: a scalar for every pair (read by `scalar`), or an array or list
// of n (read as int64 and checked by `item`).
template <class T, class Scalar, class Item>
std::vector<T> per_pair(py::handle value, std::size_t n, const char* what, Scalar scalar,
                        Item item) {
    if (!py::isinstance<py::array>(value) && !py::isinstance<py::list>(value)) {
        return std::vector<T>(n, scalar(value));
    }
    using Array = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;
    const Array items = Array::ensure(value);
    if (!items || items.ndim() != 1 || static_cast<std::size_t>(items.size()) != n) {
        throw py::value_error(fmt::format("{}: one value per pair ({} pairs)", what, n));
    }
    std::vector<T> out(n);
    const std::int64_t* cells = items.data();
    for (std::size_t i = 0; i < n; ++i) {
        out[i] = item(cells[i], i);
    }
    return out;
}

struct Batch {
    std::vector<std::int8_t> winner, end, omega;
    std::vector<std::uint32_t> moves;
    std::vector<std::int32_t> spent_pro, spent_opp;
    explicit Batch(std::size_t n)
        : winner(n), end(n), omega(n), moves(n), spent_pro(n), spent_opp(n) {}
};

// Pairs [begin, end) on one worker: every result depends only on its pair's inputs.
void play_range(const experiment::Context& ctx, const std::int32_t* pros, const std::int32_t* opps,
                std::size_t features, const std::vector<std::int32_t>& budget_pro,
                const std::vector<std::int32_t>& budget_opp,
                const std::vector<std::uint64_t>& seeds, const dialogue::Strategy& sp,
                const dialogue::Strategy& so, bool with_omega, std::size_t begin, std::size_t end,
                Batch& out) {
    experiment::Worker w(ctx);
    for (std::size_t i = begin; i < end; ++i) {
        const std::span<const std::int32_t> pro(pros + i * features, features);
        const std::span<const std::int32_t> opp(opps + i * features, features);
        const std::span<const base::Word> bits = w.verdicts(pro, opp);
        const FastResult r =
            w.play(bits, {budget_pro[i], budget_opp[i]}, sp, so, seeds[i], {pro, opp});
        out.winner[i] = static_cast<std::int8_t>(dialogue::role_index(r.winner));
        out.end[i] = r.end == dialogue::EndKind::Conceded ? 1 : 0;
        out.moves[i] = r.moves;
        out.spent_pro[i] = r.spent[0];
        out.spent_opp[i] = r.spent[1];
        out.omega[i] = with_omega ? static_cast<std::int8_t>(dialogue::role_index(w.omega(bits)))
                                  : std::int8_t{-1};
    }
}

template <class T> py::array_t<T> to_numpy(std::vector<T>&& v) {
    auto* owned = new std::vector<T>(std::move(v));
    py::capsule free(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
    return py::array_t<T>(static_cast<py::ssize_t>(owned->size()), owned->data(), free);
}

py::dict play_many(const CulturePtr& c, py::handle pros_in, py::handle opps_in, py::handle strategy,
                   py::handle budget, py::handle seed,
                   const std::optional<std::string>& motion_name, bool with_omega,
                   unsigned threads) {
    const auto pros = descriptions(c, pros_in, "pros");
    const auto opps = descriptions(c, opps_in, "opps");
    if (pros.shape(0) != opps.shape(0)) {
        throw py::value_error(
            fmt::format("{} pros for {} opps: one of each per pair", pros.shape(0), opps.shape(0)));
    }
    const auto n = static_cast<std::size_t>(pros.shape(0));
    const model::Culture& k = c->model();
    const std::optional<model::ArgumentId> motion = c->motion_id(motion_name);
    const experiment::Context& ctx = c->context(motion);
    const std::array<std::string, 2> names = strategy_names(ctx, strategy);
    const std::array<py::handle, 2> budgets = per_role(budget);
    auto read_budget = [&](py::handle b) { return to_budget(k, b, nullptr); };
    // In an array, -1 is unlimited (as the results store writes it).
    auto budget_item = [](std::int64_t b, std::size_t i) {
        if (b == -1) {
            return dialogue::kUnlimitedBudget;
        }
        if (b < 0 || b > model::kMaxBudget) {
            throw py::value_error(fmt::format("budget[{}] = {}: a budget is 0..{}, or -1 for "
                                              "unlimited",
                                              i, b, model::kMaxBudget));
        }
        return static_cast<std::int32_t>(b);
    };
    const std::vector<std::int32_t> budget_pro =
        per_pair<std::int32_t>(budgets[0], n, "budget", read_budget, budget_item);
    const std::vector<std::int32_t> budget_opp =
        per_pair<std::int32_t>(budgets[1], n, "budget", read_budget, budget_item);
    const std::vector<std::uint64_t> seeds = per_pair<std::uint64_t>(
        seed, n, "seed", [](py::handle s) { return s.cast<std::uint64_t>(); },
        [](std::int64_t s, std::size_t i) {
            if (s < 0) {
                throw py::value_error(fmt::format("seed[{}] = {}: seeds are >= 0", i, s));
            }
            return static_cast<std::uint64_t>(s);
        });
    const dialogue::Strategy& sp = ctx.strategy(names[0]);
    const dialogue::Strategy& so = ctx.strategy(names[1]);
    const std::size_t features = k.features.size();

    Batch out(n);
    {
        py::gil_scoped_release unlocked;
        const std::size_t parts = std::max<std::size_t>(1, std::min<std::size_t>(threads, n));
        std::vector<std::thread> workers;
        for (std::size_t t = 0; t < parts; ++t) {
            const std::size_t begin = n * t / parts, end = n * (t + 1) / parts;
            auto run = [&, begin, end] {
                play_range(ctx, pros.data(), opps.data(), features, budget_pro, budget_opp, seeds,
                           sp, so, with_omega, begin, end, out);
            };
            if (t + 1 == parts) {
                run();
            } else {
                workers.emplace_back(run);
            }
        }
        for (std::thread& w : workers) {
            w.join();
        }
    }
    py::dict result;
    result["winner"] = to_numpy(std::move(out.winner));
    result["end"] = to_numpy(std::move(out.end));
    result["moves"] = to_numpy(std::move(out.moves));
    result["spent_pro"] = to_numpy(std::move(out.spent_pro));
    result["spent_opp"] = to_numpy(std::move(out.spent_opp));
    result["omega"] = to_numpy(std::move(out.omega));
    return result;
}

} // namespace

void bind_play(py::module_& m) {
    py::class_<DialogueObject, std::shared_ptr<DialogueObject>>(
        m, "Dialogue", "A dialogue played to its end by Culture.play().")
        .def_property_readonly(
            "winner", [](const DialogueObject& d) { return role_str(d.result().winner); },
            "\"pro\" or \"opp\".")
        .def_property_readonly(
            "end", [](const DialogueObject& d) { return end_str(d.result().end); },
            "\"convinced\" (the loser had no legal move) or \"conceded\" (it had some but "
            "could afford none: agree to disagree).")
        .def_property_readonly(
            "omega", [](const DialogueObject& d) { return role_str(d.omega()); },
            "The winner under full information (the objectively fair outcome).")
        .def_property_readonly(
            "objective_loss",
            [](const DialogueObject& d) { return d.omega() != d.result().winner ? 1 : 0; },
            "l_OL: 1 when the winner differs from omega.")
        .def_property_readonly(
            "subjectively_unfair",
            [](const DialogueObject& d) { return d.result().end == dialogue::EndKind::Conceded; },
            "Whether the loser conceded (l_SL = 1 for the loser).")
        .def_property_readonly(
            "spent",
            [](const DialogueObject& d) {
                return py::make_tuple(d.result().spent[0], d.result().spent[1]);
            },
            "(pro, opp): the privacy each player spent.")
        .def_property_readonly(
            "budgets",
            [](const DialogueObject& d) {
                auto shown = [](std::int32_t b) -> py::object {
                    return b == dialogue::kUnlimitedBudget ? py::object(py::none())
                                                           : py::object(py::int_(b));
                };
                return py::make_tuple(shown(d.players().budgets[0]), shown(d.players().budgets[1]));
            },
            "(pro, opp) budgets played with (None: unlimited).")
        .def_property_readonly("strategies",
                               [](const DialogueObject& d) {
                                   return py::make_tuple(d.players().strategies[0],
                                                         d.players().strategies[1]);
                               })
        .def_property_readonly("pro", [](const DialogueObject& d) { return d.players().pro; })
        .def_property_readonly("opp", [](const DialogueObject& d) { return d.players().opp; })
        .def_property_readonly(
            "nodes",
            [](const DialogueObject& d) {
                return py::array_t<std::uint32_t>(static_cast<py::ssize_t>(d.path().size()),
                                                  d.path().data());
            },
            "The node ids uttered, opening first (empty when the opening was unaffordable).")
        .def_property_readonly(
            "moves",
            [](DialogueObject& d) {
                py::list out;
                for (const dialogue::MoveRecord& r : d.records()) {
                    out.append(move_dict(d.culture(), r));
                }
                return out;
            },
            "Each move: {player, node, name, cost, spent_after, disclosed: {feature: value}} "
            "(disclosed: what the move revealed for the first time).")
        .def_property_readonly(
            "disclosures",
            [](DialogueObject& d) {
                py::dict out;
                out["pro"] = py::dict();
                out["opp"] = py::dict();
                for (const dialogue::MoveRecord& r : d.records()) {
                    py::dict mine = out[role_str(r.mover)];
                    for (const dialogue::Disclosure& x : r.disclosed) {
                        mine[py::str(d.culture().features[x.feature].name)] =
                            value_object(d.culture(), x.feature, x.value);
                    }
                }
                return out;
            },
            "{\"pro\": {feature: value}, \"opp\": {...}}: everything each player disclosed.")
        .def_property_readonly(
            "unaffordable",
            [](DialogueObject& d) {
                std::vector<std::string> names;
                for (model::NodeId n : d.transcript().unaffordable) {
                    names.push_back(d.culture().node_name(n));
                }
                return names;
            },
            "For a concession: the loser's legal moves it could not afford.")
        .def_property_readonly(
            "explanation",
            [](DialogueObject& d) {
                return explain::explain_players(d.transcript()) +
                       explain::explain(d.culture(), d.transcript());
            },
            "The dialogue explained, the same text as `culture play` prints.")
        .def(
            "to_dict",
            [](DialogueObject& d) {
                const std::string text = explain::to_json(d.culture(), d.transcript()).dump();
                return py::module_::import("json").attr("loads")(text);
            },
            "The dialogue as `culture play --json` prints it, as a dict.")
        .def("__repr__", [](const DialogueObject& d) {
            return fmt::format("<Dialogue: {} wins ({}) in {} moves, omega {}>",
                               role_str(d.result().winner).cast<std::string>(),
                               end_str(d.result().end), d.result().moves,
                               role_str(d.omega()).cast<std::string>());
        });
}

void bind_play_methods(py::class_<CultureHandle, CulturePtr>& culture) {
    culture.def("play", &play, py::arg("pro"), py::arg("opp"), py::arg("strategy") = "defensive",
                py::arg("budget") = py::none(), py::arg("seed") = 1, py::arg("motion") = py::none(),
                R"doc(Plays one dialogue between two agents, as `culture play` does.

pro, opp: an Agent, a sample agent's name or spec ("belle", "belle:age=61"), or a dict of
    feature values.
strategy: a strategy name for both players, or a (pro, opp) pair (culture.strategies()).
budget: None (each agent's own budget, else the culture's, else unlimited), an int,
    "unlimited" or math.inf, or a (pro, opp) pair of those.
seed: seeds the random strategy (as `culture play --seed`).
motion: the motion disputed (default: the culture's first).
Returns a Dialogue.)doc");
    culture.def("play_many", &play_many, py::arg("pros"), py::arg("opps"),
                py::arg("strategy") = "defensive", py::arg("budget") = py::none(),
                py::arg("seed") = 1, py::arg("motion") = py::none(), py::arg("omega") = true,
                py::arg("threads") = 1,
                R"doc(Plays one dialogue per pair (pros[i], opps[i]) with the GIL released.

pros, opps: sequences of agents, or (n, features) int32 arrays (Culture.agent_array).
strategy: as play(). budget: as play() (None: the culture's budget, not the agents'), or an
    array of n budgets (-1: unlimited), or a (pro, opp) pair of either. seed: an int or an
    array of n.
omega: also compute each pair's omega (else -1). threads: worker threads (results do not
    depend on it).
Returns a dict of NumPy arrays of n: winner (int8, 0 pro, 1 opp), end (int8, 0 convinced,
1 conceded), moves (uint32, with the opening), spent_pro, spent_opp (int32), omega (int8).)doc");
}

} // namespace culture::python
