// The playground's WebAssembly entry point: culture_request(json) -> json, one request of
// `culture serve` (compiler/driver/SERVE.md) answered by the same culture_serve as the command
// line. The stdlib is embedded at /share/culture/stdlib, where culture/base/resources.h looks
// when the executable's folder is unknown (no /proc/self/exe here).

#include "culture/serve/server.h"

#include <emscripten/emscripten.h>
#include <string>

namespace {

culture::serve::Server& server() {
    static culture::serve::Server instance{culture::serve::Options{}};
    return instance;
}

std::string& last_answer() {
    static std::string answer;
    return answer;
}

} // namespace

// The answer stays valid until the next call (JavaScript copies it at once).
extern "C" EMSCRIPTEN_KEEPALIVE const char* culture_request(const char* request) {
    static std::size_t count = 0;
    const std::string_view line(request);
    last_answer() = line.size() > culture::serve::Server::max_line()
                        ? culture::serve::Server::too_long(++count)
                        : server().handle(line, ++count).line;
    return last_answer().c_str();
}

int main() {
    return 0;
}
