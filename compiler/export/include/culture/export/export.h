#pragma once
// Writers for the expanded argumentation framework of a compiled culture, always in canonical
// order (ids follow Culture::nodes):
//   i23  ICCMA 2023: `p af N`, then `i j` attack lines, 1-based ids (with `#` lines naming the
//        ids; write_i23_plain leaves them out and write_i23_names writes them as a side file);
//   apx  `arg(name).` / `att(a,b).` with node names, ASP terms (clingo, ASPARTIX, Tweety);
//   tgf  node names, `#`, `a b` attack lines;
//   graphml, node-link  GraphML and networkx's node-link JSON, with each node's facts;
//   dot  Graphviz: the culture itself (arguments with costs and sentences, attacks, the motion
//        marked, a legend), or with DotOptions::expanded the expanded framework (hypotheses
//        dashed with their hypothesis sentences, facts filled, pro blue, opp orange);
//   json names, ids, costs, sentences, attacks and verifiers (chunk labels and disassembly);
//   af   the human-readable text of `culture dump --af`.

#include "culture/model/culture.h"

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace culture::exporter {

enum class Format : std::uint8_t { I23, Apx, Dot, Json, Tgf, GraphML, NodeLink };

std::optional<Format> parse_format(std::string_view name);

std::string write_i23(const model::Culture& culture);
std::string write_apx(const model::Culture& culture);
struct DotOptions {
    bool expanded = false; // every node of the expansion instead of the culture's arguments
    // The sentence a hypothesis node shows (the driver gives explain::hypothesis_sentence, which
    // this library does not link). Null: the argument's own `hypothesis` sentence, else its
    // sentence.
    std::function<std::string(const model::Argument&)> hypothesis_sentence;
};
std::string write_dot(const model::Culture& culture, const DotOptions& options = {});
// verifier_sources (CompileOutput::verifier_sources, when compiling from source): each chunk's
// source text, written as the chunk's "source" (absent for a missing hypothesis).
std::string write_json(const model::Culture& culture,
                       const std::vector<std::string>* verifier_sources = nullptr);
std::string write_i23_plain(const model::Culture& culture); // no comment lines
std::string write_i23_names(const model::Culture& culture); // "ID NAME" per line
std::string write_tgf(const model::Culture& culture);
std::string write_graphml(const model::Culture& culture);
std::string write_node_link(const model::Culture& culture);
std::string write(const model::Culture& culture, Format format);

// `culture dump --af`: base culture, then every expanded node with id, cost, verifier and
// attacks, then the attack list.
std::string write_af(const model::Culture& culture);

// An apx identifier that is also an ASP term, so that clingo with the ASPARTIX encodings reads
// the file: the name itself when it is an ASP constant (a lower-case letter, then letters,
// digits, `_`), otherwise an ASP string, quoted with `"` and `\` escaped (`"Seat.H.pro"`).
std::string apx_name(std::string_view name);

} // namespace culture::exporter
