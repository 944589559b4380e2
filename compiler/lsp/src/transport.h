#pragma once
// JSON-RPC over a byte stream with LSP's framing: `Content-Length: N` (other headers ignored),
// a blank line, then N bytes of JSON. Reading is bounded: a header line longer than
// kMaxHeaderLine, more than kMaxHeaderLines headers, or a body above the configured limit is
// reported on the log stream and skipped (the body's bytes are read and dropped, so the stream
// stays in step) instead of being buffered.

#include <cstddef>
#include <iosfwd>
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace culture::lsp {

inline constexpr std::size_t kMaxHeaderLine = 4096;
inline constexpr std::size_t kMaxHeaderLines = 32;

struct Incoming {
    enum class Kind : std::uint8_t {
        Message, // body holds one message's bytes
        Skipped, // a malformed or oversized message was reported and dropped
        End,     // the stream ended between messages
        Broken,  // the stream ended inside a message (reported)
    };
    Kind kind = Kind::End;
    std::string body;
};

class Transport {
  public:
    Transport(std::istream& in, std::ostream& out, std::ostream& log, std::size_t max_body)
        : in_(in), out_(out), log_(log), max_body_(max_body) {}
    Incoming read();
    // Whether input is already there to read (buffered, or waiting in the pipe or file), so
    // that read() would not block.
    bool input_waiting() const;
    void write(const nlohmann::json& message);

  private:
    enum class Line : std::uint8_t { Ok, TooLong, End };
    Line read_line(std::string& line);
    void skip_bytes(std::size_t n);

    std::istream& in_;
    std::ostream& out_;
    std::ostream& log_;
    std::size_t max_body_;
};

} // namespace culture::lsp
