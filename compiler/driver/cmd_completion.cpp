// `culture completion bash` and `culture completion man DIR`: the shell completion script and
// the manual pages, both generated from the command line definitions themselves (the CLI11 tree
// every subcommand registered, and the strategy registry), so that they cannot drift from the
// options. The build runs `culture completion man` and `culture completion bash` to make what
// `cmake --install` installs (cmake/manpages.cmake).

#include "commands.h"
#include "culture/dialogue/strategy.h"
#include "culture/version.h"

#include <algorithm>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace culture::driver {

namespace {

namespace fs = std::filesystem;

// Subcommands a user types; CLI11's option groups are nameless subcommands, not commands.
std::vector<CLI::App*> visible_subcommands(CLI::App& app) {
    return app.get_subcommands(
        [](CLI::App* sub) { return !sub->get_group().empty() && !sub->get_name().empty(); });
}

// A command's options, those of its option groups (`dump`'s --ast | --ir | ...) included.
std::vector<CLI::Option*> options_of(CLI::App& app) {
    std::vector<CLI::Option*> out = app.get_options();
    for (CLI::App* group :
         app.get_subcommands([](CLI::App* sub) { return sub->get_name().empty(); })) {
        const std::vector<CLI::Option*> more = options_of(*group);
        out.insert(out.end(), more.begin(), more.end());
    }
    return out;
}

bool visible(const CLI::Option* option) {
    return !option->get_group().empty();
}

// Every spelling of an option: "-o", "--out".
std::vector<std::string> spellings(const CLI::Option* option) {
    std::vector<std::string> out;
    for (const std::string& s : option->get_snames()) {
        out.push_back("-" + s);
    }
    for (const std::string& l : option->get_lnames()) {
        out.push_back("--" + l);
    }
    return out;
}

// The choices CLI11 shows for an IsMember option ("TEXT:{i23,apx,dot}" -> i23 apx dot).
std::vector<std::string> choices(const CLI::Option* option) {
    const std::string type = option->get_type_name();
    const std::size_t open = type.find('{');
    const std::size_t close = type.find('}', open);
    std::vector<std::string> out;
    if (open == std::string::npos || close == std::string::npos) {
        return out;
    }
    std::string_view rest = std::string_view(type).substr(open + 1, close - open - 1);
    while (!rest.empty()) {
        const std::size_t comma = rest.find(',');
        out.emplace_back(rest.substr(0, comma));
        rest = comma == std::string_view::npos ? "" : rest.substr(comma + 1);
    }
    return out;
}

bool names_strategies(const CLI::Option* option) {
    for (const std::string& l : option->get_lnames()) {
        if (l.find("strateg") != std::string::npos) {
            return true;
        }
    }
    return false;
}

bool takes_a_list(const CLI::Option* option) {
    for (const std::string& l : option->get_lnames()) {
        if (l == "strategies") {
            return true;
        }
    }
    return false;
}

std::string join(const std::vector<std::string>& words, std::string_view separator = " ") {
    std::string out;
    for (const std::string& w : words) {
        out += (out.empty() ? "" : std::string(separator)) + w;
    }
    return out;
}

// One case of the completion function per command path ("", "study", "study random"): what
// follows it (subcommands, options), and the values of the options that take one.
void bash_cases(CLI::App& app, const std::string& path, std::string& out) {
    std::vector<std::string> words;
    for (CLI::App* sub : visible_subcommands(app)) {
        words.push_back(sub->get_name());
    }
    std::string values;
    for (const CLI::Option* option : options_of(app)) {
        if (option->get_positional() || !visible(option)) {
            continue;
        }
        const std::vector<std::string> names = spellings(option);
        words.insert(words.end(), names.begin(), names.end());
        if (option->get_items_expected_max() == 0) {
            continue; // a flag
        }
        std::string reply;
        if (names_strategies(option)) {
            reply = takes_a_list(option) ? "_culture_list \"$strategies\""
                                         : "_culture_words \"$strategies\"";
        } else if (const std::vector<std::string> c = choices(option); !c.empty()) {
            reply = fmt::format("_culture_words \"{}\"", join(c));
        } else {
            reply = "_culture_files";
        }
        values += fmt::format("        {}) {}; return ;;\n", join(names, "|"), reply);
    }
    out += fmt::format("    \"{}\")\n      case $prev in\n{}      esac\n      words=\"{}\" ;;\n",
                       path, values, join(words));
    for (CLI::App* sub : visible_subcommands(app)) {
        bash_cases(*sub, path.empty() ? sub->get_name() : path + " " + sub->get_name(), out);
    }
}

// The subcommand names per path, for walking the command line: "study" -> "random culture ...".
void bash_children(CLI::App& app, const std::string& path, std::string& out) {
    std::vector<std::string> names;
    for (CLI::App* sub : visible_subcommands(app)) {
        names.push_back(sub->get_name());
    }
    if (!names.empty()) {
        out += fmt::format("    \"{}\") children=\"{}\" ;;\n", path, join(names));
    }
    for (CLI::App* sub : visible_subcommands(app)) {
        bash_children(*sub, path.empty() ? sub->get_name() : path + " " + sub->get_name(), out);
    }
}

std::string bash_script(CLI::App& root) {
    std::string cases;
    bash_cases(root, "", cases);
    std::string children;
    bash_children(root, "", children);
    return fmt::format(
        R"(# bash completion for culture {version} (made by `culture completion bash`)
_culture_words() {{ COMPREPLY=($(compgen -W "$1" -- "$cur")); }}
_culture_files() {{ compopt -o filenames 2>/dev/null; COMPREPLY=($(compgen -f -- "$cur")); }}
# A comma-separated list (--strategies a,b): complete the last item.
_culture_list() {{
  local head="" last="$cur"
  if [[ $cur == *,* ]]; then head="${{cur%,*}},"; last="${{cur##*,}}"; fi
  COMPREPLY=($(compgen -P "$head" -W "$1" -- "$last"))
  compopt -o nospace 2>/dev/null
}}
_culture() {{
  local cur="${{COMP_WORDS[COMP_CWORD]}}" prev="${{COMP_WORDS[COMP_CWORD-1]}}"
  local strategies="{strategies}"
  local path="" children words i
  for ((i = 1; i < COMP_CWORD; i++)); do
    children=""
    case "$path" in
{children}    esac
    if [[ " $children " == *" ${{COMP_WORDS[i]}} "* ]]; then
      path="${{path:+$path }}${{COMP_WORDS[i]}}"
    fi
  done
  case "$path" in
{cases}  esac
  local subs="" opts="" w
  for w in $words; do
    if [[ $w == -* ]]; then opts+="$w "; else subs+="$w "; fi
  done
  if [[ $cur == -* ]]; then
    _culture_words "$opts"
  elif [[ -n $subs ]]; then
    _culture_words "$subs"
  else
    _culture_files
  fi
}}
complete -F _culture culture culture-mpi
)",
        fmt::arg("version", kVersion), fmt::arg("strategies", join(dialogue::strategy_names())),
        fmt::arg("children", children), fmt::arg("cases", cases));
}

