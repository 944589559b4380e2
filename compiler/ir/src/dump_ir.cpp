// `culture dump --ir`: the checked culture, stable text for golden tests.
#include "culture/ir/culture_ir.h"

#include <fmt/format.h>

namespace culture::ir {

int arity(Op op) {
    switch (op) {
    case Op::Const:
    case Op::LoadSelf:
    case Op::LoadOther:
        return 0;
    case Op::Neg:
    case Op::Not:
    case Op::Abs:
        return 1;
    case Op::Select:
        return 3;
    default:
        return 2;
    }
}

namespace {

constexpr std::string_view kOpNames[] = {
    "const", "self", "other", "neg", "not", "abs", "+", "-",  "*",   "/",  "%",
    "min",   "max",  "==",    "!=",  "<",   "<=",  ">", ">=", "and", "or", "if",
};

} // namespace

std::string type_name(const Culture& c, Type t) {
    switch (t.kind) {
    case Type::Kind::Int:
        return "int";
    case Type::Kind::Bool:
        return "bool";
    case Type::Kind::Enum:
        return c.enums.at(t.enum_id).name;
    case Type::Kind::Error:
        return "<error>";
    }
    return "?";
}

std::string value_name(const Culture& c, Type t, std::int32_t v) {
    if (t.kind == Type::Kind::Enum) {
        const auto& values = c.enums.at(t.enum_id).values;
        if (v >= 0 && static_cast<std::size_t>(v) < values.size()) {
            return values[static_cast<std::size_t>(v)];
        }
    }
    if (t.kind == Type::Kind::Bool) {
        return v != 0 ? "true" : "false";
    }
    return std::to_string(v);
}

namespace {

// A string as a literal: quotes, backslashes and newlines escaped, so one item stays one line.
std::string quoted(const std::string& text) {
    std::string out = "\"";
    for (char ch : text) {
        if (ch == '"' || ch == '\\') {
            out.push_back('\\');
            out.push_back(ch);
        } else if (ch == '\n') {
            out += "\\n";
        } else {
            out.push_back(ch);
        }
    }
    out += '"';
    return out;
}

void dump_expr_into(const Culture& c, ExprId id, std::string& out) {
    const Expr& e = c.exprs.at(id);
    switch (e.op) {
    case Op::Const:
        out += value_name(c, e.type, e.value);
        return;
    case Op::LoadSelf:
        out += "self." + c.features.at(e.feature).name;
        return;
    case Op::LoadOther:
        out += "other." + c.features.at(e.feature).name;
        return;
    default:
        break;
    }
    out += '(';
    out += kOpNames[static_cast<int>(e.op)];
    for (int i = 0; i < arity(e.op); ++i) {
        out += ' ';
        dump_expr_into(c, e.operands[static_cast<std::size_t>(i)], out);
    }
    out += ')';
}

} // namespace

std::string dump_expr(const Culture& c, ExprId id) {
    std::string out;
    if (id == kNoExpr) {
        return "true";
    }
    dump_expr_into(c, id, out);
    return out;
}

std::string dump(const Culture& c) {
    std::string out = fmt::format("culture {} {}\n", c.name, quoted(c.description));
    out += fmt::format("accounting {}\n",
                       c.accounting == Accounting::PerArgument ? "per_argument" : "per_feature");
    if (c.budget) {
        out += fmt::format("budget {}\n", *c.budget);
    }
    for (std::size_t i = 0; i < c.enums.size(); ++i) {
        out += fmt::format("enum {} {} {{ {} }}\n", i + 1, c.enums[i].name,
                           fmt::join(c.enums[i].values, ", "));
    }
    for (std::size_t i = 0; i < c.features.size(); ++i) {
        const Feature& f = c.features[i];
        out += fmt::format("feature {} {}: {} {}..{} cost {}", i + 1, f.name, type_name(c, f.type),
                           value_name(c, f.type, f.min), value_name(c, f.type, f.max), f.cost);
        if (f.default_value) {
            out += " default " + value_name(c, f.type, *f.default_value);
        }
        out += '\n';
    }
    for (std::size_t i = 0; i < c.arguments.size(); ++i) {
        const Argument& a = c.arguments[i];
        // Per feature, the arguments' own costs are never charged (W006): say so instead.
        const bool per_feature = c.accounting == Accounting::PerFeature;
        if (a.motion) {
            out += fmt::format("motion {} {} cost {} {}\n", i + 1, a.name,
                               per_feature ? 0 : a.hypothesis_cost, quoted(a.sentence));
            continue;
        }
        out += fmt::format("argument {} {} cost {} {}\n", i + 1, a.name,
                           per_feature ? std::string("per_feature")
                                       : fmt::format("{}/{}", a.hypothesis_cost, a.fact_cost),
                           quoted(a.sentence));
        out += "  hypothesis: " + dump_expr(c, a.hypothesis) + "\n";
        out += "  fact: " + dump_expr(c, a.fact) + "\n";
    }
    out += fmt::format("attacks ({}):\n", c.attacks.size());
    for (const Attack& a : c.attacks) {
        out += fmt::format("  {} -> {}\n", c.arguments.at(a.attacker).name,
                           c.arguments.at(a.target).name);
    }
    for (const Agent& a : c.agents) {
        out += "agent " + a.name + " {";
        for (std::size_t f = 0; f < c.features.size() && f < a.values.size(); ++f) {
            out += fmt::format("{}{} = {}", f ? ", " : " ", c.features[f].name,
                               value_name(c, c.features[f].type, a.values[f]));
        }
        out += " }\n";
    }
    if (c.population.declared) {
        out += "population\n";
        for (std::size_t f = 0; f < c.population.features.size(); ++f) {
            const Distribution& d = c.population.features[f];
            const Feature& feature = c.features.at(f);
            switch (d.kind) {
            case Distribution::Kind::Uniform:
                out += fmt::format("  {} ~ uniform {}..{}\n", feature.name,
                                   value_name(c, feature.type, d.low),
                                   value_name(c, feature.type, d.high));
                break;
            case Distribution::Kind::Weighted:
                out += fmt::format("  {} ~ weights {}\n", feature.name, fmt::join(d.weights, " "));
                break;
            case Distribution::Kind::Fixed:
                out += fmt::format("  {} ~ {}\n", feature.name, value_name(c, feature.type, d.low));
                break;
            }
        }
        for (ExprId e : c.population.constraints) {
            out += "  require " + dump_expr(c, e) + "\n";
        }
    }
    return out;
}

} // namespace culture::ir
