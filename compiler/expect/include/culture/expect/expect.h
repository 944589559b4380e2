#pragma once
// Evaluates a culture's expectations (`expect ...`, grammar/README.md "Expectations"): the
// full-information outcome omega with its deciding argument (dialogue::Decision's witness), or
// a dialogue played under the given strategies and budgets, whose deciding argument is the
// winner's last move. `culture test` prints the failures; the language server shows them.

#include "culture/compiler/compile.h"
#include "culture/diagnostics/diagnostic.h"
#include "culture/ir/culture_ir.h"
#include "culture/model/culture.h"

#include <optional>
#include <string>
#include <vector>

namespace culture::expect {

struct Result {
    const ir::Expectation* expectation = nullptr;
    bool passed = false;
    std::string expected;                      // "Cadence (pro) wins by WorseHealth"
    std::string happened;                      // "Belle (opp) wins by Older, Cadence convinced"
    std::optional<model::ArgumentId> deciding; // what decided what happened
    std::string why; // the shortest explanation, lines indented by two spaces
};

Result evaluate(const model::Culture& culture, const ir::Expectation& expectation);

struct Report {
    std::vector<Result> results; // one per expectation, in source order
    std::size_t failed = 0;
};

// Every expectation of a compiled culture (out.ok()).
Report run(const compiler::CompileOutput& out);

// A failed expectation as E074 at its declaration, with a note at the deciding argument.
diagnostics::Diagnostic diagnostic(const compiler::CompileOutput& out, const Result& result);

} // namespace culture::expect
