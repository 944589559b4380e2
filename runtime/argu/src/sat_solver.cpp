#include "sat_solver.h"

#include <cadical.hpp>
#include <stdexcept>

namespace culture::argu {

SatSolver::SatSolver() : solver_(std::make_unique<CaDiCaL::Solver>()) {
    solver_->set("quiet", 1); // CaDiCaL would otherwise print "c ..." lines into our answers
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
