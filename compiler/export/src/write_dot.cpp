// Graphviz drawings (export.h, write_dot). Two views, each with a legend:
//   the culture (default): one box per argument with its name, cost and whole sentence, an
//     arrow per attack of the base culture (A -> B: A attacks B), the motion bold and doubled;
//   the expanded framework (DotOptions::expanded): every node of the alteroceptive expansion,
//     hypotheses dashed and unfilled (labelled with the hypothesis sentence), verified facts
//     filled, the proponent's side blue, the opponent's orange (the colours of the paper's
//     figure), each labelled with its id (as i23), name and cost.
// Sentences are wrapped at word boundaries, never cut: what the author wrote is what is drawn.
#include "culture/export/export.h"

#include <fmt/format.h>

namespace culture::exporter {

namespace {

constexpr std::size_t kWrap = 36; // characters per line of a wrapped sentence

std::string dot_string(std::string_view s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') {
            out.push_back('\\');
        }
        if (c == '\n') {
            out += "\\n";
            continue;
        }
        out.push_back(c);
    }
    return out + "\"";
}

// `text` broken into lines of at most kWrap characters at spaces (a longer word stays whole).
std::string wrap(std::string_view text) {
    std::string out, line;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find(' ', start);
        end = end == std::string_view::npos ? text.size() : end;
        const std::string_view word = text.substr(start, end - start);
        if (!line.empty() && line.size() + 1 + word.size() > kWrap) {
            out += line + "\n";
            line.clear();
        }
        if (!word.empty()) {
            if (!line.empty()) {
                line.push_back(' ');
            }
            line.append(word);
        }
        start = end + 1;
    }
    return out + line;
}

std::string hypothesis_text(const model::Argument& a, const DotOptions& options) {
    if (options.hypothesis_sentence) {
        return options.hypothesis_sentence(a);
    }
    return a.hypothesis_sentence.empty() ? a.sentence : a.hypothesis_sentence;
}

// What an argument costs, as the drawing says it.
std::string cost_text(const model::Culture& culture, const model::Argument& a) {
    if (culture.accounting == model::Accounting::PerFeature && !a.hypothesis_discloses.empty()) {
        // What raising it first discloses, and what that costs a speaker who disclosed nothing.
        std::string features;
        for (std::size_t i = 0; i < a.hypothesis_discloses.size(); ++i) {
            features += i == 0 ? "" : ", ";
            features += culture.features[a.hypothesis_discloses[i]].name;
        }
        return fmt::format("discloses {}: cost {}", features,
                           culture.features_cost(a.hypothesis_discloses));
    }
    if (a.motion || culture.accounting == model::Accounting::PerFeature) {
        return "cost 0"; // the motion's label says MOTION already
    }
    return a.hypothesis_cost == a.fact_cost
               ? fmt::format("cost {}", a.fact_cost)
               : fmt::format("hypothesis cost {}, fact cost {}", a.hypothesis_cost, a.fact_cost);
}

// A plaintext node holding the legend's lines (HTML-like label: one row per line).
std::string legend(const std::vector<std::string>& lines) {
    std::string rows;
    for (const std::string& line : lines) {
        rows += fmt::format("<tr><td align=\"left\">{}</td></tr>", line);
    }
    // labelloc=b: under rankdir=BT a cluster's bottom is drawn on top, so the title heads the box.
    return fmt::format(
        "  subgraph cluster_legend {{\n    label=\"legend\"; labelloc=b; fontname=\"Helvetica\"; "
        "fontsize=10; color=\"#999999\";\n    legend [shape=plaintext, "
        "fontsize=9, label=<<table border=\"0\" cellspacing=\"0\">{}</table>>];\n"
        "  }}\n",
        rows);
}

std::string header(const model::Culture& culture, std::string_view title) {
    return fmt::format("digraph {} {{\n  rankdir=BT;\n  labelloc=t; fontname=\"Helvetica\"; "
                       "fontsize=12;\n  label={};\n  node [shape=box, fontname=\"Helvetica\", "
                       "fontsize=10];\n",
                       dot_string(culture.name),
                       dot_string(fmt::format("{}: {}", culture.name, title)));
}

std::string write_culture_view(const model::Culture& culture) {
    std::string out = header(culture, "its arguments and attacks");
    for (const model::Argument& a : culture.arguments) {
        const std::string label = fmt::format("{}{} ({})\n{}", a.motion ? "MOTION " : "", a.name,
                                              cost_text(culture, a), wrap(a.sentence));
        out += fmt::format("  {} [label={}, style={}, fillcolor={}, tooltip={}];\n",
                           dot_string(a.name), dot_string(label),
                           a.motion ? "\"bold,filled\", peripheries=2" : "filled",
                           a.motion ? "\"#c6dbef\"" : "\"#f7f7f7\"", dot_string(a.sentence));
    }
    for (const model::Attack& at : culture.attacks) {
        out += fmt::format("  {} -> {};\n", dot_string(culture.arguments[at.attacker].name),
                           dot_string(culture.arguments[at.target].name));
    }
    out += legend({"a box: an argument, its cost and its sentence",
                   "double border: the motion (what the proponent claims)",
                   "A &#8594; B: A attacks B (each side may raise A against B)",
                   "the expanded framework: culture export --expanded"});
    return out + "}\n";
}

std::string write_expanded_view(const model::Culture& culture, const DotOptions& options) {
    std::string out = header(culture, "the expanded framework");
    for (model::NodeId id = 0; id < culture.nodes.size(); ++id) {
        const model::Node& n = culture.nodes[id];
        const model::Argument& a = culture.arguments[n.argument];
        const bool pro = n.role == model::Role::Pro;
        const bool fact = n.form == model::Form::Fact;
        // The motion bold and doubled; hypotheses dashed and unfilled; facts filled, lighter.
        const std::string style =
            a.motion ? "\"bold,filled\", peripheries=2" : (fact ? "filled" : "dashed");
        const std::string fill =
            !a.motion && !fact ? "white" : (pro ? "\"#c6dbef\"" : "\"#fdd0a2\"");
        // A motion is claimed as it is written: only reasons have a hypothesis form.
        const std::string sentence = fact || a.motion ? a.sentence : hypothesis_text(a, options);
        out += fmt::format(
            "  {} [label={}, style={}, fillcolor={}, color={}, tooltip={}];\n",
            dot_string(culture.node_name(id)),
            dot_string(fmt::format("{}: {} (cost {})\n{}", id + 1, culture.node_name(id),
                                   culture.charged_cost(id), wrap(sentence))),
            style, fill, pro ? "\"#1f77b4\"" : "\"#ff7f0e\"", dot_string(sentence));
    }
    for (const model::Attack& a : culture.node_attacks) {
        out += fmt::format("  {} -> {};\n", dot_string(culture.node_name(a.attacker)),
                           dot_string(culture.node_name(a.target)));
    }
    out += legend({"<font color=\"#1f77b4\">blue</font>: the proponent's (pro) nodes; "
                   "<font color=\"#ff7f0e\">orange</font>: the opponent's (opp)",
                   "dashed, unfilled: a hypothesis (.H), with its hypothesis sentence",
                   "filled: a verified fact (.F); double border: the motion",
                   "A &#8594; B: A attacks B; ids as in i23"});
    return out + "}\n";
}

} // namespace

std::string write_dot(const model::Culture& culture, const DotOptions& options) {
    return options.expanded ? write_expanded_view(culture, options) : write_culture_view(culture);
}

} // namespace culture::exporter
