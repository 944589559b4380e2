#include "culture/argu/acceptance.h"

#include "complete_search.h"
#include "culture/argu/grounded.h"
#include "residual.h"

#include <algorithm>

namespace culture::argu {

namespace {

const Bitset& everything(const Framework& af, Workspace& ws) {
    if (ws.all_active.size() != af.size() || ws.all_active.count() != af.size()) {
        ws.all_active.resize(af.size(), true);
    }
    return ws.all_active;
}

} // namespace

bool sceptically_preferred(const Framework& af, const Bitset& active, NodeId query, Workspace& ws) {
    grounded_labelling(af, active, ws);
    ws.last_path = Workspace::Path::Grounded;
    if (ws.in.test(query)) {
        return true;
    }
    if (ws.out.test(query) || af.self_attacking(query)) {
        return false; // in no complete extension, so missing from every preferred one
    }
    ws.last_path = Workspace::Path::Search;
    ++ws.searches;
    Residual r = undecided_ancestors(af, active, query, ws);
    return !preferred_without(r.af, r.query).has_value();
}

bool sceptically_preferred(const Framework& af, NodeId query, Workspace& ws) {
    return sceptically_preferred(af, everything(af, ws), query, ws);
}

bool credulously_preferred(const Framework& af, const Bitset& active, NodeId query, Workspace& ws) {
    grounded_labelling(af, active, ws);
    ws.last_path = Workspace::Path::Grounded;
    if (ws.in.test(query)) {
        return true;
    }
    if (ws.out.test(query) || af.self_attacking(query)) {
        return false;
    }
    ws.last_path = Workspace::Path::Search;
    ++ws.searches;
    Residual r = undecided_ancestors(af, active, query, ws);
    CompleteSearch search(r.af);
    const int with_query = search.vars().in(r.query);
    return search.find(std::span(&with_query, 1)).has_value();
}

bool credulously_preferred(const Framework& af, NodeId query, Workspace& ws) {
    return credulously_preferred(af, everything(af, ws), query, ws);
}

bool grounded_accepted(const Framework& af, const Bitset& active, NodeId query, Workspace& ws) {
    grounded_labelling(af, active, ws);
    ws.last_path = Workspace::Path::Grounded;
    return ws.in.test(query);
}

bool grounded_accepted(const Framework& af, NodeId query, Workspace& ws) {
    grounded_labelling(af, ws);
    return ws.in.test(query);
}

struct FrameworkQueries::State {
    const Framework* af;
    Workspace ws;
    Bitset all;
    std::vector<Bitset> preferred;
    std::unique_ptr<CompleteSearch> whole; // built on the first refutation

    explicit State(const Framework& f) : af(&f), all(f.size(), true) {
        grounded_labelling(f, all, ws);
    }
};

FrameworkQueries::FrameworkQueries(const Framework& af) : state_(std::make_unique<State>(af)) {}
FrameworkQueries::~FrameworkQueries() = default;
FrameworkQueries::FrameworkQueries(FrameworkQueries&&) noexcept = default;
FrameworkQueries& FrameworkQueries::operator=(FrameworkQueries&&) noexcept = default;

std::size_t FrameworkQueries::known_preferred() const {
    return state_->preferred.size();
}

bool FrameworkQueries::sceptically_preferred(NodeId query) {
    State& s = *state_;
    const Framework& af = *s.af;
    if (s.ws.in.test(query)) {
        return true;
    }
    if (s.ws.out.test(query) || af.self_attacking(query)) {
        return false;
    }
    for (const Bitset& p : s.preferred) {
        if (!p.test(query)) {
            return false;
        }
    }
    ++s.ws.searches;
    Residual r = undecided_ancestors(af, s.all, query, s.ws);
    std::optional<InSet> local = preferred_without(r.af, r.query);
    if (!local) {
        return true;
    }
    // Grounded + the local extension is admissible, and every preferred superset of it keeps
    // the query out (directionality), so growing it gives a refutation worth keeping.
    InSet start = s.ws.in.to_vector();
    for (NodeId x : *local) {
        start.push_back(r.node[x]);
    }
    std::sort(start.begin(), start.end());
    if (!s.whole) {
        s.whole = std::make_unique<CompleteSearch>(af);
        for (NodeId x = 0; x < af.size(); ++x) {
            if (s.ws.in.test(x)) {
                s.whole->sat().add_clause({s.whole->vars().in(x)});
            } else if (s.ws.out.test(x)) {
                s.whole->sat().add_clause({s.whole->vars().out(x)});
            }
        }
    }
    Bitset found(af.size());
    for (NodeId x : s.whole->grow(std::move(start))) {
        found.set(x);
    }
    s.preferred.push_back(std::move(found));
    return false;
}

} // namespace culture::argu
