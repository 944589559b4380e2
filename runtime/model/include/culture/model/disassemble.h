#pragma once
// Human-readable listing of verifier bytecode, used by `culture dump --bytecode` and the REPL.

#include "culture/model/culture.h"

#include <string>

namespace culture::model {

// One chunk: "0000  LOAD_SELF     age" ... with feature names resolved and source lines noted.
std::string disassemble(const Culture& culture, ChunkId chunk);
// Every chunk, in order.
std::string disassemble_all(const Culture& culture);

// Checks a chunk is well formed: known opcodes, operands in bounds, feature ids valid, stack
// never underflows, ends in RETURN with depth 1 before it, max_stack covers the deepest point
// and is at most the chunk's size. Returns an error message or empty.
std::string validate_chunk(const Culture& culture, ChunkId chunk);

} // namespace culture::model
