// Listing and well-formedness checks of verifier bytecode. validate_chunk is the gate the .cbin
// loader applies to every chunk, so the VM may run chunks without bounds checks.

#include "culture/model/disassemble.h"

#include "culture/model/opcodes.h"

#include <algorithm>
#include <fmt/format.h>

namespace culture::model {

namespace {

// Values an opcode pops. Every opcode but RETURN pushes exactly one, so pops = 1 - effect.
int pops(Opcode op) {
    if (op == Opcode::RETURN) {
        return 1;
    }
    return 1 - kStackEffect[static_cast<std::uint8_t>(op)];
}

std::uint32_t read_operand(const std::vector<std::uint8_t>& code, std::size_t at, int bytes) {
    std::uint32_t v = 0;
    for (int i = 0; i < bytes; ++i) {
        v |= static_cast<std::uint32_t>(code[at + static_cast<std::size_t>(i)]) << (8 * i);
    }
    return v;
}

// The source position of the expression that emitted code at `offset`, if the line table has one.
const LineEntry* line_for(const Culture& c, std::uint32_t offset) {
    auto it =
        std::upper_bound(c.lines.begin(), c.lines.end(), offset,
                         [](std::uint32_t o, const LineEntry& e) { return o < e.code_offset; });
    if (it == c.lines.begin()) {
        return nullptr;
    }
    return &*std::prev(it);
}

std::string feature_name(const Culture& c, std::uint32_t id) {
    return id < c.features.size() ? c.features[id].name : fmt::format("#{}?", id);
}

} // namespace

std::string validate_chunk(const Culture& c, ChunkId id) {
    if (id >= c.chunks.size()) {
        return fmt::format("no chunk {} ({} chunks)", id, c.chunks.size());
    }
    const Chunk& k = c.chunks[id];
    if (k.offset > c.code.size() || k.size > c.code.size() - k.offset) {
        return fmt::format("'{}' spans code [{}, {}+{}) beyond the {} code bytes", k.label,
                           k.offset, k.offset, k.size, c.code.size());
    }
    if (k.size == 0) {
        return fmt::format("'{}' is empty (a chunk must end in RETURN)", k.label);
    }
    // Every push is at least one byte, so no chunk gets deeper than its size; a larger claim
    // would only make the VM allocate for nothing (a corrupted file could ask for gigabytes).
    if (k.max_stack > k.size) {
        return fmt::format("'{}' claims max_stack {}, more than its {} bytes can reach", k.label,
                           k.max_stack, k.size);
    }
    const std::size_t end = std::size_t{k.offset} + k.size;
    std::size_t pc = k.offset;
    int depth = 0;
    int deepest = 0;
    while (pc < end) {
        const std::size_t at = pc;
        std::uint8_t byte = c.code[pc++];
        if (byte >= kOpcodeCount) {
            return fmt::format("'{}' offset {}: unknown opcode {}", k.label, at - k.offset, byte);
        }
        auto op = static_cast<Opcode>(byte);
        int operand_bytes = kOperandBytes[byte];
        if (end - pc < static_cast<std::size_t>(operand_bytes)) {
            return fmt::format("'{}' offset {}: {} operand runs past the chunk end", k.label,
                               at - k.offset, kOpcodeNames[byte]);
        }
        if (op == Opcode::LOAD_SELF || op == Opcode::LOAD_OTHER) {
            std::uint32_t feature = read_operand(c.code, pc, operand_bytes);
            if (feature >= c.features.size()) {
                return fmt::format("'{}' offset {}: {} of feature {} ({} features)", k.label,
                                   at - k.offset, kOpcodeNames[byte], feature, c.features.size());
            }
        }
        pc += static_cast<std::size_t>(operand_bytes);
        if (depth < pops(op)) {
            return fmt::format("'{}' offset {}: {} underflows the stack (depth {})", k.label,
                               at - k.offset, kOpcodeNames[byte], depth);
        }
        if (op == Opcode::RETURN) {
            if (pc != end) {
                return fmt::format("'{}' offset {}: RETURN before the chunk end", k.label,
                                   at - k.offset);
            }
            if (depth != 1) {
                return fmt::format("'{}': RETURN with stack depth {} (must be 1)", k.label, depth);
            }
            break;
        }
        depth += kStackEffect[byte];
        deepest = std::max(deepest, depth);
        if (pc == end) {
            return fmt::format("'{}' does not end in RETURN", k.label);
        }
    }
    if (static_cast<std::uint32_t>(deepest) > k.max_stack) {
        return fmt::format("'{}' reaches stack depth {} above its max_stack {}", k.label, deepest,
                           k.max_stack);
    }
    return {};
}

std::string disassemble(const Culture& c, ChunkId id) {
    if (id >= c.chunks.size()) {
        return fmt::format("; no chunk {}\n", id);
    }
    const Chunk& k = c.chunks[id];
    std::string out =
        fmt::format("chunk {} '{}' (size {}, max_stack {})", id + 1, k.label, k.size, k.max_stack);
    if (k.location.line != 0) {
        out += fmt::format(" at {}:{}", k.location.line, k.location.column);
    }
    out += '\n';
    std::string problem = validate_chunk(c, id);
    if (!problem.empty()) {
        out += fmt::format("  ; malformed: {}\n", problem);
        return out;
    }
    const LineEntry* last_line = nullptr;
    std::size_t pc = k.offset;
    const std::size_t end = std::size_t{k.offset} + k.size;
    while (pc < end) {
        const auto at = static_cast<std::uint32_t>(pc);
        std::uint8_t byte = c.code[pc++];
        auto op = static_cast<Opcode>(byte);
        int operand_bytes = kOperandBytes[byte];
        std::uint32_t operand = read_operand(c.code, pc, operand_bytes);
        pc += static_cast<std::size_t>(operand_bytes);
        std::string text;
        if (op == Opcode::PUSH_CONST) {
            text = fmt::format("{}", static_cast<std::int32_t>(operand));
        } else if (op == Opcode::LOAD_SELF || op == Opcode::LOAD_OTHER) {
            text = feature_name(c, operand);
        }
        std::string line =
            fmt::format("  {:04}  {:<11} {}", at - k.offset, kOpcodeNames[byte], text);
        const LineEntry* source = line_for(c, at);
        if (source != nullptr && source != last_line && source->location.line != 0) {
            while (line.size() < 40) {
                line += ' ';
            }
            line += fmt::format("; line {}", source->location.line);
            last_line = source;
        }
        while (!line.empty() && line.back() == ' ') {
            line.pop_back();
        }
        out += line;
        out += '\n';
    }
    return out;
}

std::string disassemble_all(const Culture& c) {
    std::string out;
    for (ChunkId id = 0; id < c.chunks.size(); ++id) {
        if (id > 0) {
            out += '\n';
        }
        out += disassemble(c, id);
    }
    return out;
}

} // namespace culture::model
