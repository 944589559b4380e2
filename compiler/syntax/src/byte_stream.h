#pragma once
// An ANTLR character stream over raw bytes: each byte is one "character". The packaged runtime
// decodes UTF-8 and throws on invalid input; reading bytes instead makes binary garbage an
// ordinary lexing problem and makes every ANTLR index a byte offset into our SourceFile. UTF-8
// inside strings and comments passes through untouched (we take token text from the source).

#include <antlr4-runtime.h>
#include <string_view>

namespace culture::syntax {

class ByteStream : public antlr4::ANTLRInputStream {
  public:
    explicit ByteStream(std::string_view bytes) {
        _data.reserve(bytes.size());
        for (char c : bytes) {
            _data.push_back(static_cast<char32_t>(static_cast<unsigned char>(c)));
        }
        // A UTF-8 byte order mark is read as whitespace (offsets stay byte offsets).
        if (bytes.substr(0, 3) == "\xEF\xBB\xBF") {
            _data[0] = _data[1] = _data[2] = U' ';
        }
    }
};

} // namespace culture::syntax
