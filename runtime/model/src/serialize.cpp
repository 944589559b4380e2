// The .cbin format. Layout (all integers little-endian):
//
//   "CULTBIN\0"  u32 format version
//   header       name, description, source_path (strings), u8 accounting, optional budget
//   features     count, then per feature: name, u8 kind, values, min, max, cost, label, unit,
//                unit_plural, phrase_true, phrase_false, optional default, location
//   code         count, bytes
//   chunks       count, then label, offset, size, max_stack, location      (each validated)
//   lines        count, then code_offset, location                        (sorted)
//   arguments    count, then name, sentence, hypothesis sentence, u8 motion, costs, chunk ids,
//                disclosures, location
//   attacks      count, then attacker, target                             (ArgumentId)
//   nodes        count, then argument, u8 form, u8 role                  (canonical order)
//   node_attacks count, then attacker, target                            (NodeId)
//   agents       count, then name, display name, optional budget, values, location
//   population   u8 declared, distributions, constraint chunk ids
//   checksum     u64 XXH64 (seed 0) of every byte before it
//
// A string is a u32 length and its bytes; a list is a u32 count and its elements; an optional is
// a u8 flag and the value. Tables are written before the tables that refer to them, so the loader
// validates every id against what it has already read and names the byte offset of the culprit.
// The checksum is verified before anything else is read: a damaged or truncated file is refused
// as such (about half of all one-bit flips used to load, some changing a verifier's constants).
// Beyond ids and lengths it checks what the runtime relies on: every chunk passes validate_chunk;
// costs are non-negative and add up within int32; hypotheses read only `self` and disclosures
// cover what the verifiers read (so the two dialogue paths agree); nodes and node attacks are
// exactly the canonical expansion of the arguments and their attacks.

#include "culture/model/serialize.h"

#include "culture/base/text.h"
#include "culture/io/file.h"
#include "culture/model/disassemble.h"
#include "culture/model/expand.h"
#include "culture/model/opcodes.h"

#include <algorithm>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <limits>
#include <span>
#include <xxhash.h>

namespace culture::model {

namespace {

constexpr char kMagic[8] = {'C', 'U', 'L', 'T', 'B', 'I', 'N', '\0'};

class Writer {
  public:
    void u8(std::uint8_t v) { out_.push_back(v); }
    void u32(std::uint32_t v) {
        for (int shift = 0; shift < 32; shift += 8) {
            out_.push_back(static_cast<std::uint8_t>(v >> shift));
        }
    }
    void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
    void u64(std::uint64_t v) {
        u32(static_cast<std::uint32_t>(v));
        u32(static_cast<std::uint32_t>(v >> 32));
    }
    // memcpy rather than std::bit_cast: the playground's libc++ (Emscripten 3.1.6) has none.
    void f64(double v) {
        std::uint64_t bits = 0;
        std::memcpy(&bits, &v, sizeof bits);
        u64(bits);
    }
    void count(std::size_t n) { u32(static_cast<std::uint32_t>(n)); }
    void str(const std::string& s) {
        count(s.size());
        out_.insert(out_.end(), s.begin(), s.end());
    }
    void location(const SourceLocation& l) {
        u32(l.line);
        u32(l.column);
    }
    void raw(const void* data, std::size_t n) {
        const auto* p = static_cast<const std::uint8_t*>(data);
        out_.insert(out_.end(), p, p + n);
    }
    std::vector<std::uint8_t> take() { return std::move(out_); }

  private:
    std::vector<std::uint8_t> out_;
};

// Thrown inside this file only; deserialize() turns it into a LoadError.
struct Malformed {
    std::string message;
};

class Reader {
  public:
    explicit Reader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

    std::size_t offset() const { return pos_; }
    std::size_t remaining() const { return bytes_.size() - pos_; }

    [[noreturn]] void fail_at(std::size_t at, const std::string& what) const {
        throw Malformed{fmt::format("byte {}: {}", at, what)};
    }
    [[noreturn]] void fail(const std::string& what) const { fail_at(pos_, what); }

