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
//
// Private to culture_model: what the writer (serialize_write.cpp) and the reader
// (serialize_read.cpp) share.

#pragma once

namespace culture::model::detail {

// The first eight bytes of every .cbin file.
inline constexpr char kMagic[8] = {'C', 'U', 'L', 'T', 'B', 'I', 'N', '\0'};

} // namespace culture::model::detail
