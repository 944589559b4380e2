// Attack clauses -> the attack relation R. `attacks below` on n arguments states n(n-1)/2
// attacks, so everything here is linear in the attacks produced: targets are deduplicated with
// epoch stamps (no sets), and since attackers are visited in order only each attacker's own
// targets need sorting. The culture's attacks are capped (kMaxCultureAttacks, E059 at the clause
// that crosses it): n(n-1)/2 is 50 million for 10,000 arguments.
#include "checker.h"

#include <algorithm>
#include <fmt/format.h>

namespace culture::sema {

void Checker::check_attacks(const syntax::Module& main) {
    const auto n = static_cast<std::uint32_t>(out.arguments.size());
    std::vector<std::uint32_t> in_clause(n, 0); // == clause epoch: target of this clause
    std::vector<std::uint32_t> excepted(n, 0);  // == clause epoch: removed by `except`
    std::vector<std::uint32_t> named(n, 0);     // == attacker + 1: named explicitly already
    std::vector<SourceRange> named_at(n);
    std::vector<std::uint32_t> in_attacker(n, 0); // == attacker + 1: already a target
    std::uint32_t epoch = 0;
    std::vector<ir::ArgumentId> clause_targets;
    std::vector<ir::ArgumentId> targets;

    auto lookup = [&](const syntax::Ident& name) -> std::optional<ir::ArgumentId> {
        auto it = arguments.find(name.text);
        if (it == arguments.end()) {
            if (features.count(name.text) != 0) {
                report(Code::E052, name.range,
                       fmt::format("`{}` is a feature, not an argument; attacks name arguments",
                                   name.text));
            } else {
                report(Code::E052, name.range,
                       fmt::format("unknown attack target `{}`{}", name.text,
                                   suggest(name.text, arguments)));
            }
            return std::nullopt;
        }
        return it->second;
    };

    for (ir::ArgumentId a = 0; a < n && a < main.arguments.size(); ++a) {
        const syntax::ArgumentDecl& decl = main.arguments[a];
        const bool attacker_motion = out.arguments[a].motion;
        targets.clear();
        for (const syntax::AttacksClause& clause : decl.attacks) {
            ++epoch;
            clause_targets.clear();
            const bool self_excepted =
                std::any_of(clause.except.begin(), clause.except.end(),
                            [&](const syntax::Ident& e) { return e.text == decl.name.text; });
            auto add = [&](ir::ArgumentId t) {
                if (in_clause[t] != epoch) {
                    in_clause[t] = epoch;
                    clause_targets.push_back(t);
                }
            };
            for (const syntax::AttackTarget& target : clause.targets) {
                switch (target.kind) {
                case syntax::AttackTarget::Kind::Name: {
                    auto t = lookup(target.first);
                    if (!t) {
                        break;
                    }
                    if (*t == a) {
                        report(Code::E050, target.range,
                               fmt::format("`{}` attacks itself; an argument cannot defeat "
                                           "itself",
                                           decl.name.text));
                        break;
                    }
                    if (attacker_motion && out.arguments[*t].motion) {
                        report(Code::E051, target.range,
                               fmt::format("motion `{}` attacks motion `{}`; motions cannot "
                                           "attack each other",
                                           decl.name.text, target.first.text));
                        note(fmt::format("`{}` is a motion declared here", target.first.text),
                             argument_names[*t]);
                        break;
                    }
                    if (named[*t] == a + 1) {
                        report(Code::E053, target.range,
                               fmt::format("`{}` attacks `{}` twice", decl.name.text,
                                           target.first.text));
                        note("first stated here", named_at[*t]);
                        break;
                    }
                    named[*t] = a + 1;
                    named_at[*t] = target.range;
                    add(*t);
                    break;
                }
                case syntax::AttackTarget::Kind::Range: {
                    auto first = lookup(target.first);
                    auto last = lookup(target.last);
                    if (!first || !last) {
                        break;
                    }
                    if (*last < *first) {
                        report(Code::E054, target.range,
                               fmt::format("empty range `{}..{}`: `{}` is declared before `{}`",
                                           target.first.text, target.last.text, target.last.text,
                                           target.first.text));
                        break;
                    }
                    if (*first <= a && a <= *last && !self_excepted) {
                        report(Code::E050, target.range,
                               fmt::format("the range `{}..{}` includes `{}` itself; end it "
                                           "before, or add `except {}`",
                                           target.first.text, target.last.text, decl.name.text,
                                           decl.name.text));
                    }
                    for (ir::ArgumentId t = *first; t <= *last; ++t) {
                        if (t != a && !(attacker_motion && out.arguments[t].motion)) {
                            add(t);
                        }
                    }
                    break;
                }
                case syntax::AttackTarget::Kind::Below:
                    for (ir::ArgumentId t = 0; t < a; ++t) {
                        if (!(attacker_motion && out.arguments[t].motion)) {
                            add(t);
                        }
                    }
                    break;
                }
            }
            for (const syntax::Ident& name : clause.except) {
                auto t = lookup(name);
                if (!t) {
                    continue;
                }
                if (*t == a) {
                    continue; // `except X` inside X's own range: the fix suggested above
                }
                if (in_clause[*t] != epoch) {
                    report(Code::E055, name.range,
                           fmt::format("`except {}`: this clause does not attack `{}`", name.text,
                                       name.text));
                    continue;
                }
                excepted[*t] = epoch;
            }
            for (ir::ArgumentId t : clause_targets) {
                if (excepted[t] != epoch && in_attacker[t] != a + 1) {
                    in_attacker[t] = a + 1;
                    targets.push_back(t);
                }
            }
            const std::size_t total = out.attacks.size() + targets.size();
            if (total > kMaxCultureAttacks) {
                // Stop here: expanding the remaining `below`s would cost n^2 even unstored.
                report(Code::E059, clause.range,
                       fmt::format("the culture's attacks add up to {} with this clause "
                                   "(`below` and ranges expanded), past the limit of {} "
                                   "attacks a culture may state",
                                   total, kMaxCultureAttacks));
                return;
            }
        }
        std::sort(targets.begin(), targets.end());
        for (ir::ArgumentId t : targets) {
            out.attacks.push_back({a, t});
        }
    }
}

SourceRange Checker::attack_site(const syntax::Module& main, ir::ArgumentId attacker,
                                 ir::ArgumentId target) const {
    auto id_of = [&](const syntax::Ident& name) -> std::optional<ir::ArgumentId> {
        auto it = arguments.find(name.text);
        return it == arguments.end() ? std::nullopt : std::optional(it->second);
    };
    if (attacker < main.arguments.size()) {
        for (const syntax::AttacksClause& clause : main.arguments[attacker].attacks) {
            for (const syntax::AttackTarget& t : clause.targets) {
                switch (t.kind) {
                case syntax::AttackTarget::Kind::Name:
                    if (id_of(t.first) == target) {
                        return t.range;
                    }
                    break;
                case syntax::AttackTarget::Kind::Range: {
                    auto first = id_of(t.first);
                    auto last = id_of(t.last);
                    if (first && last && *first <= target && target <= *last) {
                        return t.range;
                    }
                    break;
                }
                case syntax::AttackTarget::Kind::Below:
                    if (target < attacker) {
                        return t.range;
                    }
                    break;
                }
            }
        }
    }
    return argument_names.at(attacker);
}

} // namespace culture::sema
