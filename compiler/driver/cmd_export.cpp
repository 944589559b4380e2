// culture export --format i23|apx|dot|json FILE -o out: the expanded framework for other tools.
// With --pro A --opp B: the pair's ground-truth framework instead (the one omega is decided on:
// every node whose verifier fails for the pair removed), in i23 or apx, with the motion's id.
#include "commands.h"
#include "compile_support.h"
#include "culture/agents/agent_spec.h"
#include "culture/agents/population.h"
#include "culture/base/bitset.h"
#include "culture/dialogue/objective.h"
#include "culture/explain/explain.h"
#include "culture/export/export.h"
#include "culture/io/file.h"
#include "culture/vm/verdicts.h"
#include "strict_options.h"

#include <cerrno>
#include <cstdio>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

namespace culture::driver {

namespace {

struct ExportOptions {
    std::string file;
    std::string format = "i23";
    std::string output = "-"; // - is standard output
    std::string names;        // i23 without comment lines, the ids' names in this side file
    bool expanded = false;    // dot, svg, png: the expanded framework, not the culture
    std::string pro, opp;     // agent specs, as for `culture play`; "draw": from the population
    std::uint64_t seed = 1;
};

// An agent named in the culture, written inline (`name:f=v,...`) or `draw`n as `culture play`
// draws it (proponent agent 0, opponent agent 1 of trial 0). nullopt: the error is printed.
std::optional<model::Agent> pair_agent(const model::Culture& culture, const std::string& spec,
                                       std::string_view role, std::uint64_t seed) {
    agents::Parsed<model::Agent> agent =
        spec == "draw"
            ? agents::draw_agent(culture, std::string(role), seed, 0, role == "pro" ? 0 : 1)
            : agents::parse_agent_spec(culture, spec, culture.agents);
    if (auto* error = std::get_if<agents::SpecError>(&agent)) {
        fmt::print(stderr, "culture export: error: --{}: {}\n", role, error->message);
        return std::nullopt;
    }
    return std::get<model::Agent>(std::move(agent));
}

// The pair's framework: the nodes whose verifiers hold for (pro, opp), renumbered from 1 in
// canonical order, and the attacks between them. With names_file, the i23 text has no comment
// lines and the ids' names ("ID NAME" lines) go to *names_file.
std::string write_pair(const model::Culture& c, const model::Agent& pro, const model::Agent& opp,
                       const std::string& format, std::string* names_file) {
    vm::VerdictEvaluator evaluator(c);
    const std::vector<base::Word> bits = evaluator.evaluate(pro.values, opp.values);
    base::Bitset active(c.nodes.size(), true);
    dialogue::remove_failing(bits, active);
    std::vector<std::uint32_t> id(c.nodes.size(), 0); // new id, 0: removed
    std::uint32_t kept = 0;
    for (model::NodeId n = 0; n < c.nodes.size(); ++n) {
        if (active.test(n)) {
            id[n] = ++kept;
        }
    }
    std::optional<model::NodeId> motion;
    for (model::NodeId n = 0; n < c.nodes.size() && !motion; ++n) {
        if (c.arguments[c.nodes[n].argument].motion && c.nodes[n].role == model::Role::Pro) {
            motion = n;
        }
    }
    std::string out;
    const std::string pair = fmt::format("{} (pro) vs {} (opp)", pro.name, opp.name);
    if (format == "i23" && names_file != nullptr) {
        out += fmt::format("p af {}\n", kept);
        for (model::NodeId n = 0; n < c.nodes.size(); ++n) {
            if (id[n] != 0) {
                *names_file += fmt::format("{} {}\n", id[n], c.node_name(n));
            }
        }
    } else if (format == "i23") {
        out += fmt::format("p af {}\n", kept);
        out += fmt::format("# culture {}: the ground truth of {}; {} of {} nodes hold, "
                           "renumbered in canonical order\n",
                           c.name, pair, kept, c.nodes.size());
        if (motion) {
            out += fmt::format("# motion: {} {}\n", id[*motion], c.node_name(*motion));
        }
        for (model::NodeId n = 0; n < c.nodes.size(); ++n) {
            if (id[n] != 0) {
                out += fmt::format("# {} {}\n", id[n], c.node_name(n));
            }
        }
    } else {
        // No `%` comment lines: TweetyProject's apx reader refuses them. The names say it all.
        for (model::NodeId n = 0; n < c.nodes.size(); ++n) {
            if (id[n] != 0) {
                out += fmt::format("arg({}).\n", exporter::apx_name(c.node_name(n)));
            }
        }
    }
    for (const model::Attack& a : c.node_attacks) {
        if (id[a.attacker] != 0 && id[a.target] != 0) {
            out += format == "i23"
                       ? fmt::format("{} {}\n", id[a.attacker], id[a.target])
                       : fmt::format("att({},{}).\n", exporter::apx_name(c.node_name(a.attacker)),
                                     exporter::apx_name(c.node_name(a.target)));
        }
    }
    return out;
}

// Renders DOT text with Graphviz's `dot` (a program, so that the driver needs no Graphviz
// library) into `output` (empty: standard output). 0 on success, else the error is printed.
// The largest framework --format svg|png hands to Graphviz (see run_export).
constexpr std::size_t kMaxDrawnAttacks = 500;
constexpr std::size_t kMaxDrawnNodes = 1000;

int render_graphviz(const std::string& dot_text, const std::string& format,
                    const std::string& output) {
    char dot_path[] = "/tmp/culture-export-XXXXXX";
    const int fd = mkstemp(dot_path);
    if (fd < 0) {
        fmt::print(stderr, "culture export: error: cannot create a temporary file\n");
        return 2;
    }
    const bool written =
        write(fd, dot_text.data(), dot_text.size()) == static_cast<ssize_t>(dot_text.size());
    close(fd);
    int status = -1;
    if (written) {
        std::vector<std::string> args = {"dot", "-T" + format, dot_path};
        if (!output.empty() && output != "-") {
            args.push_back("-o");
            args.push_back(output);
        }
        std::vector<char*> argv;
        for (std::string& a : args) {
            argv.push_back(a.data());
        }
        argv.push_back(nullptr);
        std::fflush(stdout);
        pid_t pid = 0;
        if (posix_spawnp(&pid, "dot", nullptr, nullptr, argv.data(), environ) != 0) {
            unlink(dot_path);
            fmt::print(stderr,
                       "culture export: error: --format {} needs Graphviz's `dot` "
                       "(Debian: apt-get install graphviz)\n",
                       format);
            return 2;
        }
        while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
        }
    }
    unlink(dot_path);
    if (!written || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        fmt::print(stderr, "culture export: error: Graphviz's `dot` failed to write the {}{}\n",
                   format, output == "-" ? "" : fmt::format(" `{}`", output));
        return 2;
    }
    return 0;
}

int run_export(const ExportOptions& opt, const Context& ctx) {
    const bool pair = !opt.pro.empty() || !opt.opp.empty();
    if (pair && (opt.pro.empty() || opt.opp.empty())) {
        fmt::print(stderr, "culture export: error: give both --pro and --opp (a pair)\n");
        return 2;
    }
    if (pair && opt.format != "i23" && opt.format != "apx") {
        fmt::print(stderr,
                   "culture export: error: a pair's framework is written as i23 or apx, not {}\n",
                   opt.format);
        return 2;
    }
    if (!opt.names.empty() && opt.format != "i23") {
        fmt::print(stderr,
                   "culture export: error: --names writes the ids' names of an i23 "
                   "export, not of {}\n",
                   opt.format);
        return 2;
    }
    const bool drawing = opt.format == "dot" || opt.format == "svg" || opt.format == "png";
    if (opt.expanded && (!drawing || pair)) {
        fmt::print(stderr, "culture export: error: --expanded draws the expanded framework: give "
                           "--format dot, svg or png (and no --pro/--opp)\n");
        return 2;
    }
    if (opt.output.empty()) {
        fmt::print(stderr, "culture export: error: -o '': an empty file name (use - for standard "
                           "output)\n");
        return 2;
    }
    if (!opt.names.empty() &&
        (io::same_file(opt.file, opt.names) || (opt.output != "-" && opt.names == opt.output))) {
        fmt::print(stderr, "culture export: error: --names {} is the input or the output file\n",
                   opt.names);
        return 2;
    }
    if (opt.output != "-" && io::same_file(opt.file, opt.output)) {
        fmt::print(stderr,
                   "culture export: error: -o {} is the input file; refusing to overwrite it\n",
                   opt.output);
        return 2;
    }
    std::vector<std::string> verifier_sources; // compiled from source only
    std::optional<model::Culture> culture = load_culture(opt.file, ctx, &verifier_sources);
    if (!culture) {
        return 1;
    }
    if (opt.format == "svg" || opt.format == "png") {
        // Graphviz's layered layout grows much faster than the graph: `attacks below` on 15
        // arguments (476 expanded attacks) took 14 s to draw, on 20 (836) over a minute, from a
        // source of a few hundred bytes. boat.culture, the largest example, has 350.
        // The limits are on what is drawn: the expansion, or the culture's own arguments.
        const std::size_t nodes = opt.expanded ? culture->nodes.size() : culture->arguments.size();
        const std::size_t attacks =
            opt.expanded ? culture->node_attacks.size() : culture->attacks.size();
        if (attacks > kMaxDrawnAttacks || nodes > kMaxDrawnNodes) {
            fmt::print(stderr,
                       "culture export: error: {}: the {} has {} {} and {} attacks, more than "
                       "--format {} draws (at most {} nodes and {} attacks: Graphviz's layout "
                       "takes minutes beyond); write --format dot and draw a part of it, or use "
                       "i23, apx or json\n",
                       opt.file, opt.expanded ? "expanded framework" : "culture", nodes,
                       opt.expanded ? "nodes" : "arguments", attacks, opt.format, kMaxDrawnNodes,
                       kMaxDrawnAttacks);
            return 1;
        }
    }
    exporter::DotOptions dot;
    dot.expanded = opt.expanded;
    dot.hypothesis_sentence = [](const model::Argument& a) {
        return explain::hypothesis_sentence(a) + ".";
    };
    if (opt.format == "svg" || opt.format == "png") {
        return render_graphviz(exporter::write_dot(*culture, dot), opt.format, opt.output);
    }
    std::string text;
    std::string names; // the side file of --names
    if (pair) {
        const std::optional<model::Agent> pro = pair_agent(*culture, opt.pro, "pro", opt.seed);
        const std::optional<model::Agent> opp = pair_agent(*culture, opt.opp, "opp", opt.seed);
        if (!pro || !opp) {
            return 2;
        }
        text = write_pair(*culture, *pro, *opp, opt.format, opt.names.empty() ? nullptr : &names);
    } else if (!opt.names.empty()) {
        text = exporter::write_i23_plain(*culture);
        names = exporter::write_i23_names(*culture);
    } else if (opt.format == "dot") {
        text = exporter::write_dot(*culture, dot);
    } else if (opt.format == "json") {
        text =
            exporter::write_json(*culture, verifier_sources.empty() ? nullptr : &verifier_sources);
    } else {
        text = exporter::write(*culture, *exporter::parse_format(opt.format));
    }
    const std::optional<io::Error> error = opt.output == "-"
                                               ? io::write_stream(stdout, "standard output", text)
                                               : io::write_file(opt.output, text);
    if (error) {
        fmt::print(stderr, "culture export: error: {}\n", error->message);
        return 2;
    }
    if (!opt.names.empty()) {
        if (const std::optional<io::Error> e = io::write_file(opt.names, names)) {
            fmt::print(stderr, "culture export: error: --names: {}\n", e->message);
            return 2;
        }
    }
    return 0;
}

} // namespace

