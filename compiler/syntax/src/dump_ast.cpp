// `culture dump --ast`: one declaration per line with its position, expressions as
// S-expressions. Stable text, compared by golden tests.
#include "culture/syntax/parse.h"

#include <fmt/format.h>

namespace culture::syntax {

namespace {

class AstPrinter {
  public:
    explicit AstPrinter(const diagnostics::SourceFile& file) : file_(file) {}

    std::string pos(SourceRange r) const {
        const auto lc = file_.line_column(r.begin);
        return fmt::format("@{}:{}", lc.line, lc.column);
    }

    static std::string quote(const std::string& s) {
        std::string out = "\"";
        for (char c : s) {
            switch (c) {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\t':
                out += "\\t";
                break;
            default:
                out.push_back(c);
            }
        }
        return out + "\"";
    }

    static std::string_view binary_name(BinaryOp op) {
        constexpr std::string_view names[] = {"+", "-", "*", "/", "%", "and", "or", "implies"};
        return names[static_cast<int>(op)];
    }
    static std::string_view compare_name(CompareOp op) {
        constexpr std::string_view names[] = {"==", "!=", "<", "<=", ">", ">="};
        return names[static_cast<int>(op)];
    }

    std::string expr(const Expr& e) const {
        std::string out;
        switch (e.kind) {
        case ExprKind::Int:
            return std::to_string(e.int_value);
        case ExprKind::Bool:
            return e.bool_value ? "true" : "false";
        case ExprKind::Name:
            return e.name.text;
        case ExprKind::SelfFeature:
            return "self." + e.name.text;
        case ExprKind::OtherFeature:
            return "other." + e.name.text;
        case ExprKind::Call:
            out = "(call " + e.name.text;
            break;
        case ExprKind::Unary:
            out = e.unary_op == UnaryOp::Neg ? "(neg" : "(not";
            break;
        case ExprKind::Binary:
            out = fmt::format("({}", binary_name(e.binary_op));
            break;
        case ExprKind::Compare:
            out = fmt::format("({}", compare_name(e.compare_op));
            break;
        case ExprKind::InSet:
            out = "(in-set";
            break;
        case ExprKind::InRange:
            out = "(in-range";
            break;
        case ExprKind::If:
            out = "(if";
            break;
        }
        for (const ExprPtr& operand : e.operands) {
            out += ' ';
            out += expr(*operand);
        }
        return out + ")";
    }

    std::string type(const TypeExpr& t) const {
        switch (t.kind) {
        case TypeExpr::Kind::Int:
            return fmt::format("int {}..{}", t.low, t.high);
        case TypeExpr::Kind::Bool:
            return "bool";
        case TypeExpr::Kind::Enum: {
            std::string out = "enum {";
            for (std::size_t i = 0; i < t.values.size(); ++i) {
                out += i ? ", " : " ";
                out += t.values[i].text;
            }
            return out + " }";
        }
        case TypeExpr::Kind::Named:
            return t.name.text;
        }
        return "?";
    }

    static std::string literal(const Literal& l) {
        switch (l.kind) {
        case Literal::Kind::Int:
            return std::to_string(l.int_value);
        case Literal::Kind::Bool:
            return l.bool_value ? "true" : "false";
        case Literal::Kind::Name:
            return l.name.text;
        }
        return "?";
    }

    static std::string params(const std::vector<Param>& ps) {
        std::string out;
        for (std::size_t i = 0; i < ps.size(); ++i) {
            constexpr std::string_view kinds[] = {"feature", "int", "bool", ""};
            const Param& p = ps[i];
            out += fmt::format("{}{}: {}", i ? ", " : "", p.name.text,
                               p.kind == Param::Kind::Named
                                   ? p.type_name.text
                                   : std::string(kinds[static_cast<int>(p.kind)]));
        }
        return out;
    }

