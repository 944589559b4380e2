#pragma once
// Acceptance queries for the hot path: one argument, one framework (optionally restricted to an
// active-node mask), a reusable Workspace. Each tries the exact shortcuts first (the grounded
// labelling, then the query's undecided ancestors) and runs the exact search only on what is
// left. Results are exact; nothing here is heuristic.
//
// Many queries on one framework (every argument of an ICCMA instance): FrameworkQueries.
//
// The objective outcome of a dispute (runtime/SEMANTICS.md, section 4):
//     Bitset active(af.size(), true);
//     for (each verified fact f that fails for the pair) active.reset(f);
//     bool proponent_wins = sceptically_preferred(af, active, motion_pro, ws);

#include "culture/argu/framework.h"
#include "culture/argu/workspace.h"

#include <memory>
#include <vector>

namespace culture::argu {

// DS-PR: is `query` in every preferred extension of af restricted to `active`?
// An inactive query is in no extension (false).
bool sceptically_preferred(const Framework& af, const Bitset& active, NodeId query, Workspace& ws);
bool sceptically_preferred(const Framework& af, NodeId query, Workspace& ws);

// DC-PR = DC-CO = DC-AD: is `query` in some preferred (equivalently complete, admissible)
// extension?
bool credulously_preferred(const Framework& af, const Bitset& active, NodeId query, Workspace& ws);
bool credulously_preferred(const Framework& af, NodeId query, Workspace& ws);

// DS-CO = DC-GR = DS-GR: is `query` in the grounded extension?
bool grounded_accepted(const Framework& af, const Bitset& active, NodeId query, Workspace& ws);
bool grounded_accepted(const Framework& af, NodeId query, Workspace& ws);

// Many DS-PR queries on one whole framework. Keeps the grounded labelling, one incremental SAT
// search over the framework, and every preferred extension found so far: a query that a known
// preferred extension refutes costs a bit test, and a refutation found on the query's undecided
// ancestors is grown once into a preferred extension of the whole framework and kept. The
// framework must outlive this object; not thread-safe (one per thread).
class FrameworkQueries {
  public:
    explicit FrameworkQueries(const Framework& af);
    ~FrameworkQueries();
    FrameworkQueries(FrameworkQueries&&) noexcept;
    FrameworkQueries& operator=(FrameworkQueries&&) noexcept;

    bool sceptically_preferred(NodeId query);
    // Preferred extensions found so far (each refutes the queries it lacks).
    std::size_t known_preferred() const;

  private:
    struct State;
    std::unique_ptr<State> state_;
};

} // namespace culture::argu