// roff: a backslash is \e, a hyphen in an option name \-, and a line may not start with . or '.
std::string roff(std::string_view text) {
    std::string out;
    bool line_start = true;
    for (char c : text) {
        if (line_start && (c == '.' || c == '\'')) {
            out += "\\&";
        }
        if (c == '\\') {
            out += "\\e";
        } else if (c == '-') {
            out += "\\-";
        } else {
            out += c;
        }
        line_start = c == '\n';
    }
    return out;
}

std::string synopsis_of(CLI::App& app, const std::string& command) {
    std::string out = "\\fB" + roff(command) + "\\fR";
    if (!visible_subcommands(app).empty()) {
        out += " \\fICOMMAND\\fR";
    }
    for (const CLI::Option* option : options_of(app)) {
        if (option->get_positional()) {
            const std::string name = "\\fI" + roff(option->get_name()) + "\\fR";
            out += " " + (option->get_required() ? name : "[" + name + "]");
        }
    }
    return out + " [\\fIOPTIONS\\fR]";
}

// What the man page of every command says last: where the data is, what the environment
// changes, where the rest is.
constexpr std::string_view kCommonSections = R"(.SH ENVIRONMENT
.TP
.B CULTURE_PATH
Colon\-separated folders searched for imported modules, after \fB\-I\fR and before the stdlib.
.TP
.B CULTURE_REPORT_SCRIPTS
The folder holding \fIplot.py\fR for \fBculture report\fR (default: the installed plotting
scripts).
.TP
.B CULTURE_PYTHON
The Python interpreter that runs the plotting scripts (default \fI/usr/bin/python3\fR).
.SH FILES
.TP
.I PREFIX/share/culture/
Found beside the executable (\fIbin/../share/culture\fR): \fIstdlib/\fR (the modules of
\fBimport std.*\fR), \fIplots/\fR (the report's plotting scripts), \fIexamples/\fR, and
\fIvscode/\fR (the editor extension, where packaged).
.SH EXIT STATUS
0 success, 1 the input is wrong (diagnostics printed), 2 bad usage or I/O error, 3 internal error.
)";

