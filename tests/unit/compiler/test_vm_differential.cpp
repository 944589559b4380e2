// Differential test of the verifier semantics: random well-typed expressions, written as
// .culture source, go through parse -> check -> codegen; the bytecode each fact becomes runs on
// the VM (vm::evaluate under partial knowledge, vm::holds under full information) and must agree
// with the compiler's evaluator (sema::evaluate) on the IR it came from, over random agents and
// random knowledge of the adversary. Small feature domains around zero make division by zero,
// unknown operands of AND / OR / SELECT and wrapping products all frequent.
#include "culture/base/rng.h"
#include "culture/codegen/generate.h"
#include "culture/sema/check.h"
#include "culture/sema/evaluate.h"
#include "culture/syntax/parse.h"
#include "culture/vm/machine.h"

#include <doctest/doctest.h>
#include <fmt/format.h>
#include <string>
#include <vector>

using namespace culture;

namespace {

constexpr int kFeatures = 4;

class Generator {
  public:
    explicit Generator(std::uint64_t seed) : rng_(seed) {}

    std::string boolean(int depth) {
        const int pick =
            depth <= 0 ? static_cast<int>(rng_.below(2)) : static_cast<int>(rng_.below(9));
        switch (pick) {
        case 0:
            return fmt::format("({} {} {})", integer(depth - 1), compare(), integer(depth - 1));
        case 1:
            return rng_.below(2) ? "true" : "false";
        case 2:
            return fmt::format("({} and {})", boolean(depth - 1), boolean(depth - 1));
        case 3:
            return fmt::format("({} or {})", boolean(depth - 1), boolean(depth - 1));
        case 4:
            return fmt::format("(not {})", boolean(depth - 1));
        case 5:
            return fmt::format("({} implies {})", boolean(depth - 1), boolean(depth - 1));
        case 6:
            return fmt::format("({} in {{{}, {}}})", integer(depth - 1), integer(depth - 1),
                               literal());
        case 7:
            return fmt::format("({} in {}..{})", integer(depth - 1), literal(), literal());
        default:
            return fmt::format("(if {} then {} else {})", boolean(depth - 1), boolean(depth - 1),
                               boolean(depth - 1));
        }
    }

    std::string integer(int depth) {
        const int pick =
            depth <= 0 ? static_cast<int>(rng_.below(3)) : static_cast<int>(rng_.below(13));
        static constexpr const char* kBinary[] = {"+", "-", "*", "/", "%"};
        switch (pick) {
        case 0:
            return literal();
        case 1:
            return fmt::format("self.f{}", rng_.below(kFeatures));
        case 2:
            return fmt::format("other.f{}", rng_.below(kFeatures));
        case 3:
        case 4:
        case 5:
        case 6:
        case 7:
            return fmt::format("({} {} {})", integer(depth - 1), kBinary[pick - 3],
                               integer(depth - 1));
        case 8:
            return fmt::format("(-{})", integer(depth - 1));
        case 9:
            return fmt::format("abs({})", integer(depth - 1));
        case 10:
            return fmt::format("min({}, {})", integer(depth - 1), integer(depth - 1));
        case 11:
            return fmt::format("max({}, {})", integer(depth - 1), integer(depth - 1));
        default:
            return fmt::format("(if {} then {} else {})", boolean(depth - 1), integer(depth - 1),
                               integer(depth - 1));
        }
    }

    std::int32_t value() { return static_cast<std::int32_t>(rng_.below(7)) - 3; }
    bool coin() { return rng_.below(2) != 0; }

  private:
    std::string literal() { return std::to_string(static_cast<int>(rng_.below(9)) - 4); }
    std::string compare() {
        static constexpr const char* kOps[] = {"==", "!=", "<", "<=", ">", ">="};
        return kOps[rng_.below(6)];
    }

