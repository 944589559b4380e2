#include "warnings.h"

#include "evaluate.h"

#include <algorithm>
#include <fmt/format.h>
#include <unordered_map>

namespace culture::sema {

namespace {

using diagnostics::Code;

// Compressed adjacency: the targets of a are targets[start[a] .. start[a + 1]).
struct Graph {
    std::vector<std::uint32_t> start;
    std::vector<std::uint32_t> targets;
};

Graph forward(const ir::Culture& c) {
    Graph g;
    const std::size_t n = c.arguments.size();
    g.start.assign(n + 1, 0);
    for (const ir::Attack& a : c.attacks) {
        ++g.start[a.attacker + 1];
    }
    for (std::size_t i = 0; i < n; ++i) {
        g.start[i + 1] += g.start[i];
    }
    g.targets.resize(c.attacks.size());
    std::vector<std::uint32_t> fill(g.start.begin(), g.start.end() - 1);
    for (const ir::Attack& a : c.attacks) {
        g.targets[fill[a.attacker]++] = a.target;
    }
    return g;
}

Graph backward(const ir::Culture& c) {
    ir::Culture reversed_shape; // only the shape matters: reuse forward() on flipped attacks
    reversed_shape.arguments.resize(c.arguments.size());
    reversed_shape.attacks.reserve(c.attacks.size());
    for (const ir::Attack& a : c.attacks) {
        reversed_shape.attacks.push_back({a.target, a.attacker});
    }
    return forward(reversed_shape);
}

// One W001 per cycle (a strongly connected component of two or more arguments), placed at the
// attack that closes it: arguments normally attack those declared before them (as `below`
// does), so a cycle contains an attack against declaration order; the first one (by attacker,
// then target) is named, with a shortest way back through the cycle, each attack of it noted at
// the author's line. in_component[v] is true exactly for the component's members.
void report_cycle(const ir::Culture& c, const Graph& g, std::vector<std::uint32_t>& component,
                  const std::vector<bool>& in_component, const AttackSite& attack_site,
                  diagnostics::Diagnostics& diags) {
    std::sort(component.begin(), component.end());
    std::string names;
    for (std::size_t i = 0; i < component.size() && i < 20; ++i) {
        names += fmt::format("{}`{}`", i ? ", " : "", c.arguments[component[i]].name);
    }
    if (component.size() > 20) {
        names += fmt::format(" and {} more", component.size() - 20);
    }
    std::uint32_t from = component[0], to = component[0];
    for (std::uint32_t v : component) {
        for (std::uint32_t e = g.start[v]; e < g.start[v + 1] && from == to; ++e) {
            if (in_component[g.targets[e]] && g.targets[e] > v) {
                from = v;
                to = g.targets[e];
            }
        }
        if (from != to) {
            break;
        }
    }
    // Breadth first from `to` back to `from`, inside the component.
    std::unordered_map<std::uint32_t, std::uint32_t> parent{{to, to}};
    std::vector<std::uint32_t> queue{to};
    for (std::size_t head = 0; head < queue.size() && parent.count(from) == 0; ++head) {
        const std::uint32_t v = queue[head];
        for (std::uint32_t e = g.start[v]; e < g.start[v + 1]; ++e) {
            const std::uint32_t w = g.targets[e];
            if (in_component[w] && parent.try_emplace(w, v).second) {
                queue.push_back(w);
            }
        }
    }
    std::vector<std::uint32_t> path{from}; // from -> to -> ... -> from
    for (std::uint32_t v = from; v != to; v = parent.at(v)) {
        path.push_back(v);
    }
    path.push_back(to);
    std::reverse(path.begin() + 1, path.end());
    std::string chain;
    for (std::size_t i = 0; i < path.size() && i < 21; ++i) {
        chain += fmt::format("{}{}", i ? " -> " : "", c.arguments[path[i]].name);
    }
    if (path.size() > 21) {
        chain += " -> ...";
    }
    const std::string& a = c.arguments[from].name;
    const std::string& b = c.arguments[to].name;
    diags.report(Code::W001, attack_site(from, to),
                 fmt::format("attack cycle among {} arguments: {}; it is closed by `{}` "
                             "attacking `{}`, declared after it: {}",
                             component.size(), names, a, b, chain));
    for (std::size_t i = 1; i + 1 < path.size() && i <= 20; ++i) {
        diags.note(fmt::format("`{}` attacks `{}` here", c.arguments[path[i]].name,
                               c.arguments[path[i + 1]].name),
                   attack_site(path[i], path[i + 1]));
    }
}

// Tarjan's strongly connected components, iteratively.
void warn_cycles(const ir::Culture& c, const Graph& g, const AttackSite& attack_site,
                 diagnostics::Diagnostics& diags) {
    const auto n = static_cast<std::uint32_t>(c.arguments.size());
    std::vector<bool> in_component(n, false);
    constexpr std::uint32_t kUnvisited = 0xffffffffU;
    std::vector<std::uint32_t> index(n, kUnvisited), low(n, 0), edge(n, 0);
    std::vector<bool> on_stack(n, false);
    std::vector<std::uint32_t> stack, call;
    std::uint32_t counter = 0;
    for (std::uint32_t root = 0; root < n; ++root) {
        if (index[root] != kUnvisited) {
            continue;
        }
        call.push_back(root);
        index[root] = low[root] = counter++;
        edge[root] = g.start[root];
        stack.push_back(root);
        on_stack[root] = true;
        while (!call.empty()) {
            const std::uint32_t v = call.back();
            if (edge[v] < g.start[v + 1]) {
                const std::uint32_t w = g.targets[edge[v]++];
                if (index[w] == kUnvisited) {
                    index[w] = low[w] = counter++;
                    edge[w] = g.start[w];
                    stack.push_back(w);
                    on_stack[w] = true;
                    call.push_back(w);
                } else if (on_stack[w]) {
                    low[v] = std::min(low[v], index[w]);
                }
                continue;
            }
            call.pop_back();
            if (!call.empty()) {
                low[call.back()] = std::min(low[call.back()], low[v]);
            }
            if (low[v] != index[v]) {
                continue;
            }
            std::vector<std::uint32_t> component;
            std::uint32_t w = 0;
            do {
                w = stack.back();
                stack.pop_back();
                on_stack[w] = false;
                component.push_back(w);
            } while (w != v);
            if (component.size() < 2) {
                continue;
            }
            for (std::uint32_t m : component) {
                in_component[m] = true;
            }
            report_cycle(c, g, component, in_component, attack_site, diags);
            for (std::uint32_t m : component) {
                in_component[m] = false;
            }
        }
    }
}

// An argument is useful only if a chain of attacks leads from it to a motion: a move must
// attack the adversary's last move, and dialogues open with a motion.
void warn_unreachable(const ir::Culture& c, diagnostics::Diagnostics& diags) {
    const Graph back = backward(c);
    const std::size_t n = c.arguments.size();
    std::vector<bool> reached(n, false);
    std::vector<std::uint32_t> queue;
    for (std::uint32_t a = 0; a < n; ++a) {
        if (c.arguments[a].motion) {
            reached[a] = true;
            queue.push_back(a);
        }
    }
    for (std::size_t head = 0; head < queue.size(); ++head) {
        const std::uint32_t v = queue[head];
        for (std::uint32_t e = back.start[v]; e < back.start[v + 1]; ++e) {
            const std::uint32_t w = back.targets[e];
            if (!reached[w]) {
                reached[w] = true;
                queue.push_back(w);
            }
        }
    }
    for (std::uint32_t a = 0; a < n; ++a) {
        if (!reached[a]) {
            diags.report(Code::W002, c.arguments[a].range,
                         fmt::format("`{}` can never be uttered: no chain of attacks leads from "
                                     "it to a motion",
                                     c.arguments[a].name));
        }
    }
}

void mark_features(const ir::Culture& c, ir::ExprId root, std::vector<bool>& read,
                   std::vector<bool>& visited) {
    if (root == ir::kNoExpr) {
        return;
    }
    std::vector<ir::ExprId> work{root};
    while (!work.empty()) {
        const ir::ExprId id = work.back();
        work.pop_back();
        if (visited[id]) {
            continue;
        }
        visited[id] = true;
        const ir::Expr& e = c.exprs[id];
        if (e.op == ir::Op::LoadSelf || e.op == ir::Op::LoadOther) {
            read[e.feature] = true;
        }
        for (int i = 0; i < ir::arity(e.op); ++i) {
            work.push_back(e.operands[static_cast<std::size_t>(i)]);
        }
    }
}

void warn_unused_features(const ir::Culture& c, diagnostics::Diagnostics& diags) {
    std::vector<bool> read(c.features.size(), false);
    std::vector<bool> visited(c.exprs.size(), false);
    for (const ir::Argument& a : c.arguments) {
        mark_features(c, a.hypothesis, read, visited);
        mark_features(c, a.fact, read, visited);
    }
    for (std::size_t f = 0; f < c.features.size(); ++f) {
        if (!read[f]) {
            diags.report(Code::W003, c.features[f].range,
                         fmt::format("no verifier reads feature `{}`", c.features[f].name));
        }
    }
}

void warn_never_holds(const ir::Culture& c, diagnostics::Diagnostics& diags) {
    for (const ir::Argument& a : c.arguments) {
        if (a.motion) {
            continue;
        }
        if (never_holds(c, a.hypothesis)) {
            diags.report(
                Code::W005, a.range,
                fmt::format("the hypothesis of `{}` can never hold, for any agent", a.name));
            diags.note("the hypothesis is here", a.hypothesis_range);
        } else if (never_holds(c, a.fact)) {
            diags.report(Code::W004, a.range,
                         fmt::format("the fact of `{}` can never be verified, for any pair of "
                                     "agents",
                                     a.name));
            diags.note("the fact is here", a.fact_range);
        }
    }
}

} // namespace

void warn_accounting(const syntax::Module& main, const ir::Culture& culture,
                     diagnostics::Diagnostics& diags) {
    if (culture.accounting != ir::Accounting::PerFeature || !main.accounting) {
        return;
    }
    std::vector<const syntax::ArgumentDecl*> priced;
    for (const syntax::ArgumentDecl& a : main.arguments) {
        if (a.cost.present) {
            priced.push_back(&a);
        }
    }
    const diagnostics::SourceRange accounting = main.accounting->range;
    if (!priced.empty()) {
        diags.report(Code::W006, priced[0]->cost.range,
                     fmt::format("the `cost` of `{}`{} is ignored: under `accounting "
                                 "per_feature` an utterance costs the features it newly "
                                 "discloses (each feature's `cost`), not its argument's",
                                 priced[0]->name.text,
                                 priced.size() > 1
                                     ? fmt::format(" (and of {} more argument{})",
                                                   priced.size() - 1, priced.size() > 2 ? "s" : "")
                                     : ""));
        for (std::size_t i = 1; i < priced.size() && i <= 10; ++i) {
            diags.note(fmt::format("`{}`'s cost is ignored too", priced[i]->name.text),
                       priced[i]->cost.range);
        }
        diags.note("per-feature accounting is chosen here", accounting);
    }
    const bool any_cost = std::any_of(culture.features.begin(), culture.features.end(),
                                      [](const ir::Feature& f) { return f.cost > 0; });
    if (!any_cost) {
        diags.report(Code::W006, accounting,
                     "under `accounting per_feature` every utterance costs the features it newly "
                     "discloses, but no feature has a `cost`: every utterance is free and no "
                     "budget ever binds");
    }
}

void run_warnings(const ir::Culture& culture, const AttackSite& attack_site,
                  diagnostics::Diagnostics& diags) {
    warn_cycles(culture, forward(culture), attack_site, diags);
    warn_unreachable(culture, diags);
    warn_unused_features(culture, diags);
    warn_never_holds(culture, diags);
}

} // namespace culture::sema