    void need(std::size_t n, std::string_view what) const {
        if (remaining() < n) {
            fail(fmt::format("truncated {} (needs {} bytes, {} left)", what, n, remaining()));
        }
    }
    std::uint8_t u8(std::string_view what) {
        need(1, what);
        return bytes_[pos_++];
    }
    std::uint32_t u32(std::string_view what) {
        need(4, what);
        std::uint32_t v = 0;
        for (int i = 0; i < 4; ++i) {
            v |= static_cast<std::uint32_t>(bytes_[pos_++]) << (8 * i);
        }
        return v;
    }
    std::int32_t i32(std::string_view what) { return static_cast<std::int32_t>(u32(what)); }
    std::uint64_t u64(std::string_view what) {
        need(8, what);
        std::uint64_t lo = u32(what);
        std::uint64_t hi = u32(what);
        return lo | (hi << 32);
    }
    double f64(std::string_view what) {
        const std::uint64_t bits = u64(what);
        double v = 0;
        std::memcpy(&v, &bits, sizeof v);
        return v;
    }
    // A list count, checked against the bytes left given the smallest size of one element, so
    // that a corrupted count can never make the loader allocate gigabytes.
    std::uint32_t count(std::string_view what, std::size_t min_element_bytes) {
        std::size_t at = pos_;
        std::uint32_t n = u32(what);
        if (min_element_bytes > 0 && n > remaining() / min_element_bytes) {
            fail_at(at, fmt::format("{} count {} exceeds the {} bytes left", what, n, remaining()));
        }
        return n;
    }
    std::string str(std::string_view what) {
        std::uint32_t n = count(what, 1);
        std::string s(reinterpret_cast<const char*>(bytes_.data() + pos_), n);
        pos_ += n;
        return s;
    }
    // A name, sentence or label: shown on terminals and exported as JSON, so it must be what the
    // lexer lets a source hold (UTF-8 without control characters; a sentence's \n escape is a
    // newline). The checksum only catches damage, not a file crafted with a valid checksum.
    std::string text(std::string_view what) {
        const std::size_t at = pos_ + 4;
        std::string s = str(what);
        if (auto problem = base::find_text_problem(s, /*allow_newline=*/true)) {
            fail_at(at + problem->offset, fmt::format("{}: {}", what, base::describe(*problem)));
        }
        return s;
    }
    // A u8 flag and an i32 budget (written even when absent), which must not be negative.
    std::optional<std::int32_t> optional_budget(std::string_view what) {
        const std::uint8_t flag = u8(what);
        if (flag > 1) {
            fail(fmt::format("{} flag {} is not 0 or 1", what, flag));
        }
        const std::int32_t budget = i32(what);
        if (flag == 0) {
            return std::nullopt;
        }
        if (budget < 0 || budget > kMaxBudget) {
            fail_at(offset() - 4, fmt::format("{} {} is outside 0..{}", what, budget, kMaxBudget));
        }
        return budget;
    }
    SourceLocation location(std::string_view what) {
        SourceLocation l;
        l.line = u32(what);
        l.column = u32(what);
        return l;
    }
    void bytes(std::vector<std::uint8_t>& out, std::uint32_t n) {
        out.assign(bytes_.begin() + static_cast<std::ptrdiff_t>(pos_),
                   bytes_.begin() + static_cast<std::ptrdiff_t>(pos_ + n));
        pos_ += n;
    }
    // Reads an id and checks it indexes a table of `size` entries.
    std::uint32_t id(std::string_view what, std::size_t size) {
        std::size_t at = pos_;
        std::uint32_t v = u32(what);
        if (v >= size) {
            fail_at(at, fmt::format("{} {} out of range ({} entries)", what, v, size));
        }
        return v;
    }

