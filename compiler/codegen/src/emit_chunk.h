#pragma once
// Emits one verifier as a straight-line chunk of stack bytecode.

#include "culture/diagnostics/source.h"
#include "culture/ir/culture_ir.h"
#include "culture/model/culture.h"
#include "culture/model/opcodes.h"

#include <string>

namespace culture::codegen {

class ChunkEmitter {
  public:
    ChunkEmitter(const ir::Culture& ir, const diagnostics::SourceManager& sources,
                 model::Culture& out)
        : ir_(ir), sources_(sources), out_(out) {}

    // Appends a chunk computing `expr` (kNoExpr: the constant true) and returns its id.
    model::ChunkId emit(ir::ExprId expr, std::string label, diagnostics::SourceRange where);

    // 1-based line/column of a range in the main file; positions inside imported modules map
    // to `fallback` (the model's locations carry no file).
    model::SourceLocation location(diagnostics::SourceRange range,
                                   model::SourceLocation fallback) const;

    // The verifier range of each chunk emitted (empty for the constant true), in chunk order.
    std::vector<diagnostics::SourceRange> verifier_ranges;

  private:
    void emit_expr(ir::ExprId id);
    void op(model::Opcode opcode, const ir::Expr& source);

    const ir::Culture& ir_;
    const diagnostics::SourceManager& sources_;
    model::Culture& out_;
    std::uint32_t depth_ = 0;
    std::uint32_t max_depth_ = 0;
    model::SourceLocation chunk_location_;
};

} // namespace culture::codegen
