#include "culture/argu/read.h"

#include "line_reader.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fmt/format.h>
#include <memory>
#include <unordered_map>

namespace culture::argu {

namespace {

struct Located {
    Attack attack;
    std::uint64_t line;
};

bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && is_space(s.front())) {
        s.remove_prefix(1);
    }
    while (!s.empty() && is_space(s.back())) {
        s.remove_suffix(1);
    }
    return s;
}

// Splits on blanks into at most `max` tokens; returns the count, or max + 1 if there are more.
std::size_t split(std::string_view s, std::string_view* tokens, std::size_t max) {
    std::size_t count = 0;
    for (std::size_t i = 0; i < s.size();) {
        while (i < s.size() && is_space(s[i])) {
            ++i;
        }
        if (i == s.size()) {
            break;
        }
        std::size_t j = i;
        while (j < s.size() && !is_space(s[j])) {
            ++j;
        }
        if (count == max) {
            return max + 1;
        }
        tokens[count++] = s.substr(i, j - i);
        i = j;
    }
    return count;
}

std::optional<std::uint64_t> parse_uint(std::string_view s) {
    std::uint64_t value = 0;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || end != s.data() + s.size() || s.empty()) {
        return std::nullopt;
    }
    return value;
}

// A printable rendering of a line for messages: at most 40 bytes, control bytes escaped.
std::string excerpt(std::string_view line) {
    std::string out;
    for (char c : line.substr(0, 40)) {
        const auto u = static_cast<unsigned char>(c);
        out += (u >= 32 && u < 127) ? std::string(1, c) : fmt::format("\\x{:02x}", u);
    }
    return line.size() > 40 ? out + "..." : out;
}

class Reader {
  public:
    Reader(LineReader& lines, std::string file, Format format, ReadLimits limits)
        : lines_(lines), file_(std::move(file)), limits_(limits) {
        result_.format = format;
    }

    ReadResult run() {
        switch (result_.format) {
        case Format::I23:
            read_i23();
            break;
        case Format::Apx:
            read_apx();
            break;
        case Format::Tgf:
            read_tgf();
            break;
        }
        if (!result_.error) {
            finish();
        }
        if (result_.error) {
            result_.framework = Framework();
            result_.names.clear();
        }
        return std::move(result_);
    }

  private:
    bool failed() const { return result_.error.has_value(); }

    void fail(std::uint64_t line, std::string message) {
        if (!failed()) {
            result_.error = ReadError{file_, line, std::move(message)};
        }
    }

    // Next line, or false at the end (or on an error, which is then recorded).
    bool next() {
        switch (lines_.next(line_)) {
        case LineReader::Status::Line:
            if (line_.find('\0') != std::string::npos) {
                fail(lines_.line_number(), "binary data (a NUL byte); not a framework file");
                return false;
            }
            return true;
        case LineReader::Status::End:
            return false;
        case LineReader::Status::TooLong:
            fail(lines_.line_number(),
                 fmt::format("line longer than {} bytes; not a framework file",
                             LineReader::kMaxLine));
            return false;
        case LineReader::Status::ReadError:
            fail(lines_.line_number(), "read error");
            return false;
        }
        return false;
    }

    // False (the error recorded) past kMaxAttacks: memory grows with what has been read.
    bool add_attack(NodeId attacker, NodeId target) {
        if (attacks_.size() >= limits_.attacks) {
            fail(lines_.line_number(),
                 fmt::format("more than the limit of {} attacks (see the README's Limits)",
                             limits_.attacks));
            return false;
        }
        attacks_.push_back({{attacker, target}, lines_.line_number()});
        return true;
    }

