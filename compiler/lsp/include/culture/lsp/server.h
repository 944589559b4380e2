#pragma once
// `culture lsp`: a Language Server Protocol server for .culture files over a byte stream
// (stdin/stdout in the driver). It answers one message at a time, in order, on the calling
// thread; every answer comes from the compiler's own pipeline (compiler/compile.h).

#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace culture::lsp {

struct ServerOptions {
    std::vector<std::filesystem::path> import_paths; // -I, searched before the defaults
    std::size_t max_message_bytes = std::size_t{64} << 20;
    std::string version; // serverInfo.version
};

// Serves until `exit` or the end of the input. Returns the process status LSP prescribes: 0
// when `shutdown` came before, 1 otherwise. Protocol problems are reported on `log`.
int serve(std::istream& in, std::ostream& out, std::ostream& log, const ServerOptions& options);

} // namespace culture::lsp
