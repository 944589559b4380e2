#pragma once
// The request/answer engine of `culture serve` (compiler/driver/SERVE.md): one JSON request in,
// one JSON answer out, the culture of the last successful compile (or check) kept loaded. The
// driver feeds it lines from standard input; the playground (playground/) calls it from
// JavaScript. One implementation, so the page gives the answers the command line gives.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace culture::serve {

struct Options {
    std::vector<std::filesystem::path> import_paths; // -I, searched before the stdlib
};

class Server {
  public:
    explicit Server(Options options);
    ~Server();
    Server(const Server&) = delete;
    Server& operator=(const Server&) = delete;

    struct Answer {
        std::string line;  // the answer object, one line (no newline)
        bool quit = false; // the request was {"op": "quit"}
    };
    // Answers one request line (line_number for messages about the line itself). Never throws:
    // every failure is an error answer, and leaves what is loaded as it was.
    Answer handle(std::string_view line, std::size_t line_number);
    // The answer to a line over max_line() bytes (the reader does not keep such a line).
    static std::string too_long(std::size_t line_number);
    static constexpr std::size_t max_line() { return std::size_t{4} << 20; }

    struct State; // the loaded culture, the open document (src/state.h)

  private:
    std::unique_ptr<State> state_;
};

} // namespace culture::serve
