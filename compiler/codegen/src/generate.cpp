#include "culture/codegen/generate.h"

#include "culture/model/expand.h"
#include "emit_chunk.h"

#include <algorithm>

namespace culture::codegen {

namespace {

// Every feature an expression reads, through self or other.
void collect_reads(const ir::Culture& c, ir::ExprId root, std::vector<model::FeatureId>& out) {
    if (root == ir::kNoExpr) {
        return;
    }
    std::vector<ir::ExprId> work{root};
    while (!work.empty()) {
        const ir::Expr& e = c.exprs[work.back()];
        work.pop_back();
        if (e.op == ir::Op::LoadSelf || e.op == ir::Op::LoadOther) {
            out.push_back(e.feature);
        }
        for (int i = 0; i < ir::arity(e.op); ++i) {
            work.push_back(e.operands[static_cast<std::size_t>(i)]);
        }
    }
}

void sort_unique(std::vector<model::FeatureId>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
}

model::FeatureKind kind_of(ir::Type t) {
    switch (t.kind) {
    case ir::Type::Kind::Enum:
        return model::FeatureKind::Enum;
    case ir::Type::Kind::Bool:
        return model::FeatureKind::Bool;
    default:
        return model::FeatureKind::Int;
    }
}

} // namespace

model::Culture generate(const ir::Culture& c, const diagnostics::SourceManager& sources,
                        std::vector<diagnostics::SourceRange>* verifier_ranges) {
    model::Culture out;
    out.name = c.name;
    out.description = c.description;
    out.source_path = c.source_path;
    out.accounting = c.accounting == ir::Accounting::PerArgument ? model::Accounting::PerArgument
                                                                 : model::Accounting::PerFeature;
    out.default_budget = c.budget;
    ChunkEmitter emitter(c, sources, out);

    for (const ir::Feature& f : c.features) {
        model::Feature& m = out.features.emplace_back();
        m.name = f.name;
        m.kind = kind_of(f.type);
        if (f.type.kind == ir::Type::Kind::Enum) {
            m.values = c.enums.at(f.type.enum_id).values;
        } else if (f.type.kind == ir::Type::Kind::Bool) {
            m.values = {"false", "true"};
        }
        m.min = f.min;
        m.max = f.max;
        m.cost = f.cost;
        m.label = f.label;
        m.unit = f.unit;
        m.unit_plural = f.unit_plural;
        m.phrase_true = f.phrase_true;
        m.phrase_false = f.phrase_false;
        m.default_value = f.default_value;
        m.location = emitter.location(f.range, {});
    }

    for (const ir::Argument& a : c.arguments) {
        model::Argument& m = out.arguments.emplace_back();
        m.name = a.name;
        m.sentence = a.sentence;
        m.hypothesis_sentence = a.hypothesis_sentence;
        m.motion = a.motion;
        m.hypothesis_cost = a.hypothesis_cost;
        m.fact_cost = a.motion ? 0 : a.fact_cost;
        m.location = emitter.location(a.range, {});
        const diagnostics::SourceRange hypothesis_at =
            a.hypothesis == ir::kNoExpr ? a.range : a.hypothesis_range;
        m.hypothesis = emitter.emit(a.hypothesis, a.name + ".hypothesis", hypothesis_at);
        if (a.motion) {
            m.fact = m.hypothesis; // motions always verify and have no fact of their own
            continue;
        }
        m.fact = emitter.emit(a.fact, a.name + ".fact", a.fact_range);
        collect_reads(c, a.fact, m.fact_discloses);
        sort_unique(m.fact_discloses);
        m.hypothesis_discloses = m.fact_discloses;
        collect_reads(c, a.hypothesis, m.hypothesis_discloses);
        sort_unique(m.hypothesis_discloses);
    }
    out.attacks.reserve(c.attacks.size());
    for (const ir::Attack& a : c.attacks) {
        out.attacks.push_back({a.attacker, a.target});
    }

    for (const ir::Agent& a : c.agents) {
        model::Agent& m = out.agents.emplace_back();
        m.name = a.name;
        m.display_name = a.display_name;
        m.budget = a.budget;
        m.values = a.values;
        m.location = emitter.location(a.range, {});
    }

    out.population.declared = c.population.declared;
    for (const ir::Distribution& d : c.population.features) {
        model::Distribution& m = out.population.features.emplace_back();
        switch (d.kind) {
        case ir::Distribution::Kind::Uniform:
            m.kind = model::Distribution::Kind::Uniform;
            break;
        case ir::Distribution::Kind::Weighted:
            m.kind = model::Distribution::Kind::Weighted;
            break;
        case ir::Distribution::Kind::Fixed:
            m.kind = model::Distribution::Kind::Fixed;
            break;
        }
        m.low = d.low;
        m.high = d.high;
        m.weights = d.weights;
    }
    for (std::size_t i = 0; i < c.population.constraints.size(); ++i) {
        out.population.constraints.push_back(
            emitter.emit(c.population.constraints[i], "population.require#" + std::to_string(i + 1),
                         c.population.constraint_ranges[i]));
    }

    model::expand(out);
    if (verifier_ranges != nullptr) {
        *verifier_ranges = std::move(emitter.verifier_ranges);
    }
    return out;
}

} // namespace culture::codegen
