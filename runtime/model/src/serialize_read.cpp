// Reading the .cbin format (serialize_format.h): the checksum, then every table in order, each
// id validated against what is already read (the checks beyond: serialize_check.cpp).

#include "culture/io/file.h"
#include "culture/model/disassemble.h"
#include "culture/model/serialize.h"
#include "serialize_format.h"
#include "serialize_reader.h"

#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <xxhash.h>

namespace culture::model {

using detail::check_cost_totals;
using detail::check_disclosure;
using detail::check_expansion;
using detail::kMagic;
using detail::Malformed;
using detail::Reader;

namespace {

void read_features(Reader& r, Culture& c) {
    std::uint32_t n = r.count("feature", 40);
    c.features.resize(n);
    for (Feature& f : c.features) {
        std::size_t at = r.offset();
        f.name = r.text("feature name");
        std::uint8_t kind = r.u8("feature kind");
        if (kind > static_cast<std::uint8_t>(FeatureKind::Bool)) {
            r.fail(fmt::format("feature '{}': unknown kind {}", f.name, kind));
        }
        f.kind = static_cast<FeatureKind>(kind);
        std::uint32_t values = r.count("feature value name", 4);
        f.values.resize(values);
        for (std::string& v : f.values) {
            v = r.text("feature value name");
        }
        f.min = r.i32("feature min");
        f.max = r.i32("feature max");
        f.cost = r.i32("feature cost");
        f.label = r.text("feature label");
        f.unit = r.text("feature unit");
        f.unit_plural = r.text("feature unit plural");
        f.phrase_true = r.text("feature phrase (true)");
        f.phrase_false = r.text("feature phrase (false)");
        const std::uint8_t has_default = r.u8("feature default flag");
        const std::int32_t default_value = r.i32("feature default");
        if (has_default > 1) {
            r.fail(fmt::format("feature '{}': default flag {} is not 0 or 1", f.name, has_default));
        }
        f.location = r.location("feature location");
        if (f.min > f.max) {
            r.fail_at(at, fmt::format("feature '{}': min {} above max {}", f.name, f.min, f.max));
        }
        if (f.cost < 0) {
            r.fail_at(at, fmt::format("feature '{}': negative cost {}", f.name, f.cost));
        }
        if (has_default == 1) {
            if (default_value < f.min || default_value > f.max) {
                r.fail_at(at, fmt::format("feature '{}': default {} outside {}..{}", f.name,
                                          default_value, f.min, f.max));
            }
            f.default_value = default_value;
        }
    }
}

void read_chunks(Reader& r, Culture& c) {
    std::uint32_t n = r.count("chunk", 24);
    c.chunks.resize(n);
    for (ChunkId id = 0; id < n; ++id) {
        std::size_t at = r.offset();
        Chunk& k = c.chunks[id];
        k.label = r.text("chunk label");
        k.offset = r.u32("chunk offset");
        k.size = r.u32("chunk size");
        k.max_stack = r.u32("chunk max_stack");
        k.location = r.location("chunk location");
        std::string problem = validate_chunk(c, id);
        if (!problem.empty()) {
            r.fail_at(at, fmt::format("chunk {}: {}", id, problem));
        }
    }
}

void read_lines(Reader& r, Culture& c) {
    std::uint32_t n = r.count("line entry", 12);
    c.lines.resize(n);
    std::uint32_t previous = 0;
    for (LineEntry& e : c.lines) {
        std::size_t at = r.offset();
        e.code_offset = r.u32("line code offset");
        e.location = r.location("line location");
        if (e.code_offset > c.code.size() || e.code_offset < previous) {
            r.fail_at(at, fmt::format("line entry at code offset {} is out of order or beyond "
                                      "the {} code bytes",
                                      e.code_offset, c.code.size()));
        }
        previous = e.code_offset;
    }
}

std::vector<FeatureId> read_disclosure(Reader& r, const Culture& c, std::string_view what) {
    std::size_t at = r.offset();
    std::uint32_t n = r.count(what, 4);
    std::vector<FeatureId> ids(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        ids[i] = r.id(what, c.features.size());
        if (i > 0 && ids[i] <= ids[i - 1]) {
            r.fail_at(at, fmt::format("{} list is not ascending and unique", what));
        }
    }
    return ids;
}

void read_arguments(Reader& r, Culture& c) {
    std::uint32_t n = r.count("argument", 45);
    c.arguments.resize(n);
    for (Argument& a : c.arguments) {
        const std::size_t at = r.offset();
        a.name = r.text("argument name");
        a.sentence = r.text("argument sentence");
        a.hypothesis_sentence = r.text("hypothesis sentence");
        std::uint8_t motion = r.u8("argument motion flag");
        if (motion > 1) {
            r.fail(fmt::format("argument '{}': motion flag {} is not 0 or 1", a.name, motion));
        }
        a.motion = motion == 1;
        const std::size_t cost_at = r.offset();
        a.hypothesis_cost = r.i32("hypothesis cost");
        a.fact_cost = r.i32("fact cost");
        if (a.hypothesis_cost < 0 || a.fact_cost < 0) {
            r.fail_at(cost_at, fmt::format("argument '{}': negative cost", a.name));
        }
        a.hypothesis = r.id("hypothesis chunk", c.chunks.size());
        a.fact = r.id("fact chunk", c.chunks.size());
        a.hypothesis_discloses = read_disclosure(r, c, "hypothesis disclosure feature");
        a.fact_discloses = read_disclosure(r, c, "fact disclosure feature");
        a.location = r.location("argument location");
        check_disclosure(r, at, c, a);
    }
}

void read_attacks(Reader& r, std::vector<Attack>& out, std::size_t size, std::string_view what) {
    std::uint32_t n = r.count(what, 8);
    out.resize(n);
    for (Attack& a : out) {
        a.attacker = r.id(what, size);
        a.target = r.id(what, size);
    }
}

// The runtime indexes nodes by the canonical order, so a file must carry exactly that order.
void read_nodes(Reader& r, Culture& c) {
    std::uint32_t n = r.count("node", 6);
    c.nodes.resize(n);
    std::uint32_t expected = 0;
    for (ArgumentId a = 0; a < c.arguments.size(); ++a) {
        expected += c.arguments[a].motion ? 2U : 4U;
    }
    if (n != expected) {
        r.fail(fmt::format("{} nodes, but the canonical expansion of {} arguments has {}", n,
                           c.arguments.size(), expected));
    }
    NodeId id = 0;
    for (ArgumentId a = 0; a < c.arguments.size(); ++a) {
        for (Form form : {Form::Hypothesis, Form::Fact}) {
            if (form == Form::Fact && c.arguments[a].motion) {
                continue;
            }
            for (Role role : {Role::Pro, Role::Opp}) {
                std::size_t at = r.offset();
                Node& node = c.nodes[id];
                node.argument = r.u32("node argument");
                node.form = static_cast<Form>(r.u8("node form"));
                node.role = static_cast<Role>(r.u8("node role"));
                if (node.argument != a || node.form != form || node.role != role) {
                    r.fail_at(at, fmt::format("node {} is not in canonical order", id));
                }
                ++id;
            }
        }
    }
}

void read_agents(Reader& r, Culture& c) {
    std::uint32_t n = r.count("agent", 25);
    c.agents.resize(n);
    for (Agent& agent : c.agents) {
        agent.name = r.text("agent name");
        agent.display_name = r.text("agent display name");
        agent.budget = r.optional_budget("agent budget");
        std::size_t at = r.offset();
        std::uint32_t values = r.count("agent value", 4);
        if (values != c.features.size()) {
            r.fail_at(at, fmt::format("agent '{}' has {} values for {} features", agent.name,
                                      values, c.features.size()));
        }
        agent.values.resize(values);
        for (Value& v : agent.values) {
            v = r.i32("agent value");
        }
        agent.location = r.location("agent location");
    }
}

void read_population(Reader& r, Culture& c) {
    Population& p = c.population;
    std::uint8_t declared = r.u8("population flag");
    if (declared > 1) {
        r.fail(fmt::format("population flag {} is not 0 or 1", declared));
    }
    p.declared = declared == 1;
    std::size_t at = r.offset();
    std::uint32_t n = r.count("distribution", 13);
    if (p.declared && n != c.features.size()) {
        r.fail_at(at, fmt::format("population has {} distributions for {} features", n,
                                  c.features.size()));
    }
    p.features.resize(n);
    for (Distribution& d : p.features) {
        std::uint8_t kind = r.u8("distribution kind");
        if (kind > static_cast<std::uint8_t>(Distribution::Kind::Fixed)) {
            r.fail(fmt::format("unknown distribution kind {}", kind));
        }
        d.kind = static_cast<Distribution::Kind>(kind);
        d.low = r.i32("distribution low");
        d.high = r.i32("distribution high");
        std::uint32_t weights = r.count("distribution weight", 8);
        d.weights.resize(weights);
        for (double& weight : d.weights) {
            weight = r.f64("distribution weight");
        }
    }
    std::uint32_t constraints = r.count("population constraint", 4);
    p.constraints.resize(constraints);
    for (ChunkId& k : p.constraints) {
        k = r.id("population constraint chunk", c.chunks.size());
    }
}

Culture read_culture(Reader& r) {
    r.need(sizeof kMagic, "magic");
    for (char expected : kMagic) {
        if (r.u8("magic") != static_cast<std::uint8_t>(expected)) {
            r.fail_at(0, "bad magic (not a .cbin file)");
        }
    }
    std::uint32_t version = r.u32("format version");
    if (version != kFormatVersion) {
        r.fail_at(8, fmt::format("format version {} (this runtime reads version {})", version,
                                 kFormatVersion));
    }
    Culture c;
    c.name = r.text("culture name");
    c.description = r.text("culture description");
    c.source_path = r.str("source path");
    std::uint8_t accounting = r.u8("accounting");
    if (accounting > static_cast<std::uint8_t>(Accounting::PerFeature)) {
        r.fail(fmt::format("unknown accounting {}", accounting));
    }
    c.accounting = static_cast<Accounting>(accounting);
    c.default_budget = r.optional_budget("default budget");
    read_features(r, c);
    std::uint32_t code = r.count("code byte", 1);
    r.bytes(c.code, code);
    read_chunks(r, c);
    read_lines(r, c);
    read_arguments(r, c);
    check_cost_totals(r, c);
    read_attacks(r, c.attacks, c.arguments.size(), "argument attack");
    read_nodes(r, c);
    const std::size_t node_attacks_at = r.offset();
    read_attacks(r, c.node_attacks, c.nodes.size(), "node attack");
    check_expansion(r, node_attacks_at, c);
    read_agents(r, c);
    read_population(r, c);
    if (r.remaining() != 0) {
        r.fail(fmt::format("{} unexpected trailing bytes", r.remaining()));
    }
    return c;
}

std::uint32_t le32(const std::uint8_t* p) {
    return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 |
           std::uint32_t{p[3]} << 24;
}

} // namespace

std::variant<Culture, LoadError> deserialize(const std::vector<std::uint8_t>& bytes) {
    constexpr std::size_t kChecksumBytes = 8;
    constexpr std::size_t kHeaderBytes = sizeof kMagic + 4;
    std::span<const std::uint8_t> body(bytes);
    // A file of another kind or version keeps its own message (bad magic, format version).
    if (bytes.size() >= kHeaderBytes + kChecksumBytes &&
        std::memcmp(bytes.data(), kMagic, sizeof kMagic) == 0 &&
        le32(bytes.data() + sizeof kMagic) == kFormatVersion) {
        body = body.first(bytes.size() - kChecksumBytes);
        std::uint64_t stored = 0;
        for (std::size_t i = 0; i < kChecksumBytes; ++i) {
            stored |= std::uint64_t{bytes[body.size() + i]} << (8 * i);
        }
        if (stored != XXH64(body.data(), body.size(), 0)) {
            return LoadError{fmt::format(
                "checksum mismatch: the file is damaged or truncated ({} bytes); rebuild it with "
                "`culture build`",
                bytes.size())};
        }
    }
    Reader r(body);
    try {
        return read_culture(r);
    } catch (const Malformed& e) {
        return LoadError{e.message};
    }
}

std::variant<Culture, LoadError> load(const std::filesystem::path& path) {
    auto text = io::read_file(path);
    if (auto* error = std::get_if<io::Error>(&text)) {
        return LoadError{std::move(error->message)};
    }
    const std::string& raw = std::get<std::string>(text);
    const std::vector<std::uint8_t> bytes(raw.begin(), raw.end());
    auto result = deserialize(bytes);
    if (auto* error = std::get_if<LoadError>(&result)) {
        error->message = fmt::format("{}: {}", path.string(), error->message);
    }
    return result;
}

bool starts_with_magic(std::string_view bytes) {
    return bytes.size() >= sizeof kMagic && std::memcmp(bytes.data(), kMagic, sizeof kMagic) == 0;
}

bool looks_compiled(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    char head[sizeof kMagic] = {};
    if (!in.read(head, sizeof head)) {
        return false;
    }
    return starts_with_magic(std::string_view(head, sizeof head));
}

} // namespace culture::model
