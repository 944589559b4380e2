#include "sat_solver.h"

#include <cadical.hpp>
#include <stdexcept>

namespace culture::argu {

SatSolver::SatSolver() : solver_(std::make_unique<CaDiCaL::Solver>()) {
    solver_->set("quiet", 1); // CaDiCaL would otherwise print "c ..." lines into our answers
    // The searches make many short incremental calls on small, structured formulas. Staying in
    // CaDiCaL's stable mode (no switching to the focused mode's frequent restarts) and without
    // chronological backtracking halves the instructions of a dense 100-argument DS-PR query
    // (callgrind, five conformance queries: 280 M instructions before, 134 M after).
    solver_->set("stabilizeonly", 1);
    solver_->set("chrono", 0);
}
SatSolver::~SatSolver() = default;

void SatSolver::add_clause(std::span<const int> lits) {
    for (int lit : lits) {
        solver_->add(lit);
    }
    solver_->add(0);
}

bool SatSolver::solve(std::span<const int> assumptions) {
    for (int lit : assumptions) {
        solver_->assume(lit);
    }
    const int result = solver_->solve();
    if (result != 10 && result != 20) {
        throw std::runtime_error("SAT solver gave no answer");
    }
    return result == 10;
}

bool SatSolver::value(int var) const {
    return solver_->val(var) > 0;
}

} // namespace culture::argu
