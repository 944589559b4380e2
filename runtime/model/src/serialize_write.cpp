// Writing the .cbin format (serialize_format.h): serialize, save and the content hash.

#include "culture/io/file.h"
#include "culture/model/serialize.h"
#include "serialize_format.h"

#include <cstring>
#include <optional>
#include <xxhash.h>

namespace culture::model {

using detail::kMagic;

namespace {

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

std::optional<std::string> save(const Culture& culture, const std::filesystem::path& path) {
    const std::vector<std::uint8_t> bytes = serialize(culture);
    if (auto error = io::write_file(
            path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()))) {
        return std::move(error->message);
    }
    return std::nullopt;
}

} // namespace culture::model
