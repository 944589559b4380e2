// Sample agents and the population random agents are drawn from.
#include "checker.h"

#include <algorithm>
#include <fmt/format.h>

namespace culture::sema {

void Checker::check_agents(const syntax::Module& main) {
    std::unordered_map<std::string, SourceRange> names;
    const std::size_t nf = out.features.size();
    for (const syntax::AgentDecl& a : main.agents) {
        const std::size_t errors = diags_.error_count();
        const std::size_t values = (out.agents.size() + 1) * nf;
        if (values > kMaxAgentValues) {
            report(Code::E061, a.name.range,
                   fmt::format("agent `{}` brings the sample agents' feature values to {} ({} "
                               "agents x {} features, defaults included), past the limit of {}",
                               a.name.text, values, out.agents.size() + 1, nf, kMaxAgentValues));
            return;
        }
        auto [it, inserted] = names.try_emplace(a.name.text, a.name.range);
        if (!inserted) {
            report(Code::E020, a.name.range, fmt::format("agent `{}` declared twice", a.name.text));
            note("first declared here", it->second);
        }
        ir::Agent& agent = out.agents.emplace_back();
        agent.name = a.name.text;
        agent.display_name = a.display_name;
        agent.range = a.name.range;
        if (a.budget) {
            if (*a.budget < 0) {
                report(Code::E017, a.budget_range, "a privacy budget cannot be negative");
            } else {
                agent.budget = static_cast<std::int32_t>(*a.budget);
            }
        }
        agent.values = agent_values(a.values, fmt::format("agent `{}`", a.name.text), a.name.range);
        agent_has_error.push_back(diags_.error_count() != errors || diags_.saturated());
    }
}

// The values of an agent's description: each feature given, the others their defaults (E042
// when a feature has none). Sample agents and the agents of expectations share it.
std::vector<std::int32_t> Checker::agent_values(const std::vector<AgentAssignment>& given_values,
                                                const std::string& who, SourceRange where) {
    const std::size_t nf = out.features.size();
    std::vector<std::int32_t> values(nf, 0);
    std::vector<const syntax::Ident*> given(nf, nullptr);
    for (const AgentAssignment& v : given_values) {
        auto f = features.find(v.feature.text);
        if (f == features.end()) {
            report(Code::E022, v.feature.range,
                   fmt::format("unknown feature `{}`{}", v.feature.text,
                               suggest(v.feature.text, features)));
            continue;
        }
        if (given[f->second] != nullptr) {
            report(Code::E043, v.feature.range,
                   fmt::format("{} gives `{}` twice", who, v.feature.text));
            note("first given here", given[f->second]->range);
            continue;
        }
        given[f->second] = &v.feature;
        if (auto value = literal_value(v.value, f->second, "the value")) {
            values[f->second] = *value;
        }
    }
    std::vector<FeatureId> missing;
    for (FeatureId f = 0; f < nf; ++f) {
        if (given[f] != nullptr) {
            continue;
        }
        if (out.features[f].default_value) {
            values[f] = *out.features[f].default_value;
        } else if (out.features[f].type.kind != Type::Kind::Error && !default_written[f]) {
            // (a wrong type or default is reported at the feature, once)
            missing.push_back(f);
        }
    }
    // One error naming every missing feature: one per feature at the same place showed only the
    // first (diagnostics at one range are reported once).
    if (!missing.empty()) {
        constexpr std::size_t kNamed = 10; // a culture of thousands of features: the first ten
        const std::size_t named = std::min(missing.size(), kNamed);
        std::string names;
        for (std::size_t i = 0; i < named; ++i) {
            const bool last = i + 1 == named && named == missing.size();
            names += fmt::format("{}`{}`", i == 0 ? "" : (last ? " and " : ", "),
                                 out.features[missing[i]].name);
        }
        if (named < missing.size()) {
            names += fmt::format(" and {} more", missing.size() - named);
        }
        report(Code::E042, where,
               fmt::format("{} does not give {}, which {} no default", who, names,
                           missing.size() == 1 ? "has" : "have"));
        for (std::size_t i = 0; i < named; ++i) {
            note(fmt::format("`{}` is declared here", out.features[missing[i]].name),
                 out.features[missing[i]].range);
        }
    }
    return values;
}

namespace {

std::string literal_text(const syntax::Literal& l) {
    switch (l.kind) {
    case syntax::Literal::Kind::Int:
        return std::to_string(l.int_value);
    case syntax::Literal::Kind::Bool:
        return l.bool_value ? "true" : "false";
    case syntax::Literal::Kind::Name:
        return l.name.text;
    }
    return {};
}

} // namespace

// The bounds of `uniform LO..HI` as values of feature f: integers for an int; for an enum its
// value names or their ranks (0 for the first value), the reference's "enums by rank".
std::optional<std::pair<std::int64_t, std::int64_t>>
Checker::uniform_bounds(const syntax::Distribution& d, FeatureId f) {
    const ir::Feature& feature = out.features[f];
    const bool is_enum = feature.type.kind == Type::Kind::Enum;
    std::optional<std::int64_t> bound[2];
    bool bad = false;
    const syntax::Literal* literals[2] = {&d.low, &d.high};
    for (int i = 0; i < 2; ++i) {
        const syntax::Literal& l = *literals[i];
        if (l.kind == syntax::Literal::Kind::Int) {
            bound[i] = l.int_value;
        } else if (is_enum && l.kind == syntax::Literal::Kind::Name) {
            if (auto rank = literal_value(l, f, "a bound of the uniform range")) {
                bound[i] = *rank;
            } else {
                bad = true; // reported, with the enum's values
            }
        } else {
            report(Code::E038, l.range,
                   fmt::format("`{}` is an int: the bounds of `uniform` are integers in {}..{}",
                               feature.name, feature.min, feature.max));
            bad = true;
        }
    }
    if (bad) {
        return std::nullopt;
    }
    const std::int64_t low = *bound[0];
    const std::int64_t high = *bound[1];
    if (low <= high && (low < feature.min || high > feature.max)) {
        report(Code::E038, d.range,
               fmt::format("uniform {}..{} leaves the domain of `{}` ({}..{}{})", low, high,
                           feature.name, feature.min, feature.max, is_enum ? ", by rank" : ""));
        return std::nullopt;
    }
    return std::pair{low, high};
}

void Checker::check_population(const syntax::Module& main) {
    const std::size_t nf = out.features.size();
    ir::Population& pop = out.population;
    pop.features.resize(nf);
    // A feature without a distribution takes its default, else is uniform over its domain: the
    // rule of agents::feature_distribution (runtime/agents), written into the compiled culture.
    for (FeatureId f = 0; f < nf; ++f) {
        if (out.features[f].default_value) {
            pop.features[f].kind = ir::Distribution::Kind::Fixed;
            pop.features[f].low = pop.features[f].high = *out.features[f].default_value;
        } else {
            pop.features[f].kind = ir::Distribution::Kind::Uniform;
            pop.features[f].low = out.features[f].min;
            pop.features[f].high = out.features[f].max;
        }
    }
    if (main.populations.empty()) {
        return;
    }
    for (std::size_t i = 1; i < main.populations.size(); ++i) {
        report(Code::E020, main.populations[i].range, "population declared twice");
        note("first declared here", main.populations[0].range);
    }
    const syntax::PopulationDecl& p = main.populations[0];
    pop.declared = true;
    std::vector<const syntax::Ident*> given(nf, nullptr);
    for (const auto& fd : p.features) {
        auto found = features.find(fd.feature.text);
        if (found == features.end()) {
            report(Code::E022, fd.feature.range,
                   fmt::format("unknown feature `{}`{}", fd.feature.text,
                               suggest(fd.feature.text, features)));
            continue;
        }
        const FeatureId f = found->second;
        if (given[f] != nullptr) {
            report(Code::E043, fd.feature.range,
                   fmt::format("the population gives `{}` twice", fd.feature.text));
            note("first given here", given[f]->range);
            continue;
        }
        given[f] = &fd.feature;
        const ir::Feature& feature = out.features[f];
        if (feature.type.kind == Type::Kind::Error) {
            continue; // its type is wrong (reported): its domain is unknown, so is any range
        }
        const syntax::Distribution& d = fd.distribution;
        ir::Distribution& dist = pop.features[f];
        switch (d.kind) {
        case syntax::Distribution::Kind::Uniform: {
            if (feature.type.kind == Type::Kind::Bool) {
                report(Code::E044, d.range,
                       fmt::format("`{}` is a bool: give weights, {{ true: 1, false: 3 }}",
                                   feature.name));
                break;
            }
            const std::optional<std::pair<std::int64_t, std::int64_t>> bounds =
                uniform_bounds(d, f);
            if (!bounds) {
                break;
            }
            const auto [low, high] = *bounds;
            if (low > high) {
                report(Code::E036, d.range,
                       fmt::format("empty range {}..{}: the low bound is above the high bound{}",
                                   literal_text(d.low), literal_text(d.high),
                                   feature.type.kind == Type::Kind::Enum
                                       ? " (enum values rank in the order they are declared)"
                                       : ""));
                break;
            }
            dist.kind = ir::Distribution::Kind::Uniform;
            dist.low = static_cast<std::int32_t>(low);
            dist.high = static_cast<std::int32_t>(high);
            break;
        }
        case syntax::Distribution::Kind::Weighted: {
            if (feature.type.kind == Type::Kind::Int) {
                report(Code::E044, d.range,
                       fmt::format("`{}` is an int: use `uniform LO..HI` or a fixed value",
                                   feature.name));
                break;
            }
            dist.kind = ir::Distribution::Kind::Weighted;
            dist.weights.assign(
                static_cast<std::size_t>(std::int64_t{feature.max} - feature.min + 1), 0.0);
            std::vector<const syntax::Literal*> seen(dist.weights.size(), nullptr);
            double total = 0;
            for (const syntax::Distribution::Weight& w : d.weights) {
                auto v = literal_value(w.value, f, "a weighted value");
                if (!v) {
                    continue;
                }
                const auto slot = static_cast<std::size_t>(*v - feature.min);
                if (seen[slot] != nullptr) {
                    report(Code::E043, w.value.range, "value weighted twice");
                    note("first weighted here", seen[slot]->range);
                    continue;
                }
                seen[slot] = &w.value;
                if (w.weight < 0) {
                    report(Code::E045, w.weight_range, "a weight cannot be negative");
                    continue;
                }
                dist.weights[slot] = w.weight;
                total += w.weight;
            }
            if (!(total > 0)) {
                report(Code::E045, d.range, "every weight is zero: nothing can be drawn");
            }
            break;
        }
        case syntax::Distribution::Kind::Fixed:
            if (auto v = literal_value(d.fixed, f, "the fixed value")) {
                dist.kind = ir::Distribution::Kind::Fixed;
                dist.low = dist.high = *v;
            }
            break;
        }
    }
    std::size_t operations = 0; // of the constraints so far (kMaxPopulationOperations)
    for (const syntax::ExprPtr& c : p.constraints) {
        ExprContext ctx;
        ctx.allow_other = false;
        ctx.other_code = Code::E041;
        ctx.what = "a population constraint";
        ctx.where = c->range;
        const ExprId id = check_verifier(*c, Env{}, ctx);
        operations += std::max<std::size_t>(id == ir::kNoExpr ? 0 : out.exprs[id].size, ctx.nodes);
        if (operations > kMaxPopulationOperations) {
            report(Code::E060, c->range,
                   fmt::format("the population's `require` constraints add up to {} operations "
                               "here (helpers expanded), past the limit of {}: they are "
                               "evaluated for every candidate agent (up to 65,536 by `check`, up "
                               "to 10,000 per drawn agent)",
                               operations, kMaxPopulationOperations));
            break;
        }
        if (id != ir::kNoExpr) {
            pop.constraints.push_back(id);
            pop.constraint_ranges.push_back(c->range);
        }
    }
}

} // namespace culture::sema
