#include "transformer.h"

#include <fmt/format.h>

namespace culture::syntax {

using diagnostics::Code;

SourceRange Transformer::range(antlr4::Token* token) const {
    if (token == nullptr) {
        return {id_, 0, 0};
    }
    const auto begin = static_cast<std::uint32_t>(token->getStartIndex());
    if (token->getType() == antlr4::Token::EOF) {
        return {id_, begin, begin};
    }
    return {id_, begin, static_cast<std::uint32_t>(token->getStopIndex() + 1)};
}

SourceRange Transformer::range(antlr4::ParserRuleContext* ctx) const {
    if (ctx == nullptr || ctx->getStart() == nullptr) {
        return {id_, 0, 0};
    }
    SourceRange r = range(ctx->getStart());
    if (antlr4::Token* stop = ctx->getStop();
        stop != nullptr && stop->getType() != antlr4::Token::EOF &&
        stop->getStopIndex() + 1 >= r.begin && stop->getStartIndex() >= r.begin) {
        r.end = static_cast<std::uint32_t>(stop->getStopIndex() + 1);
    }
    return r;
}

SourceRange Transformer::range(antlr4::tree::TerminalNode* node) const {
    return node == nullptr ? SourceRange{id_, 0, 0} : range(node->getSymbol());
}

std::string_view Transformer::text(antlr4::tree::TerminalNode* node) const {
    const SourceRange r = range(node);
    if (node == nullptr || r.end <= r.begin || r.end > file_.text().size()) {
        return {};
    }
    return std::string_view(file_.text()).substr(r.begin, r.end - r.begin);
}

bool Transformer::conjured(antlr4::tree::TerminalNode* node) {
    return node == nullptr || dynamic_cast<antlr4::tree::ErrorNode*>(node) != nullptr ||
           node->getSymbol() == nullptr || node->getSymbol()->getTokenIndex() == INVALID_INDEX;
}

Ident Transformer::ident(antlr4::tree::TerminalNode* node) const {
    return {std::string(text(node)), range(node)};
}

Ident Transformer::ident(antlr4::ParserRuleContext* name) const {
    if (name == nullptr || name->children.size() != 1) {
        return {std::string(), range(static_cast<antlr4::Token*>(nullptr))};
    }
    return ident(dynamic_cast<antlr4::tree::TerminalNode*>(name->children[0]));
}

Module Transformer::transformFile(P::File_Context& ctx) {
    Module out;
    out.file = id_;
    bool first = true;
    for (P::DeclarationContext* decl : ctx.declaration()) {
        if (decl != nullptr) {
            transformDeclaration(*decl, out, first);
            first = false;
        }
    }
    if (!header_seen_) {
        const SourceRange where{id_, 0, 0};
        diags_.report(Code::E010, where,
                      "missing `culture NAME` header: a culture file starts with `culture NAME "
                      "\"description\"` (a module with `module a.b`)");
    }
    return out;
}

void Transformer::transformDeclaration(P::DeclarationContext& ctx, Module& out, bool first) {
    auto only_in_culture = [&](antlr4::ParserRuleContext* decl, std::string_view what) {
        if (module_) {
            diags_.report(Code::E012, range(decl),
                          fmt::format("a module cannot declare {}; only `type`, `def`, "
                                      "`template` and `import`",
                                      what));
            return false;
        }
        return true;
    };
    if (auto* c = ctx.cultureDecl()) {
        transformHeader(*c, out, first);
    } else if (auto* m = ctx.moduleDecl()) {
        transformHeader(*m, out, first);
    } else if (auto* i = ctx.importDecl()) {
        out.imports.push_back(transformImport(*i));
    } else if (auto* a = ctx.accountingDecl()) {
        if (only_in_culture(a, "an accounting mode")) {
            if (out.accounting) {
                diags_.report(Code::E017, range(a), "accounting declared twice");
                diags_.note("first declared here", out.accounting->range);
            } else if (a->name() != nullptr) {
                out.accounting = ident(a->name());
            }
        }
    } else if (auto* b = ctx.budgetDecl()) {
        if (only_in_culture(b, "a budget")) {
            if (out.budget) {
                diags_.report(Code::E017, range(b), "budget declared twice");
                diags_.note("first declared here", out.budget_range);
            } else {
                out.budget = transformSignedInt(b->signedInt());
                out.budget_range = range(b);
            }
        }
    } else if (auto* t = ctx.typeDecl()) {
        out.types.push_back(transformTypeDecl(*t));
    } else if (auto* f = ctx.featureDecl()) {
        if (only_in_culture(f, "features")) {
            out.features.push_back(transformFeature(*f));
        }
    } else if (auto* mo = ctx.motionDecl()) {
        if (only_in_culture(mo, "motions")) {
            out.arguments.push_back(transformMotion(*mo));
        }
    } else if (auto* ar = ctx.argumentDecl()) {
        if (only_in_culture(ar, "arguments")) {
            out.arguments.push_back(transformArgument(*ar));
        }
    } else if (auto* te = ctx.templateDecl()) {
        out.templates.push_back(transformTemplate(*te));
    } else if (auto* d = ctx.defDecl()) {
        out.defs.push_back(transformDef(*d));
    } else if (auto* ag = ctx.agentDecl()) {
        if (only_in_culture(ag, "agents")) {
            out.agents.push_back(transformAgent(*ag));
        }
    } else if (auto* p = ctx.populationDecl()) {
        if (only_in_culture(p, "a population")) {
            out.populations.push_back(transformPopulation(*p));
        }
    } else if (auto* e = ctx.expectDecl()) {
        if (only_in_culture(e, "expectations")) {
            out.expectations.push_back(transformExpect(*e));
        }
    }
}

void Transformer::transformHeader(antlr4::ParserRuleContext& ctx, Module& out, bool first) {
    const SourceRange where = range(&ctx);
    if (header_seen_) {
        diags_.report(Code::E011, where, "a file has exactly one `culture` or `module` header");
        diags_.note("the header is here", out.header_range);
        return;
    }
    header_seen_ = true;
    out.header_range = where;
    if (!first) {
        diags_.report(Code::E011, where,
                      "the `culture`/`module` header must come before every declaration");
    }
    if (auto* c = dynamic_cast<P::CultureDeclContext*>(&ctx)) {
        out.kind = Module::Kind::Culture;
        out.name = ident(c->name());
        if (c->STRING() != nullptr) {
            out.description = transformString(c->STRING());
        }
    } else if (auto* m = dynamic_cast<P::ModuleDeclContext*>(&ctx)) {
        out.kind = Module::Kind::Module;
        module_ = true;
        out.name = {transformDottedName(m->dottedName()), range(m->dottedName())};
    }
}

std::string Transformer::transformDottedName(P::DottedNameContext* ctx) {
    std::string name;
    if (ctx == nullptr) {
        return name;
    }
    for (auto* part : ctx->name()) {
        if (!name.empty()) {
            name += '.';
        }
        name += ident(part).text;
    }
    return name;
}

ImportDecl Transformer::transformImport(P::ImportDeclContext& ctx) {
    return {transformDottedName(ctx.dottedName()), range(&ctx)};
}

TypeDecl Transformer::transformTypeDecl(P::TypeDeclContext& ctx) {
    return {ident(ctx.typeName()), transformTypeExpr(ctx.typeExpr()), range(&ctx)};
}

FeatureDecl Transformer::transformFeature(P::FeatureDeclContext& ctx) {
    FeatureDecl out;
    out.name = ident(ctx.name());
    out.type = transformTypeExpr(ctx.typeExpr());
    out.range = range(&ctx);
    SourceRange label_range, unit_range;
    for (P::FeatureOptionContext* option : ctx.featureOption()) {
        if (auto* c = dynamic_cast<P::CostOptionContext*>(option)) {
            if (out.cost) {
                diags_.report(Code::E043, range(option), "the feature's cost is given twice");
                diags_.note("first given here", out.cost_range);
            }
            out.cost = transformSignedInt(c->signedInt());
            out.cost_range = range(option);
        } else if (auto* d = dynamic_cast<P::DefaultOptionContext*>(option)) {
            if (out.default_value) {
                diags_.report(Code::E043, range(option), "the feature's default is given twice");
                diags_.note("first given here", out.default_value->range);
            }
            out.default_value = transformLiteral(d->literal());
        } else if (auto* t = dynamic_cast<P::TextOptionContext*>(option)) {
            transformTextOption(*t, out, label_range, unit_range);
        }
    }
    return out;
}

// `label "..."`, `unit "..." [, "..."]` or `phrase "...", "..."`: words only this position
// gives a meaning.
void Transformer::transformTextOption(P::TextOptionContext& ctx, FeatureDecl& out,
                                      SourceRange& label_range, SourceRange& unit_range) {
    const std::string_view word = text(ctx.IDENT());
    const std::vector<antlr4::tree::TerminalNode*> strings = ctx.STRING();
    if (strings.empty()) {
        return; // the parser recovered from a missing string (`unit+s "years"`), already reported
    }
    if (strings[0]->getSymbol()->getTokenIndex() != ctx.IDENT()->getSymbol()->getTokenIndex() + 1) {
        // The parser deleted a token to recover (`cost two unit "y"` reads `two` as an option
        // word and deletes `unit`), and said so: the option is its reconstruction, not the
        // author's.
        return;
    }
    const SourceRange where = range(&ctx);
    auto twice = [&](std::string_view what, SourceRange first) {
        diags_.report(Code::E043, where, fmt::format("the feature's {} is given twice", what));
        diags_.note("first given here", first);
    };
    if (word == "label") {
        if (strings.size() > 1) {
            diags_.report(Code::E001, range(strings[1]),
                          "a label is one string; only `unit` takes a singular and a plural");
        }
        if (!out.label.empty()) {
            twice("label", label_range);
        }
        out.label = transformString(strings.at(0));
        label_range = where;
    } else if (word == "unit") {
        if (!out.unit.empty()) {
            twice("unit", unit_range);
        }
        out.unit = transformString(strings.at(0));
        out.unit_plural = strings.size() > 1 ? transformString(strings[1]) : out.unit;
        unit_range = where;
    } else if (word == "phrase") {
        if (strings.size() < 2) {
            diags_.report(Code::E001, where,
                          "a `phrase` is two strings: what disclosing true says, then false "
                          "(`phrase \"I have an emergency flag\", \"I have no emergency flag\"`)");
            return;
        }
        if (!out.phrase_true.empty()) {
            twice("phrase", out.phrase_range);
        }
        out.phrase_true = transformString(strings[0]);
        out.phrase_false = transformString(strings[1]);
        out.phrase_range = where;
    } else {
        diags_.report(Code::E001, range(ctx.IDENT()),
                      fmt::format("unknown feature option `{}`: a feature takes `cost N`, "
                                  "`default VALUE`, `label \"...\"`, `unit \"...\"` and (a bool) "
                                  "`phrase \"...\", \"...\"`",
                                  word));
    }
}

CostSpec Transformer::transformCostSpec(P::CostSpecContext* ctx) {
    CostSpec out;
    if (ctx == nullptr) {
        return out;
    }
    out.present = true;
    out.range = range(ctx);
    if (ctx->HYPOTHESIS() == nullptr) {
        out.hypothesis = out.fact = transformSignedInt(ctx->signedInt(0));
    } else {
        out.split = true;
        out.hypothesis = transformSignedInt(ctx->signedInt(0));
        out.fact = transformSignedInt(ctx->signedInt(1));
    }
    return out;
}

ArgumentDecl Transformer::transformMotion(P::MotionDeclContext& ctx) {
    ArgumentDecl out;
    out.motion = true;
    out.name = ident(ctx.name());
    out.sentence = transformString(ctx.STRING());
    out.sentence_range = range(ctx.STRING());
    out.cost = transformCostSpec(ctx.costSpec());
    out.range = range(&ctx);
    for (P::AttacksClauseContext* clause : ctx.attacksClause()) {
        if (clause != nullptr) {
            out.attacks.push_back(transformAttacks(*clause));
        }
    }
    return out;
}

ArgumentDecl Transformer::transformArgument(P::ArgumentDeclContext& ctx) {
    ArgumentDecl out;
    out.name = ident(ctx.name());
    out.sentence = transformString(ctx.STRING());
    out.sentence_range = range(ctx.STRING());
    if (P::HypothesisSentenceContext* h = ctx.hypothesisSentence()) {
        out.hypothesis_sentence = transformString(h->STRING());
    }
    out.cost = transformCostSpec(ctx.costSpec());
    out.range = range(&ctx);
    if (auto* body = ctx.argumentBody()) {
        transformBody(*body, out);
    } else if (auto* use = ctx.templateUse()) {
        transformTemplateUse(*use, out);
    }
    return out;
}

void Transformer::transformBody(P::ArgumentBodyContext& ctx, ArgumentDecl& out) {
    for (P::BodyItemContext* item : ctx.bodyItem()) {
        if (auto* h = dynamic_cast<P::HypothesisItemContext*>(item)) {
            if (out.hypothesis) {
                diags_.report(Code::E040, range(h), "`hypothesis:` given twice");
                diags_.note("first given here", out.hypothesis->range);
                continue;
            }
            out.hypothesis = transformExpr(h->expr());
        } else if (auto* f = dynamic_cast<P::FactItemContext*>(item)) {
            if (out.fact) {
                diags_.report(Code::E040, range(f), "`fact:` given twice");
                diags_.note("first given here", out.fact->range);
                continue;
            }
            out.fact = transformExpr(f->expr());
        } else if (auto* a = dynamic_cast<P::AttacksItemContext*>(item)) {
            if (a->attacksClause() != nullptr) {
                out.attacks.push_back(transformAttacks(*a->attacksClause()));
            }
        }
    }
}

void Transformer::transformTemplateUse(P::TemplateUseContext& ctx, ArgumentDecl& out) {
    out.uses_template = true;
    out.template_name = ident(ctx.name());
    out.template_args = transformCallArgs(ctx.callArgs());
    out.template_range = range(&ctx);
    for (P::AttacksClauseContext* clause : ctx.attacksClause()) {
        if (clause != nullptr) {
            out.attacks.push_back(transformAttacks(*clause));
        }
    }
}

AttacksClause Transformer::transformAttacks(P::AttacksClauseContext& ctx) {
    AttacksClause out;
    out.range = range(&ctx);
    for (P::AttackTargetContext* target : ctx.attackTarget()) {
        if (target != nullptr) {
            out.targets.push_back(transformAttackTarget(*target));
        }
    }
    for (auto* name : ctx.name()) {
        out.except.push_back(ident(name));
    }
    return out;
}

AttackTarget Transformer::transformAttackTarget(P::AttackTargetContext& ctx) {
    AttackTarget out;
    out.range = range(&ctx);
    if (auto* r = dynamic_cast<P::RangeTargetContext*>(&ctx)) {
        out.kind = AttackTarget::Kind::Range;
        out.first = ident(r->name(0));
        out.last = ident(r->name(1));
    } else if (dynamic_cast<P::BelowTargetContext*>(&ctx) != nullptr) {
        out.kind = AttackTarget::Kind::Below;
    } else if (auto* n = dynamic_cast<P::NameTargetContext*>(&ctx)) {
        out.first = ident(n->name());
    }
    return out;
}

TemplateDecl Transformer::transformTemplate(P::TemplateDeclContext& ctx) {
    TemplateDecl out;
    out.name = ident(ctx.name());
    out.params = transformParams(ctx.params());
    out.range = range(&ctx);
    for (P::TemplateItemContext* item : ctx.templateItem()) {
        if (auto* h = dynamic_cast<P::TemplateHypothesisContext*>(item)) {
            if (out.hypothesis) {
                diags_.report(Code::E040, range(h), "`hypothesis:` given twice");
                diags_.note("first given here", out.hypothesis->range);
                continue;
            }
            out.hypothesis = transformExpr(h->expr());
        } else if (auto* f = dynamic_cast<P::TemplateFactContext*>(item)) {
            if (out.fact) {
                diags_.report(Code::E040, range(f), "`fact:` given twice");
                diags_.note("first given here", out.fact->range);
                continue;
            }
            out.fact = transformExpr(f->expr());
        }
    }
    return out;
}

DefDecl Transformer::transformDef(P::DefDeclContext& ctx) {
    DefDecl out;
    out.name = ident(ctx.name());
    out.params = transformParams(ctx.params());
    out.body = transformExpr(ctx.expr());
    out.range = range(&ctx);
    return out;
}

std::vector<Param> Transformer::transformParams(P::ParamsContext* ctx) {
    std::vector<Param> out;
    if (ctx == nullptr) {
        return out;
    }
    for (P::ParamContext* p : ctx->param()) {
        if (p == nullptr) {
            continue;
        }
        Param param;
        param.name = ident(p->name());
        param.range = range(p);
        if (P::ParamTypeContext* type = p->paramType()) {
            if (type->FEATURE() != nullptr) {
                param.kind = Param::Kind::Feature;
            } else if (type->INT_KW() != nullptr) {
                param.kind = Param::Kind::Int;
            } else if (type->BOOL() != nullptr) {
                param.kind = Param::Kind::Bool;
            } else {
                param.kind = Param::Kind::Named;
                param.type_name = ident(type->typeName());
            }
        }
        out.push_back(std::move(param));
    }
    return out;
}

AgentDecl Transformer::transformAgent(P::AgentDeclContext& ctx) {
    AgentDecl out;
    out.name = ident(ctx.name());
    out.range = range(&ctx);
    if (ctx.STRING() != nullptr) {
        out.display_name = transformString(ctx.STRING());
    }
    if (P::AgentBudgetContext* b = ctx.agentBudget()) {
        out.budget = transformSignedInt(b->signedInt());
        out.budget_range = range(b);
    }
    for (P::AssignmentContext* a : ctx.assignment()) {
        if (a != nullptr) {
            out.values.push_back({ident(a->name()), transformLiteral(a->literal())});
        }
    }
    return out;
}

ExpectAgent Transformer::transformExpectAgent(P::ExpectAgentContext* ctx) {
    ExpectAgent out;
    if (ctx == nullptr) {
        return out;
    }
    out.range = range(ctx);
    if (auto* named = dynamic_cast<P::NamedAgentContext*>(ctx)) {
        out.name = ident(named->name());
    } else if (auto* described = dynamic_cast<P::InlineAgentContext*>(ctx)) {
        out.inline_description = true;
        for (P::AssignmentContext* a : described->assignment()) {
            if (a != nullptr) {
                out.values.push_back({ident(a->name()), transformLiteral(a->literal())});
            }
        }
    }
    return out;
}

ExpectDecl Transformer::transformExpect(P::ExpectDeclContext& ctx) {
    ExpectDecl out;
    out.range = range(&ctx);
    if (ctx.STRING() != nullptr) {
        out.description = transformString(ctx.STRING());
    }
    out.pro = transformExpectAgent(ctx.expectAgent(0));
    out.opp = transformExpectAgent(ctx.expectAgent(1));
    if (P::ExpectMotionContext* m = ctx.expectMotion()) {
        out.motion = ident(m->name());
    }
    if (P::ExpectPlayContext* play = ctx.expectPlay()) {
        out.dialogue = true;
        out.play_range = range(play);
        for (P::NameContext* n : play->name()) {
            out.strategies.push_back(ident(n));
        }
        for (P::ExpectBudgetContext* b : play->expectBudget()) {
            if (b == nullptr) {
                continue;
            }
            Literal budget;
            budget.range = range(b);
            if (b->signedInt() != nullptr) {
                budget.kind = Literal::Kind::Int;
                budget.int_value = transformSignedInt(b->signedInt());
            } else {
                budget.kind = Literal::Kind::Name;
                budget.name = ident(b->name());
            }
            out.budgets.push_back(std::move(budget));
        }
    }
    out.winner = ident(ctx.name());
    if (P::ExpectByContext* by = ctx.expectBy()) {
        out.deciding = ident(by->name());
    }
    if (P::ExpectEndContext* end = ctx.expectEnd()) {
        antlr4::tree::TerminalNode* word =
            end->CONVINCED() != nullptr ? end->CONVINCED() : end->CONCEDED();
        if (word != nullptr) {
            out.end = ident(word);
        }
    }
    return out;
}

} // namespace culture::syntax