    base::Rng rng_;
};

struct Compiled {
    ir::Culture ir;
    model::Culture culture;
};

// parse -> check -> codegen, keeping the IR the bytecode came from.
Compiled compile(const std::string& text) {
    diagnostics::SourceManager sources;
    const diagnostics::FileId id = sources.add("differential.culture", text);
    diagnostics::Diagnostics diags(100);
    const syntax::Module module = syntax::parse(sources.file(id), id, diags);
    sema::CheckOptions options;
    options.warnings = false;
    std::optional<ir::Culture> checked = sema::check(module, sources, diags, options);
    std::string messages;
    for (const auto& d : diags.all()) {
        messages += d.message + "\n";
    }
    INFO(text);
    INFO(messages);
    REQUIRE(checked.has_value());
    REQUIRE_FALSE(diags.has_errors());
    model::Culture culture = codegen::generate(*checked, sources);
    return {std::move(*checked), std::move(culture)};
}

} // namespace

TEST_CASE("VM bytecode agrees with the compiler's evaluator on random expressions") {
    constexpr int kCultures = 40, kArguments = 12, kTrials = 60;
    std::size_t unknown = 0, compared = 0;
    for (int c = 0; c < kCultures; ++c) {
        Generator gen(static_cast<std::uint64_t>(7000 + c));
        std::string text = "culture differential \"random verifiers\"\n";
        for (int f = 0; f < kFeatures; ++f) {
            text += fmt::format("feature f{}: int -3..3 cost 1\n", f);
        }
        text += "motion M \"The motion.\"\n";
        for (int a = 0; a < kArguments; ++a) {
            text +=
                fmt::format("argument A{} \"Reason {}.\" cost 1 {{\n  fact: {}\n  attacks M\n}}\n",
                            a, a, gen.boolean(1 + a % 4));
        }
        const Compiled compiled = compile(text);
        std::vector<vm::Slot> slots(vm::max_stack(compiled.culture));
        std::vector<std::int64_t> stack(vm::max_stack(compiled.culture));
        for (int t = 0; t < kTrials; ++t) {
            std::vector<model::Value> self(kFeatures), other(kFeatures);
            std::vector<std::uint8_t> known(kFeatures);
            for (int f = 0; f < kFeatures; ++f) {
                self[static_cast<std::size_t>(f)] = gen.value();
                other[static_cast<std::size_t>(f)] = gen.value();
                known[static_cast<std::size_t>(f)] = gen.coin() ? 1 : 0;
            }
            for (std::size_t a = 1; a < compiled.ir.arguments.size(); ++a) {
                const ir::ExprId expr = compiled.ir.arguments[a].fact;
                const model::ChunkId chunk = compiled.culture.arguments[a].fact;
                INFO("culture ", c, ", argument ", a, ", trial ", t);
                // Partial knowledge: the three-valued machine against the IR evaluator.
                const auto expected = sema::evaluate(compiled.ir, expr, self, other, known);
                const vm::Truth got =
                    vm::evaluate(compiled.culture, chunk, self, vm::OtherView{other, known}, slots);
                const vm::Truth want = !expected        ? vm::Truth::Unknown
                                       : *expected != 0 ? vm::Truth::True
                                                        : vm::Truth::False;
                CHECK(got == want);
                unknown += want == vm::Truth::Unknown ? 1U : 0U;
                // Full information: both VM entry points against the IR evaluator.
                const auto full = sema::evaluate(compiled.ir, expr, self, other);
                const bool full_holds = full && *full != 0;
                CHECK(vm::holds(compiled.culture, chunk, self, other, stack) == full_holds);
                CHECK((vm::evaluate(compiled.culture, chunk, self, vm::OtherView{other, {}},
                                    slots) == vm::Truth::True) == full_holds);
                ++compared;
            }
        }
    }
    // The generator must exercise unknowns, or the partial-knowledge half tests nothing.
    CHECK(unknown > compared / 20);
    CHECK(compared == std::size_t{kCultures} * kTrials * kArguments);
}