    std::string attacks(const AttacksClause& c) const {
        std::string out = "  attacks";
        for (std::size_t i = 0; i < c.targets.size(); ++i) {
            const AttackTarget& t = c.targets[i];
            out += i ? ", " : " ";
            switch (t.kind) {
            case AttackTarget::Kind::Name:
                out += t.first.text;
                break;
            case AttackTarget::Kind::Range:
                out += t.first.text + ".." + t.last.text;
                break;
            case AttackTarget::Kind::Below:
                out += "below";
                break;
            }
        }
        for (std::size_t i = 0; i < c.except.size(); ++i) {
            out += i ? ", " : " except ";
            out += c.except[i].text;
        }
        return out + fmt::format(" {}\n", pos(c.range));
    }

    std::string print(const Module& m) const {
        std::string out;
        if (m.kind == Module::Kind::Culture) {
            out += fmt::format("culture {} {} {}\n", m.name.text, quote(m.description),
                               pos(m.header_range));
        } else if (m.kind == Module::Kind::Module) {
            out += fmt::format("module {} {}\n", m.name.text, pos(m.header_range));
        }
        for (const ImportDecl& i : m.imports) {
            out += fmt::format("import {} {}\n", i.module, pos(i.range));
        }
        if (m.accounting) {
            out += fmt::format("accounting {} {}\n", m.accounting->text, pos(m.accounting->range));
        }
        if (m.budget) {
            out += fmt::format("budget {} {}\n", *m.budget, pos(m.budget_range));
        }
        for (const TypeDecl& t : m.types) {
            out += fmt::format("type {} = {} {}\n", t.name.text, type(t.type), pos(t.range));
        }
        for (const FeatureDecl& f : m.features) {
            out += fmt::format("feature {}: {}", f.name.text, type(f.type));
            if (f.cost) {
                out += fmt::format(" cost {}", *f.cost);
            }
            if (f.default_value) {
                out += " default " + literal(*f.default_value);
            }
            if (!f.label.empty()) {
                out += " label " + quote(f.label);
            }
            if (!f.unit.empty()) {
                out += " unit " + quote(f.unit);
                if (f.unit_plural != f.unit) {
                    out += ", " + quote(f.unit_plural);
                }
            }
            if (!f.phrase_true.empty()) {
                out += " phrase " + quote(f.phrase_true) + ", " + quote(f.phrase_false);
            }
            out += fmt::format(" {}\n", pos(f.range));
        }
        for (const TemplateDecl& t : m.templates) {
            out += fmt::format("template {}({}) {}\n", t.name.text, params(t.params), pos(t.range));
            if (t.hypothesis) {
                out += fmt::format("  hypothesis {} {}\n", expr(*t.hypothesis),
                                   pos(t.hypothesis->range));
            }
            if (t.fact) {
                out += fmt::format("  fact {} {}\n", expr(*t.fact), pos(t.fact->range));
            }
        }
        for (const DefDecl& d : m.defs) {
            out += fmt::format("def {}({}) = {} {}\n", d.name.text, params(d.params),
                               d.body ? expr(*d.body) : "?", pos(d.range));
        }
        for (const ArgumentDecl& a : m.arguments) {
            out += fmt::format("{} {} {}", a.motion ? "motion" : "argument", a.name.text,
                               quote(a.sentence));
            if (!a.hypothesis_sentence.empty()) {
                out += " hypothesis " + quote(a.hypothesis_sentence);
            }
            if (a.cost.present) {
                out += a.cost.split ? fmt::format(" cost hypothesis {}, fact {}", a.cost.hypothesis,
                                                  a.cost.fact)
                                    : fmt::format(" cost {}", a.cost.hypothesis);
            }
            out += fmt::format(" {}\n", pos(a.range));
            if (a.uses_template) {
                out += fmt::format("  = {}(", a.template_name.text);
                for (std::size_t i = 0; i < a.template_args.size(); ++i) {
                    out += i ? ", " : "";
                    out += expr(*a.template_args[i]);
                }
                out += fmt::format(") {}\n", pos(a.template_range));
            }
            if (a.hypothesis) {
                out += fmt::format("  hypothesis {} {}\n", expr(*a.hypothesis),
                                   pos(a.hypothesis->range));
            }
            if (a.fact) {
                out += fmt::format("  fact {} {}\n", expr(*a.fact), pos(a.fact->range));
            }
            for (const AttacksClause& c : a.attacks) {
                out += attacks(c);
            }
        }
        for (const AgentDecl& a : m.agents) {
            out += fmt::format("agent {}", a.name.text);
            if (!a.display_name.empty()) {
                out += " " + quote(a.display_name);
            }
            if (a.budget) {
                out += fmt::format(" budget {}", *a.budget);
            }
            out += " {";
            for (std::size_t i = 0; i < a.values.size(); ++i) {
                out += fmt::format("{}{} = {}", i ? ", " : " ", a.values[i].feature.text,
                                   literal(a.values[i].value));
            }
            out += fmt::format(" }} {}\n", pos(a.range));
        }
        for (const PopulationDecl& p : m.populations) {
            out += fmt::format("population {}\n", pos(p.range));
            for (const auto& fd : p.features) {
                const Distribution& d = fd.distribution;
                out += fmt::format("  {} ~ ", fd.feature.text);
                switch (d.kind) {
                case Distribution::Kind::Uniform:
                    out += fmt::format("uniform {}..{}", literal(d.low), literal(d.high));
                    break;
                case Distribution::Kind::Weighted:
                    out += "{";
                    for (std::size_t i = 0; i < d.weights.size(); ++i) {
                        out += fmt::format("{}{}: {}", i ? ", " : " ", literal(d.weights[i].value),
                                           d.weights[i].weight);
                    }
                    out += " }";
                    break;
                case Distribution::Kind::Fixed:
                    out += literal(d.fixed);
                    break;
                }
                out += fmt::format(" {}\n", pos(d.range));
            }
            for (const ExprPtr& c : p.constraints) {
                out += fmt::format("  require {} {}\n", expr(*c), pos(c->range));
            }
        }
        for (const ExpectDecl& e : m.expectations) {
            out += expectation(e);
        }
        return out;
    }

