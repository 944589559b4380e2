// Motions and arguments: names, sentences, costs, and verifiers (written out or taken from a
// template).
#include "checker.h"
#include "culture/model/culture.h"

#include <algorithm>
#include <fmt/format.h>

namespace culture::sema {

namespace {

std::int32_t checked_cost(Checker& c, std::int64_t value, SourceRange where) {
    if (value < 0) {
        c.report(Code::E045, where, "a privacy cost cannot be negative");
        return 0;
    }
    return static_cast<std::int32_t>(value);
}

// Charges a checked verifier to the culture's budget of operations (kMaxCultureOperations):
// its tree as codegen writes it, or the nodes made when it failed. False, with E060 at the
// verifier, when the budget runs out: the caller then checks no more verifiers.
bool charge(Checker& c, const ExprContext& ctx, ExprId id, std::size_t& total) {
    const std::size_t size = id == ir::kNoExpr ? 0 : c.out.exprs[id].size;
    total += std::max(size, ctx.nodes);
    if (total <= kMaxCultureOperations) {
        return true;
    }
    c.report(Code::E060, ctx.where,
             fmt::format("the verifiers add up to {} operations with {} (helpers and templates "
                         "expanded), past the limit of {} operations for all the verifiers of a "
                         "culture",
                         total, ctx.what, kMaxCultureOperations));
    return false;
}

} // namespace

void Checker::check_arguments(const syntax::Module& main) {
    // Names first: attack targets and ranges may refer to arguments declared later.
    for (const syntax::ArgumentDecl& a : main.arguments) {
        auto [it, inserted] =
            arguments.try_emplace(a.name.text, static_cast<ir::ArgumentId>(out.arguments.size()));
        if (!inserted) {
            report(Code::E020, a.name.range,
                   fmt::format("argument `{}` declared twice", a.name.text));
            note("first declared here", argument_names[it->second]);
        }
        ir::Argument& arg = out.arguments.emplace_back();
        arg.name = a.name.text;
        arg.sentence = a.sentence;
        arg.hypothesis_sentence = a.hypothesis_sentence;
        arg.motion = a.motion;
        arg.range = a.name.range;
        if (a.cost.present) {
            arg.hypothesis_cost = checked_cost(*this, a.cost.hypothesis, a.cost.range);
            arg.fact_cost = checked_cost(*this, a.cost.fact, a.cost.range);
        }
        argument_names.push_back(a.name.range);
    }
    bool any_motion = false;
    std::size_t operations = 0; // of every verifier so far (kMaxCultureOperations)
    bool exhausted = false;
    for (std::size_t i = 0; i < main.arguments.size(); ++i) {
        const syntax::ArgumentDecl& a = main.arguments[i];
        ir::Argument& arg = out.arguments[i];
        if (a.motion) {
            any_motion = true;
            if (a.cost.split) {
                report(Code::E039, a.cost.range,
                       "a motion has no verified fact; give it one `cost N`");
            }
            continue;
        }
        if (exhausted) {
            continue; // reported at the verifier that crossed the budget
        }
        ExprContext hypothesis_ctx;
        hypothesis_ctx.allow_other = false;
        hypothesis_ctx.what = fmt::format("the hypothesis of `{}`", a.name.text);
        ExprContext fact_ctx;
        fact_ctx.what = fmt::format("the fact of `{}`", a.name.text);
        if (a.uses_template) {
            auto t = templates.find(a.template_name.text);
            if (t == templates.end()) {
                report(Code::E021, a.template_name.range,
                       defs.count(a.template_name.text) != 0
                           ? fmt::format("`{}` is a helper (def), not a template; write the "
                                         "verifiers in a body: {{ fact: {}(...) }}",
                                         a.template_name.text, a.template_name.text)
                           : fmt::format("unknown template `{}`{}", a.template_name.text,
                                         stdlib_hint(a.template_name.text).empty()
                                             ? suggest(a.template_name.text, templates)
                                             : stdlib_hint(a.template_name.text)));
                continue;
            }
            const syntax::TemplateDecl& tmpl = *t->second;
            if (!template_has_fact(tmpl)) {
                continue;
            }
            Env bound;
            ExprContext args_ctx;
            args_ctx.allow_other = false;
            args_ctx.what = fmt::format("an argument of template `{}`", tmpl.name.text);
            if (!bind_params(tmpl.params, a.template_args, a.template_range, tmpl.name.range,
                             tmpl.name.text, Env{}, args_ctx, bound)) {
                continue;
            }
            hypothesis_ctx.where = arg.hypothesis_range =
                tmpl.hypothesis ? tmpl.hypothesis->range : a.template_range;
            fact_ctx.where = arg.fact_range = tmpl.fact->range;
            expansions.push_back({a.template_range, fmt::format("template `{}`", tmpl.name.text)});
            if (tmpl.hypothesis) {
                arg.hypothesis = check_verifier(*tmpl.hypothesis, bound, hypothesis_ctx);
                exhausted = !charge(*this, hypothesis_ctx, arg.hypothesis, operations);
            }
            if (!exhausted) {
                arg.fact = check_verifier(*tmpl.fact, bound, fact_ctx);
                exhausted = !charge(*this, fact_ctx, arg.fact, operations);
            }
            expansions.pop_back();
            continue;
        }
        if (a.hypothesis) {
            hypothesis_ctx.where = arg.hypothesis_range = a.hypothesis->range;
            arg.hypothesis = check_verifier(*a.hypothesis, Env{}, hypothesis_ctx);
            exhausted = !charge(*this, hypothesis_ctx, arg.hypothesis, operations);
            if (exhausted) {
                continue;
            }
        }
        if (!a.fact) {
            report(Code::E039, a.name.range,
                   fmt::format("argument `{}` needs a `fact:` verifier (what must hold for it "
                               "to be verified)",
                               a.name.text));
        } else {
            fact_ctx.where = arg.fact_range = a.fact->range;
            arg.fact = check_verifier(*a.fact, Env{}, fact_ctx);
            exhausted = !charge(*this, fact_ctx, arg.fact, operations);
        }
    }
    if (!any_motion && main.kind == syntax::Module::Kind::Culture) {
        report(Code::E056, main.header_range,
               "the culture declares no motion: add `motion NAME \"sentence\"`, the claim a "
               "dialogue is about");
    }
}

bool Checker::template_has_fact(const syntax::TemplateDecl& t) {
    if (!t.fact) {
        report(Code::E039, t.name.range,
               fmt::format("template `{}` needs a `fact:` verifier", t.name.text));
    }
    return t.fact != nullptr;
}

// Spending is counted in int32 (model::kMaxTotalCost): a culture whose costs could add up past
// it is refused here, at the declaration where the running total crosses the limit, rather than
// by the loader of the .cbin that `build` would write or by a dialogue that silently overflows.
void Checker::check_cost_totals(const syntax::Module& main) {
    auto over = [&](std::int64_t total, SourceRange where, std::string_view what) {
        report(Code::E047, where,
               fmt::format("the {} add up to {} here, past the limit of {} (2^31 - 1) that "
                           "privacy spending is counted in",
                           what, total, model::kMaxTotalCost));
    };
    std::int64_t feature_total = 0;
    for (const syntax::FeatureDecl& f : main.features) {
        feature_total += f.cost && *f.cost > 0 ? *f.cost : 0;
        if (feature_total > model::kMaxTotalCost) {
            over(feature_total, f.cost_range, "feature costs");
            break;
        }
    }
    std::int64_t argument_total = 0;
    for (std::size_t i = 0; i < main.arguments.size() && i < out.arguments.size(); ++i) {
        const ir::Argument& a = out.arguments[i];
        argument_total += model::spendable_cost(a.hypothesis_cost, a.fact_cost, a.motion);
        if (argument_total > model::kMaxTotalCost) {
            over(argument_total, main.arguments[i].cost.range,
                 "argument costs (each hypothesis and fact counted once per side)");
            break;
        }
    }
}

} // namespace culture::sema
