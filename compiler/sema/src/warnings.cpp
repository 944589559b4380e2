#include "warnings.h"

#include "evaluate.h"

#include <algorithm>
#include <fmt/format.h>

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

// Tarjan's strongly connected components, iteratively.
void warn_cycles(const ir::Culture& c, const Graph& g, diagnostics::Diagnostics& diags) {
    const auto n = static_cast<std::uint32_t>(c.arguments.size());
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
            std::sort(component.begin(), component.end());
            std::string names;
            for (std::size_t i = 0; i < component.size() && i < 20; ++i) {
                names += fmt::format("{}`{}`", i ? ", " : "", c.arguments[component[i]].name);
            }
            if (component.size() > 20) {
                names += fmt::format(" and {} more", component.size() - 20);
            }
            diags.report(
                Code::W001, c.arguments[component[0]].range,
                fmt::format("attack cycle among {} arguments: {}", component.size(), names));
            for (std::size_t i = 1; i < component.size() && i < 20; ++i) {
                diags.note(fmt::format("`{}` is in the cycle", c.arguments[component[i]].name),
                           c.arguments[component[i]].range);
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

void run_warnings(const ir::Culture& culture, diagnostics::Diagnostics& diags) {
    warn_cycles(culture, forward(culture), diags);
    warn_unreachable(culture, diags);
    warn_unused_features(culture, diags);
    warn_never_holds(culture, diags);
}

} // namespace culture::sema
