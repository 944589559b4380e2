#pragma once
// A thin wrapper over CaDiCaL: the only file that includes cadical.hpp is sat_solver.cpp, so
// the SAT solver can be swapped without touching the searches. Literals are DIMACS ints
// (variable v > 0, its negation -v).

#include <initializer_list>
#include <memory>
#include <span>
#include <vector>

namespace CaDiCaL {
class Solver;
}

namespace culture::argu {

class SatSolver {
  public:
    SatSolver();
    ~SatSolver();
    SatSolver(const SatSolver&) = delete;
    SatSolver& operator=(const SatSolver&) = delete;

    int new_var() { return ++vars_; }
    void reserve_vars(int count) { vars_ += count; }
    int vars() const { return vars_; }

    void add_clause(std::span<const int> lits);
    void add_clause(std::initializer_list<int> lits) {
        add_clause(std::span(lits.begin(), lits.size()));
    }
    // True iff satisfiable under the assumptions (which hold for this call only).
    bool solve(std::span<const int> assumptions = {});
    // The value of a variable in the last model.
    bool value(int var) const;

  private:
    std::unique_ptr<CaDiCaL::Solver> solver_;
    int vars_ = 0;
};

} // namespace culture::argu
