#include "emit_chunk.h"

#include "culture/model/opcodes.h"

#include <algorithm>

namespace culture::codegen {

namespace {

model::Opcode opcode_of(ir::Op op) {
    switch (op) {
    case ir::Op::Const:
        return model::Opcode::PUSH_CONST;
    case ir::Op::LoadSelf:
        return model::Opcode::LOAD_SELF;
    case ir::Op::LoadOther:
        return model::Opcode::LOAD_OTHER;
    case ir::Op::Neg:
        return model::Opcode::NEG;
    case ir::Op::Not:
        return model::Opcode::NOT;
    case ir::Op::Abs:
        return model::Opcode::ABS;
    case ir::Op::Add:
        return model::Opcode::ADD;
    case ir::Op::Sub:
        return model::Opcode::SUB;
    case ir::Op::Mul:
        return model::Opcode::MUL;
    case ir::Op::Div:
        return model::Opcode::DIV;
    case ir::Op::Mod:
        return model::Opcode::MOD;
    case ir::Op::Min:
        return model::Opcode::MIN;
    case ir::Op::Max:
        return model::Opcode::MAX;
    case ir::Op::Eq:
        return model::Opcode::EQ;
    case ir::Op::Ne:
        return model::Opcode::NE;
    case ir::Op::Lt:
        return model::Opcode::LT;
    case ir::Op::Le:
        return model::Opcode::LE;
    case ir::Op::Gt:
        return model::Opcode::GT;
    case ir::Op::Ge:
        return model::Opcode::GE;
    case ir::Op::And:
        return model::Opcode::AND;
    case ir::Op::Or:
        return model::Opcode::OR;
    case ir::Op::Select:
        return model::Opcode::SELECT;
    }
    return model::Opcode::RETURN;
}

} // namespace

model::SourceLocation ChunkEmitter::location(diagnostics::SourceRange range,
                                             model::SourceLocation fallback) const {
    if (range.file != 0 || sources_.size() == 0) {
        return fallback;
    }
    const diagnostics::LineColumn lc = sources_.file(0).line_column(range.begin);
    return {lc.line, lc.column};
}

model::ChunkId ChunkEmitter::emit(ir::ExprId expr, std::string label,
                                  diagnostics::SourceRange where) {
    model::Chunk chunk;
    chunk.label = std::move(label);
    chunk.offset = static_cast<std::uint32_t>(out_.code.size());
    chunk.location = location(where, {});
    chunk_location_ = chunk.location;
    verifier_ranges.push_back(expr == ir::kNoExpr ? diagnostics::SourceRange{} : where);
    depth_ = max_depth_ = 0;
    if (expr == ir::kNoExpr) {
        ir::Expr truth;
        truth.op = ir::Op::Const;
        truth.value = 1;
        truth.range = where;
        op(model::Opcode::PUSH_CONST, truth);
        const std::int32_t one = 1;
        for (int i = 0; i < 4; ++i) {
            out_.code.push_back(
                static_cast<std::uint8_t>(static_cast<std::uint32_t>(one) >> (8 * i)));
        }
    } else {
        emit_expr(expr);
    }
    ir::Expr end;
    end.range = where;
    op(model::Opcode::RETURN, end);
    chunk.size = static_cast<std::uint32_t>(out_.code.size()) - chunk.offset;
    chunk.max_stack = max_depth_;
    out_.chunks.push_back(std::move(chunk));
    return static_cast<model::ChunkId>(out_.chunks.size() - 1);
}

// Writes the opcode byte, tracks the stack depth and records the source position when it
// changes (the line table stays small: one entry per change, not per byte).
void ChunkEmitter::op(model::Opcode opcode, const ir::Expr& source) {
    const auto offset = static_cast<std::uint32_t>(out_.code.size());
    const model::SourceLocation loc = location(source.range, chunk_location_);
    if (out_.lines.empty() || out_.lines.back().location.line != loc.line ||
        out_.lines.back().location.column != loc.column) {
        out_.lines.push_back({offset, loc});
    }
    out_.code.push_back(static_cast<std::uint8_t>(opcode));
    const int effect = model::kStackEffect[static_cast<std::size_t>(opcode)];
    // Every opcode pops its operands before pushing: the deepest point is after the push.
    const auto grown = static_cast<std::int64_t>(depth_) + effect;
    depth_ = static_cast<std::uint32_t>(std::max<std::int64_t>(grown, 0));
    max_depth_ = std::max(max_depth_, depth_);
}

void ChunkEmitter::emit_expr(ir::ExprId id) {
    const ir::Expr& e = ir_.exprs[id];
    for (int i = 0; i < ir::arity(e.op); ++i) {
        emit_expr(e.operands[static_cast<std::size_t>(i)]);
    }
    op(opcode_of(e.op), e);
    if (e.op == ir::Op::Const) {
        const auto bits = static_cast<std::uint32_t>(e.value);
        for (int i = 0; i < 4; ++i) {
            out_.code.push_back(static_cast<std::uint8_t>(bits >> (8 * i)));
        }
    } else if (e.op == ir::Op::LoadSelf || e.op == ir::Op::LoadOther) {
        const auto feature = static_cast<std::uint16_t>(e.feature);
        out_.code.push_back(static_cast<std::uint8_t>(feature & 0xff));
        out_.code.push_back(static_cast<std::uint8_t>(feature >> 8));
    }
}

} // namespace culture::codegen
