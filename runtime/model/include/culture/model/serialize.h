#pragma once
// The .cbin format: a versioned binary image of a model::Culture, written by `culture build`
// and loaded by the runtime without the compiler.

#include "culture/model/culture.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace culture::model {

struct LoadError {
    std::string message; // says what is wrong and where (byte offset), e.g. "bad magic"
};

std::vector<std::uint8_t> serialize(const Culture& culture);
std::variant<Culture, LoadError> deserialize(const std::vector<std::uint8_t>& bytes);

// A culture's identity for the results stores: a 64-bit hash (FNV-1a) of its serialized form
// without the path it was loaded from, so the same culture reached through another path (or on
// another machine) is the same study for --resume and merge.
std::uint64_t content_hash(const Culture& culture);

// File helpers; errors name the path.
std::optional<std::string> save(const Culture& culture, const std::filesystem::path& path);
std::variant<Culture, LoadError> load(const std::filesystem::path& path);

// True if the file (or the bytes) starts with the .cbin magic.
bool looks_compiled(const std::filesystem::path& path);
bool starts_with_magic(std::string_view bytes);

} // namespace culture::model