  private:
    std::span<const std::uint8_t> bytes_;
    std::size_t pos_ = 0;
};

void write_features(Writer& w, const std::vector<Feature>& features) {
    w.count(features.size());
    for (const Feature& f : features) {
        w.str(f.name);
        w.u8(static_cast<std::uint8_t>(f.kind));
        w.count(f.values.size());
        for (const std::string& v : f.values) {
            w.str(v);
        }
        w.i32(f.min);
        w.i32(f.max);
        w.i32(f.cost);
        w.str(f.label);
        w.str(f.unit);
        w.str(f.unit_plural);
        w.str(f.phrase_true);
        w.str(f.phrase_false);
        w.u8(f.default_value ? 1 : 0);
        w.i32(f.default_value.value_or(0));
        w.location(f.location);
    }
}

void write_ids(Writer& w, const std::vector<std::uint32_t>& ids) {
    w.count(ids.size());
    for (std::uint32_t id : ids) {
        w.u32(id);
    }
}

void write_attacks(Writer& w, const std::vector<Attack>& attacks) {
    w.count(attacks.size());
    for (const Attack& a : attacks) {
        w.u32(a.attacker);
        w.u32(a.target);
    }
}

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

// The features a chunk loads, ascending; `other_too` says whether any load reads the adversary.
std::vector<FeatureId> chunk_reads(const Culture& c, ChunkId id, bool& other_too) {
    std::vector<FeatureId> out;
    other_too = false;
    const Chunk& k = c.chunks[id];
    for (std::size_t pc = k.offset; pc < std::size_t{k.offset} + k.size;) {
        auto op = static_cast<Opcode>(c.code[pc]);
        if (op == Opcode::LOAD_SELF || op == Opcode::LOAD_OTHER) {
            out.push_back(static_cast<FeatureId>(c.code[pc + 1] | (c.code[pc + 2] << 8)));
            other_too = other_too || op == Opcode::LOAD_OTHER;
        }
        pc += 1U + std::size_t{kOperandBytes[c.code[pc]]};
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

bool covers(const std::vector<FeatureId>& big, const std::vector<FeatureId>& small) {
    return std::includes(big.begin(), big.end(), small.begin(), small.end());
}

// The disclosure rule that makes the knowledge-based dialogue and the full-information one
// agree (culture.h, Argument::hypothesis_discloses): a hypothesis reads only its speaker, and
// uttering a form discloses at least every feature its verifiers read.
void check_disclosure(const Reader& r, std::size_t at, const Culture& c, const Argument& a) {
    bool other_too = false;
    std::vector<FeatureId> hypothesis = chunk_reads(c, a.hypothesis, other_too);
    if (other_too) {
        r.fail_at(at, fmt::format("argument '{}': the hypothesis verifier reads `other`", a.name));
    }
    if (a.motion) {
        return;
    }
    std::vector<FeatureId> fact = chunk_reads(c, a.fact, other_too);
    if (!covers(a.fact_discloses, fact)) {
        r.fail_at(at, fmt::format("argument '{}': fact_discloses misses a feature the fact "
                                  "verifier reads",
                                  a.name));
    }
    if (!covers(a.hypothesis_discloses, fact) || !covers(a.hypothesis_discloses, hypothesis)) {
        r.fail_at(at, fmt::format("argument '{}': hypothesis_discloses misses a feature its "
                                  "verifiers read",
                                  a.name));
    }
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

// Spending is counted in int32: whatever a dialogue can spend in total must fit.
void check_cost_totals(const Reader& r, const Culture& c) {
    std::int64_t nodes = 0;
    for (const Argument& a : c.arguments) {
        nodes += spendable_cost(a.hypothesis_cost, a.fact_cost, a.motion);
    }
    std::int64_t features = 0;
    for (const Feature& f : c.features) {
        features += f.cost;
    }
    if (nodes > kMaxTotalCost || features > kMaxTotalCost) {
        r.fail("the privacy costs add up to more than 2^31 - 1");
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

// The runtime trusts node_attacks to be the alteroceptive expansion of the base attacks.
void check_expansion(const Reader& r, std::size_t at, const Culture& c) {
    Culture expanded;
    expanded.arguments = c.arguments;
    expanded.attacks = c.attacks;
    expand(expanded);
    std::vector<Attack> loaded = c.node_attacks;
    auto key = [](const Attack& x) { return std::pair{x.attacker, x.target}; };
    std::sort(loaded.begin(), loaded.end(),
              [&](const Attack& x, const Attack& y) { return key(x) < key(y); });
    if (loaded != expanded.node_attacks) {
        r.fail_at(at, fmt::format("the {} node attacks are not the expansion of the {} argument "
                                  "attacks ({} expected)",
                                  c.node_attacks.size(), c.attacks.size(),
                                  expanded.node_attacks.size()));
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

} // namespace

std::uint64_t content_hash(const Culture& culture) {
    std::optional<Culture> without_path; // copied only when there is a path to leave out
    if (!culture.source_path.empty()) {
        without_path = culture;
        without_path->source_path.clear();
    }
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (std::uint8_t byte : serialize(without_path ? *without_path : culture)) {
        h = (h ^ byte) * 0x100000001b3ULL;
    }
    return h;
}

std::vector<std::uint8_t> serialize(const Culture& c) {
    Writer w;
    w.raw(kMagic, sizeof kMagic);
    w.u32(kFormatVersion);
    w.str(c.name);
    w.str(c.description);
    w.str(c.source_path);
    w.u8(static_cast<std::uint8_t>(c.accounting));
    w.u8(c.default_budget ? 1 : 0);
    w.i32(c.default_budget.value_or(0));
    write_features(w, c.features);
    w.count(c.code.size());
    w.raw(c.code.data(), c.code.size());
    w.count(c.chunks.size());
    for (const Chunk& k : c.chunks) {
        w.str(k.label);
        w.u32(k.offset);
        w.u32(k.size);
        w.u32(k.max_stack);
        w.location(k.location);
    }
    w.count(c.lines.size());
    for (const LineEntry& e : c.lines) {
        w.u32(e.code_offset);
        w.location(e.location);
    }
    w.count(c.arguments.size());
    for (const Argument& a : c.arguments) {
        w.str(a.name);
        w.str(a.sentence);
        w.str(a.hypothesis_sentence);
        w.u8(a.motion ? 1 : 0);
        w.i32(a.hypothesis_cost);
        w.i32(a.fact_cost);
        w.u32(a.hypothesis);
        w.u32(a.fact);
        write_ids(w, a.hypothesis_discloses);
        write_ids(w, a.fact_discloses);
        w.location(a.location);
    }
    write_attacks(w, c.attacks);
    w.count(c.nodes.size());
    for (const Node& n : c.nodes) {
        w.u32(n.argument);
        w.u8(static_cast<std::uint8_t>(n.form));
        w.u8(static_cast<std::uint8_t>(n.role));
    }
    write_attacks(w, c.node_attacks);
    w.count(c.agents.size());
    for (const Agent& agent : c.agents) {
        w.str(agent.name);
        w.str(agent.display_name);
        w.u8(agent.budget ? 1 : 0);
        w.i32(agent.budget.value_or(0));
        w.count(agent.values.size());
        for (Value v : agent.values) {
            w.i32(v);
        }
        w.location(agent.location);
    }
    w.u8(c.population.declared ? 1 : 0);
    w.count(c.population.features.size());
    for (const Distribution& d : c.population.features) {
        w.u8(static_cast<std::uint8_t>(d.kind));
        w.i32(d.low);
        w.i32(d.high);
        w.count(d.weights.size());
        for (double weight : d.weights) {
            w.f64(weight);
        }
    }
    write_ids(w, c.population.constraints);
    std::vector<std::uint8_t> bytes = w.take();
    w.u64(XXH64(bytes.data(), bytes.size(), 0));
    const std::vector<std::uint8_t> checksum = w.take();
    bytes.insert(bytes.end(), checksum.begin(), checksum.end());
    return bytes;
}

namespace {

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

std::optional<std::string> save(const Culture& culture, const std::filesystem::path& path) {
    const std::vector<std::uint8_t> bytes = serialize(culture);
    if (auto error = io::write_file(
            path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()))) {
        return std::move(error->message);
    }
    return std::nullopt;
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
