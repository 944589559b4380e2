#include "transformer.h"

#include <charconv>
#include <cstdlib>
#include <fmt/format.h>
#include <limits>

namespace culture::syntax {

using diagnostics::Code;

TypeExpr Transformer::transformTypeExpr(P::TypeExprContext* ctx) {
    TypeExpr out;
    if (ctx == nullptr) {
        return out;
    }
    out.range = range(ctx);
    if (auto* i = dynamic_cast<P::IntTypeContext*>(ctx)) {
        out.kind = TypeExpr::Kind::Int;
        out.low = transformSignedInt(i->signedInt(0));
        out.high = transformSignedInt(i->signedInt(1));
    } else if (dynamic_cast<P::BoolTypeContext*>(ctx) != nullptr) {
        out.kind = TypeExpr::Kind::Bool;
    } else if (auto* e = dynamic_cast<P::EnumTypeContext*>(ctx)) {
        out.kind = TypeExpr::Kind::Enum;
        for (auto* value : e->name()) {
            out.values.push_back(ident(value));
        }
    } else if (auto* n = dynamic_cast<P::NamedTypeContext*>(ctx)) {
        out.kind = TypeExpr::Kind::Named;
        out.name = ident(n->typeName());
    }
    return out;
}

Literal Transformer::transformLiteral(P::LiteralContext* ctx) {
    Literal out;
    if (ctx == nullptr) {
        return out;
    }
    out.range = range(ctx);
    if (ctx->signedInt() != nullptr) {
        out.kind = Literal::Kind::Int;
        out.int_value = transformSignedInt(ctx->signedInt());
    } else if (ctx->TRUE() != nullptr || ctx->FALSE() != nullptr) {
        out.kind = Literal::Kind::Bool;
        out.bool_value = ctx->TRUE() != nullptr;
    } else if (ctx->name() != nullptr) {
        out.kind = Literal::Kind::Name;
        out.name = ident(ctx->name());
    }
    return out;
}

std::int64_t Transformer::transformSignedInt(P::SignedIntContext* ctx) {
    if (ctx == nullptr) {
        return 0;
    }
    return transformInt(ctx->INT(), ctx->getStart() != nullptr && ctx->INT() != nullptr &&
                                        ctx->getStart() != ctx->INT()->getSymbol());
}

// Integers are int32 in the model; the AST keeps int64 so that `-2147483648` is representable
// and later range checks need no special cases.
std::int64_t Transformer::transformInt(antlr4::tree::TerminalNode* node, bool negative) {
    if (conjured(node)) {
        return 0; // the parser put it in after an E001 (`budget ten`): nothing more to say
    }
    const std::string_view digits = text(node);
    std::int64_t value = 0;
    auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    const std::int64_t limit = negative ? std::int64_t{1} << 31 : (std::int64_t{1} << 31) - 1;
    if (error != std::errc{} || end != digits.data() + digits.size() || value > limit) {
        diags_.report(Code::E005, range(node),
                      fmt::format("integer literal {}{} does not fit in 32 bits",
                                  negative ? "-" : "",
                                  digits.size() > 24 ? std::string(digits.substr(0, 20)) + "..."
                                                     : std::string(digits)));
        return 0;
    }
    return negative ? -value : value;
}

double Transformer::transformNumber(P::NumberContext* ctx) {
    if (ctx == nullptr) {
        return 0;
    }
    auto* node = ctx->INT() != nullptr ? ctx->INT() : ctx->FLOAT();
    const std::string s(text(node).substr(0, 64));
    char* end = nullptr;
    const double value = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || !(value <= std::numeric_limits<double>::max())) {
        diags_.report(Code::E005, range(node), "weight is not a finite number");
        return 0;
    }
    return value;
}

// The token includes its quotes; escapes are \" \\ \n \t.
std::string Transformer::transformString(antlr4::tree::TerminalNode* node) {
    const std::string_view raw = text(node);
    std::string out;
    if (raw.size() < 2) {
        return out;
    }
    const bool closed = raw.back() == '"' && raw.size() >= 2;
    const std::string_view body = raw.substr(1, raw.size() - (closed ? 2 : 1));
    out.reserve(body.size());
    for (std::size_t i = 0; i < body.size(); ++i) {
        if (body[i] != '\\') {
            out.push_back(body[i]);
            continue;
        }
        const char next = i + 1 < body.size() ? body[i + 1] : '\0';
        switch (next) {
        case '"':
        case '\\':
            out.push_back(next);
            break;
        case 'n':
            out.push_back('\n');
            break;
        case 't':
            out.push_back('\t');
            break;
        default: {
            const auto at = static_cast<std::uint32_t>(range(node).begin + 1 + i);
            diags_.report(Code::E007, {id_, at, at + 2},
                          "unknown escape sequence in a string; use \\\", \\\\, \\n or \\t");
            break;
        }
        }
        ++i;
    }
    return out;
}

PopulationDecl Transformer::transformPopulation(P::PopulationDeclContext& ctx) {
    PopulationDecl out;
    out.range = range(&ctx);
    for (P::PopulationItemContext* item : ctx.populationItem()) {
        if (auto* d = dynamic_cast<P::DistributionItemContext*>(item)) {
            PopulationDecl::FeatureDistribution fd;
            fd.feature = ident(d->name());
            if (d->distribution() != nullptr) {
                fd.distribution = transformDistribution(*d->distribution());
            }
            out.features.push_back(std::move(fd));
        } else if (auto* r = dynamic_cast<P::RequireItemContext*>(item)) {
            out.constraints.push_back(transformExpr(r->expr()));
        }
    }
    return out;
}

Distribution Transformer::transformDistribution(P::DistributionContext& ctx) {
    Distribution out;
    out.range = range(&ctx);
    if (auto* u = dynamic_cast<P::UniformDistributionContext*>(&ctx)) {
        out.kind = Distribution::Kind::Uniform;
        out.low = transformLiteral(u->literal(0));
        out.high = transformLiteral(u->literal(1));
    } else if (auto* w = dynamic_cast<P::WeightedDistributionContext*>(&ctx)) {
        out.kind = Distribution::Kind::Weighted;
        for (P::WeightContext* weight : w->weight()) {
            if (weight != nullptr) {
                out.weights.push_back({transformLiteral(weight->literal()),
                                       transformNumber(weight->number()), range(weight->number())});
            }
        }
    } else if (auto* f = dynamic_cast<P::FixedDistributionContext*>(&ctx)) {
        out.kind = Distribution::Kind::Fixed;
        out.fixed = transformLiteral(f->literal());
    }
    return out;
}

} // namespace culture::syntax