void write_man_page(CLI::App& app, const std::string& command,
                    const std::vector<std::string>& see_also, const fs::path& file) {
    std::string page = fmt::format(".TH \"{}\" 1 \"\" \"culture {}\" \"User Commands\"\n",
                                   roff(command == "culture" ? "CULTURE" : command), kVersion);
    std::string name = command;
    std::replace(name.begin(), name.end(), ' ', '-');
    page += fmt::format(".SH NAME\n{} \\- {}\n", roff(name), roff(app.get_description()));
    page += fmt::format(".SH SYNOPSIS\n{}\n", synopsis_of(app, command));
    const std::string footer = app.get_footer();
    page += ".SH DESCRIPTION\n" + roff(app.get_description()) + ".\n";
    if (!footer.empty()) {
        page += ".PP\n" + roff(footer) + "\n";
    }
    if (const std::vector<CLI::App*> subs = visible_subcommands(app); !subs.empty()) {
        page += ".SH COMMANDS\n";
        for (CLI::App* sub : subs) {
            page += fmt::format(".TP\n\\fB{}\\fR\n{}\n", roff(sub->get_name()),
                                roff(sub->get_description()));
        }
    }
    page += ".SH OPTIONS\n";
    for (const CLI::Option* option : options_of(app)) {
        if (!visible(option)) {
            continue;
        }
        std::string label = option->get_positional()
                                ? "\\fI" + roff(option->get_name()) + "\\fR"
                                : "\\fB" + roff(join(spellings(option), ", ")) + "\\fR";
        if (!option->get_positional() && option->get_items_expected_max() != 0) {
            label += " \\fI" + roff(option->get_type_name()) + "\\fR";
        }
        page += fmt::format(".TP\n{}\n{}\n", label, roff(option->get_description()));
    }
    page += kCommonSections;
    page += ".SH SEE ALSO\n";
    for (std::size_t i = 0; i < see_also.size(); ++i) {
        page +=
            fmt::format("\\fB{}\\fR(1){}\n", roff(see_also[i]), i + 1 < see_also.size() ? "," : "");
    }
    std::ofstream out(file);
    out << page;
    out.close();
    if (!out) {
        throw std::runtime_error(fmt::format("cannot write {}", file.string()));
    }
}

// culture.1, then culture-SUB.1 and culture-SUB-SUBSUB.1 for every visible subcommand.
void write_man_pages(CLI::App& root, const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) {
        throw std::runtime_error(fmt::format("cannot create {}: {}", dir.string(), ec.message()));
    }
    struct Page {
        CLI::App* app;
        std::string command; // "culture study random"
    };
    std::vector<Page> pages{{&root, "culture"}};
    for (std::size_t i = 0; i < pages.size(); ++i) {
        for (CLI::App* sub : visible_subcommands(*pages[i].app)) {
            pages.push_back({sub, pages[i].command + " " + sub->get_name()});
        }
    }
    std::vector<std::string> all;
    for (const Page& p : pages) {
        std::string name = p.command;
        std::replace(name.begin(), name.end(), ' ', '-');
        all.push_back(name);
    }
    for (std::size_t i = 0; i < pages.size(); ++i) {
        std::vector<std::string> others;
        for (std::size_t j = 0; j < all.size(); ++j) {
            if (j != i) {
                others.push_back(all[j]);
            }
        }
        write_man_page(*pages[i].app, pages[i].command, others, dir / (all[i] + ".1"));
    }
}

} // namespace

void register_completion(CLI::App& app, Context& ctx) {
    CLI::App* cmd = app.add_subcommand(
        "completion", "Shell completion and manual pages, generated from these very options");
    cmd->require_subcommand(1);
    cmd->footer("Load the completion with: source <(culture completion bash)");
    CLI::App* bash = cmd->add_subcommand(
        "bash", "Print the bash completion script (subcommands, options, strategy names)");
    bash->callback([&app, &ctx] {
        fmt::print("{}", bash_script(app));
        ctx.exit_code = 0;
    });
    auto dir = std::make_shared<std::string>();
    CLI::App* man = cmd->add_subcommand(
        "man", "Write a manual page per command (culture.1, culture-SUB.1) into DIR");
    man->add_option("dir", *dir, "The folder to write into (created if missing)")->required();
    man->callback([&app, &ctx, dir] {
        try {
            write_man_pages(app, *dir);
            ctx.exit_code = 0;
        } catch (const std::runtime_error& e) {
            fmt::print(stderr, "culture completion man: error: {}\n", e.what());
            ctx.exit_code = 2;
        }
    });
}

} // namespace culture::driver
