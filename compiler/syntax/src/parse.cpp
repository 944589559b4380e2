// The only entry into ANTLR: bytes -> tokens -> (checks) -> parse tree -> AST.
#include "culture/syntax/parse.h"

#include "CultureLexer.h"
#include "CultureParser.h"
#include "byte_stream.h"
#include "depth_guard.h"
#include "error_listener.h"
#include "token_checks.h"
#include "transformer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fmt/format.h>

namespace culture::syntax {

Module parse(const diagnostics::SourceFile& file, FileId id, diagnostics::Diagnostics& diags) {
    Module empty;
    empty.file = id;
    ByteStream input(file.text());
    culture_grammar::CultureLexer lexer(&input);
    lexer.removeErrorListeners(); // BAD_CHAR catches every byte: the lexer itself never errs
    antlr4::CommonTokenStream tokens(&lexer);
    auto t0 = std::chrono::steady_clock::now();
    auto lap = [&](const char* what) {
        if (std::getenv("CULTURE_TIME_PASSES") != nullptr) {
            auto t1 = std::chrono::steady_clock::now();
            std::fprintf(stderr, "  parse/%s %.2f ms\n", what,
                         std::chrono::duration<double, std::milli>(t1 - t0).count());
            t0 = t1;
        }
    };
    tokens.fill();
    lap("lex");
    GuardedParser parser(&tokens);
    if (!check_tokens(tokens, lexer.getVocabulary(), name_tokens(parser), file, id, diags)) {
        return empty;
    }
    if (diags.saturated()) {
        return empty;
    }
    parser.removeErrorListeners();
    DepthGuardListener depth_guard(parser);
    parser.addParseListener(&depth_guard);
    auto too_deep = [&](const TooDeep& e) {
        const auto at = static_cast<std::uint32_t>(e.at != nullptr ? e.at->getStartIndex() : 0);
        const auto stop =
            static_cast<std::uint32_t>(e.at != nullptr ? e.at->getStopIndex() + 1 : 0);
        diags.report(diagnostics::Code::E004, {id, at, std::max(at + 1, stop)},
                     fmt::format("nested too deeply: more than {} levels of the grammar here; "
                                 "simplify the expression or split it with `def`",
                                 kMaxParseDepth));
    };
    // Two-stage parsing (ANTLR's advice): the fast SLL mode almost always succeeds on valid
    // input; only when it fails do we reparse with full LL and real error reporting.
    auto* interpreter = parser.getInterpreter<antlr4::atn::ParserATNSimulator>();
    interpreter->setPredictionMode(antlr4::atn::PredictionMode::SLL);
    parser.setErrorHandler(std::make_shared<antlr4::BailErrorStrategy>());
    culture_grammar::CultureParser::File_Context* tree = nullptr;
    try {
        tree = parser.file_();
    } catch (const antlr4::ParseCancellationException&) {
        tree = nullptr;
    } catch (const TooDeep& e) {
        too_deep(e);
        return empty;
    }
    lap("sll");
    if (tree == nullptr) {
        tokens.seek(0);
        parser.reset();
        interpreter->setPredictionMode(antlr4::atn::PredictionMode::LL);
        parser.setErrorHandler(std::make_shared<antlr4::DefaultErrorStrategy>());
        ErrorListener listener(id, diags);
        parser.addErrorListener(&listener);
        try {
            tree = parser.file_();
        } catch (const TooManyErrors&) {
            return empty;
        } catch (const TooDeep& e) {
            too_deep(e);
            return empty;
        }
        parser.removeErrorListeners();
    }
    if (tree == nullptr) {
        return empty;
    }
    Transformer transformer(file, id, diags);
    Module module = transformer.transformFile(*tree);
    lap("transform");
    return module;
}

} // namespace culture::syntax