void register_export(CLI::App& app, Context& ctx) {
    auto* cmd = app.add_subcommand(
        "export", "Write the expanded framework (canonical order) as ICCMA i23, apx, TGF, GraphML "
                  "or networkx node-link JSON, the culture as JSON, or draw it (Graphviz dot, svg, "
                  "png); --pro/--opp: one pair's ground truth");
    auto opt = std::make_shared<ExportOptions>();
    cmd->add_option("file", opt->file, "The .culture (or .cbin) file")->required();
    cmd->add_option("-f,--format", opt->format,
                    "i23 (ICCMA 2023, 1-based ids), apx (named), dot (a drawing of the "
                    "culture: its arguments, costs, sentences and attacks; --expanded: of the "
                    "expanded framework), json (names, ids, costs, sentences, verifiers), svg "
                    "or png (the dot drawing rendered by Graphviz), tgf, graphml (Gephi, "
                    "networkx), node-link "
                    "(networkx.node_link_graph)")
        ->check(CLI::IsMember(
            {"i23", "apx", "dot", "json", "svg", "png", "tgf", "graphml", "node-link"}))
        ->capture_default_str();
    cmd->add_option("-o,--output", opt->output,
                    "Output file, or - for standard output (the default)");
    cmd->add_flag("--expanded", opt->expanded,
                  "dot, svg, png: draw the expanded framework (every hypothesis and fact node of "
                  "each side, with its id, cost and sentence) instead of the culture");
    cmd->add_option("--names", opt->names,
                    "i23 only: write no `#` comment lines (strict ICCMA 2023 readers such as "
                    "PyArg take them for attacks) and the ids' names, `ID NAME` per line, to "
                    "this file");
    cmd->add_option("--pro", opt->pro,
                    "With --opp: the ground-truth framework of this pair (nodes whose verifiers "
                    "fail removed), i23 or apx. An agent's name, NAME:feature=value,..., or "
                    "`draw`");
    cmd->add_option("--opp", opt->opp, "The pair's opponent, as --pro");
    add_integer(cmd, "--seed", opt->seed, "Seed for `draw`n agents (default 1, as culture play)");
    add_import_option(cmd, ctx);
    cmd->callback([&ctx, opt] { ctx.exit_code = run_export(*opt, ctx); });
}

} // namespace culture::driver