    void read_i23() {
        std::uint64_t n = 0;
        bool header = false;
        std::string_view tok[4];
        while (next()) {
            const std::string_view line = trim(line_);
            if (line.empty() || line.front() == '#') {
                continue;
            }
            const std::size_t count = split(line, tok, 3);
            if (!header) {
                if (count != 3 || tok[0] != "p" || tok[1] != "af") {
                    return fail(
                        lines_.line_number(),
                        fmt::format("expected the header \"p af N\", found \"{}\"", excerpt(line)));
                }
                const auto parsed = parse_uint(tok[2]);
                if (!parsed) {
                    return fail(
                        lines_.line_number(),
                        fmt::format("the argument count \"{}\" is not a number", excerpt(tok[2])));
                }
                if (*parsed > limits_.arguments) {
                    return fail(lines_.line_number(),
                                fmt::format("{} arguments: more than the limit of {} (see the "
                                            "README's Limits)",
                                            excerpt(tok[2]), limits_.arguments));
                }
                n = *parsed;
                header = true;
                continue;
            }
            if (count != 2) {
                return fail(lines_.line_number(),
                            fmt::format("expected an attack \"i j\", found \"{}\"", excerpt(line)));
            }
            NodeId ends[2];
            for (int k = 0; k < 2; ++k) {
                const auto v = parse_uint(tok[k]);
                if (!v || *v < 1 || *v > n) {
                    return fail(lines_.line_number(),
                                fmt::format("argument \"{}\" is not in 1..{}", excerpt(tok[k]), n));
                }
                ends[k] = static_cast<NodeId>(*v - 1);
            }
            if (!add_attack(ends[0], ends[1])) {
                return;
            }
        }
        if (!header && !failed()) {
            fail(lines_.line_number(), "missing the header \"p af N\" (empty file?)");
        }
        size_ = n;
    }

    std::optional<NodeId> lookup(std::string_view name) const {
        auto it = ids_.find(std::string(name));
        return it == ids_.end() ? std::nullopt : std::optional<NodeId>(it->second);
    }

    bool declare(std::string_view name) {
        if (name.empty()) {
            fail(lines_.line_number(), "empty argument name");
            return false;
        }
        if (result_.names.size() >= limits_.arguments) {
            fail(lines_.line_number(),
                 fmt::format("more than the limit of {} arguments (see the README's Limits)",
                             limits_.arguments));
            return false;
        }
        auto [it, fresh] =
            ids_.emplace(std::string(name), static_cast<NodeId>(result_.names.size()));
        if (!fresh) {
            fail(lines_.line_number(),
                 fmt::format("argument \"{}\" is declared twice", excerpt(name)));
            return false;
        }
        result_.names.emplace_back(name);
        return true;
    }

    // "head(inner)." -> inner, or nullopt.
    static std::optional<std::string_view> fact(std::string_view line, std::string_view head) {
        if (line.substr(0, head.size()) != head) {
            return std::nullopt;
        }
        line = trim(line.substr(head.size()));
        if (line.empty() || line.front() != '(') {
            return std::nullopt;
        }
        line.remove_prefix(1);
        if (line.empty() || line.back() != '.') {
            return std::nullopt;
        }
        line = trim(line.substr(0, line.size() - 1));
        if (line.empty() || line.back() != ')') {
            return std::nullopt;
        }
        return trim(line.substr(0, line.size() - 1));
    }

    void read_apx() {
        while (next()) {
            const std::string_view line = trim(line_);
            if (line.empty() || line.front() == '%') {
                continue;
            }
            if (auto name = fact(line, "arg")) {
                if (name->find_first_of("(),") != std::string_view::npos) {
                    return fail(lines_.line_number(),
                                fmt::format("bad argument name in \"{}\"", excerpt(line)));
                }
                if (!declare(*name)) {
                    return;
                }
            } else if (auto pair = fact(line, "att")) {
                const std::size_t comma = pair->find(',');
                if (comma == std::string_view::npos) {
                    return fail(lines_.line_number(),
                                fmt::format("expected \"att(a,b).\", found \"{}\"", excerpt(line)));
                }
                NodeId ends[2];
                const std::string_view names[2] = {trim(pair->substr(0, comma)),
                                                   trim(pair->substr(comma + 1))};
                for (int k = 0; k < 2; ++k) {
                    const auto id = lookup(names[k]);
                    if (!id) {
                        return fail(lines_.line_number(),
                                    fmt::format("attack names the undeclared argument \"{}\"",
                                                excerpt(names[k])));
                    }
                    ends[k] = *id;
                }
                if (!add_attack(ends[0], ends[1])) {
                    return;
                }
            } else {
                return fail(lines_.line_number(),
                            fmt::format("expected \"arg(a).\" or \"att(a,b).\", found \"{}\"",
                                        excerpt(line)));
            }
        }
        size_ = result_.names.size();
    }

