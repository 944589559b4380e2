#include "culture/argu/acceptance.h"

#include "complete_search.h"
#include "culture/argu/grounded.h"
#include "residual.h"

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

} // namespace culture::argu