  private:
    std::string expect_agent(const ExpectAgent& a) const {
        if (!a.inline_description) {
            return a.name.text;
        }
        std::string out = "{";
        for (std::size_t i = 0; i < a.values.size(); ++i) {
            out += fmt::format("{}{} = {}", i ? ", " : " ", a.values[i].feature.text,
                               literal(a.values[i].value));
        }
        out += " }";
        return out;
    }

    std::string expectation(const ExpectDecl& e) const {
        std::string out = "expect";
        if (!e.description.empty()) {
            out += fmt::format(" {}", quote(e.description));
        }
        out += fmt::format(" {} vs {}", expect_agent(e.pro), expect_agent(e.opp));
        if (e.motion) {
            out += fmt::format(" motion {}", e.motion->text);
        }
        if (e.dialogue) {
            out += " under";
            for (const Ident& s : e.strategies) {
                out += fmt::format(" {}", s.text);
            }
            if (!e.budgets.empty()) {
                out += " budget";
                for (const Literal& b : e.budgets) {
                    out += fmt::format(" {}", literal(b));
                }
            }
        }
        out += fmt::format(": {} wins", e.winner.text);
        if (e.deciding) {
            out += fmt::format(" by {}", e.deciding->text);
        }
        if (e.end) {
            out += fmt::format(", {}", e.end->text);
        }
        return out + fmt::format(" {}\n", pos(e.range));
    }

    const diagnostics::SourceFile& file_;
};

} // namespace

std::string dump_ast(const Module& module, const diagnostics::SourceFile& file) {
    return AstPrinter(file).print(module);
}

} // namespace culture::syntax