    void read_tgf() {
        bool attacks = false;
        std::string_view tok[3];
        while (next()) {
            const std::string_view line = trim(line_);
            if (line.empty()) {
                continue;
            }
            if (!attacks && line == "#") {
                attacks = true;
                continue;
            }
            const std::size_t count = split(line, tok, 2);
            if (!attacks) {
                if (count != 1) {
                    return fail(
                        lines_.line_number(),
                        fmt::format("expected one argument name, found \"{}\"", excerpt(line)));
                }
                if (!declare(tok[0])) {
                    return;
                }
                continue;
            }
            if (count != 2) {
                return fail(lines_.line_number(),
                            fmt::format("expected an attack \"a b\", found \"{}\"", excerpt(line)));
            }
            NodeId ends[2];
            for (int k = 0; k < 2; ++k) {
                const auto id = lookup(tok[k]);
                if (!id) {
                    return fail(lines_.line_number(),
                                fmt::format("attack names the undeclared argument \"{}\"",
                                            excerpt(tok[k])));
                }
                ends[k] = *id;
            }
            if (!add_attack(ends[0], ends[1])) {
                return;
            }
        }
        size_ = result_.names.size();
    }

    // Rejects duplicate attacks (naming both lines), then builds the framework.
    void finish() {
        std::sort(attacks_.begin(), attacks_.end(), [](const Located& x, const Located& y) {
            if (x.attack.attacker != y.attack.attacker) {
                return x.attack.attacker < y.attack.attacker;
            }
            if (x.attack.target != y.attack.target) {
                return x.attack.target < y.attack.target;
            }
            return x.line < y.line;
        });
        for (std::size_t k = 1; k < attacks_.size(); ++k) {
            if (attacks_[k].attack == attacks_[k - 1].attack) {
                return fail(attacks_[k].line,
                            fmt::format("duplicate attack {} -> {} (first on line {})",
                                        name(attacks_[k].attack.attacker),
                                        name(attacks_[k].attack.target), attacks_[k - 1].line));
            }
        }
        std::vector<Attack> plain;
        plain.reserve(attacks_.size());
        for (const Located& a : attacks_) {
            plain.push_back(a.attack);
        }
        attacks_.clear();
        attacks_.shrink_to_fit();
        result_.framework = Framework(static_cast<std::uint32_t>(size_), plain);
    }

    std::string name(NodeId id) const { return argument_name(result_, id); }

    LineReader& lines_;
    std::string file_;
    ReadLimits limits_;
    ReadResult result_;
    std::string line_;
    std::vector<Located> attacks_;
    std::unordered_map<std::string, NodeId> ids_;
    std::uint64_t size_ = 0;
};

} // namespace

std::string ReadError::to_string() const {
    if (line == 0) {
        return fmt::format("{}: error: {}", file, message);
    }
    return fmt::format("{}:{}: error: {}", file, line, message);
}

std::optional<Format> parse_format(std::string_view name) {
    if (name == "i23") {
        return Format::I23;
    }
    if (name == "apx") {
        return Format::Apx;
    }
    if (name == "tgf") {
        return Format::Tgf;
    }
    return std::nullopt;
}

std::optional<Format> format_of(const std::filesystem::path& path) {
    const std::string ext = path.extension().string();
    if (ext.empty()) {
        return std::nullopt;
    }
    return parse_format(std::string_view(ext).substr(1));
}

ReadResult read_framework(const std::filesystem::path& path, Format format) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        ReadResult r;
        r.error = ReadError{path.string(), 0, "is a directory, not a framework file"};
        return r;
    }
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                         &std::fclose);
    if (!file) {
        ReadResult r;
        r.error = ReadError{path.string(), 0, "cannot open the file"};
        return r;
    }
    LineReader lines(file.get());
    return Reader(lines, path.string(), format, ReadLimits{}).run();
}

ReadResult read_framework_text(std::string_view text, Format format, std::string file,
                               ReadLimits limits) {
    LineReader lines(text);
    return Reader(lines, std::move(file), format, limits).run();
}

std::optional<NodeId> find_argument(const ReadResult& read, std::string_view name) {
    if (read.format == Format::I23) {
        const auto v = parse_uint(name);
        if (!v || *v < 1 || *v > read.framework.size()) {
            return std::nullopt;
        }
        return static_cast<NodeId>(*v - 1);
    }
    for (NodeId id = 0; id < read.names.size(); ++id) {
        if (read.names[id] == name) {
            return id;
        }
    }
    return std::nullopt;
}

std::string argument_name(const ReadResult& read, NodeId id) {
    if (read.format == Format::I23 || id >= read.names.size()) {
        return std::to_string(id + 1);
    }
    return read.names[id];
}

} // namespace culture::argu
