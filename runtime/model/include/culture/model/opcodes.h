#pragma once
// Opcode enum and tables built from opcodes.def.

#include <cstdint>
#include <string_view>

namespace culture::model {

enum class Opcode : std::uint8_t {
#define OPCODE(name, operand_bytes, stack_effect) name,
#include "culture/model/opcodes.def"
#undef OPCODE
};

inline constexpr std::uint8_t kOpcodeCount = 0
#define OPCODE(name, operand_bytes, stack_effect) +1
#include "culture/model/opcodes.def"
#undef OPCODE
    ;

// Bytes of operand that follow the opcode byte.
inline constexpr std::uint8_t kOperandBytes[] = {
#define OPCODE(name, operand_bytes, stack_effect) operand_bytes,
#include "culture/model/opcodes.def"
#undef OPCODE
};

// Net change of the stack depth.
inline constexpr std::int8_t kStackEffect[] = {
#define OPCODE(name, operand_bytes, stack_effect) stack_effect,
#include "culture/model/opcodes.def"
#undef OPCODE
};

inline constexpr std::string_view kOpcodeNames[] = {
#define OPCODE(name, operand_bytes, stack_effect) #name,
#include "culture/model/opcodes.def"
#undef OPCODE
};

} // namespace culture::model
