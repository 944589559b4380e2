// The protocol layer: JSON-RPC dispatch, the lifecycle (initialize ... shutdown, exit), the
// document notifications, and the error answers. The features are plain functions
// (language_features.h).
#include "culture/lsp/server.h"

#include "language_features.h"
#include "skim.h"
#include "transport.h"
#include "workspace.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>

namespace culture::lsp {

namespace {

using nlohmann::json;

// JSON-RPC and LSP error codes.
enum ErrorCode : int {
    kParseError = -32700,
    kInvalidRequest = -32600,
    kMethodNotFound = -32601,
    kInvalidParams = -32602,
    kInternalError = -32603,
    kServerNotInitialized = -32002,
};

struct RpcError {
    int code;
    std::string message;
};

class Server {
  public:
    Server(Transport& transport, std::ostream& log, const ServerOptions& options)
        : transport_(transport), log_(log), options_(options), workspace_(options.import_paths) {}

    // Handles one message; false once `exit` was received.
    bool handle(const std::string& body);
    bool shut_down() const { return shutdown_; }
    // Publishes the diagnostics that changes left unpublished (see defer).
    void flush();

  private:
    json request(const std::string& method, const json& params);
    void notification(const std::string& method, const json& params);
    void publish(const std::vector<std::string>& uris);
    // A didChange only records the new text: its diagnostics are published by flush(), when
    // the next message is not a change or no message is waiting. A burst of full-text edits is
    // thus analysed once, for its last text, instead of once per edit.
    void defer(const std::vector<std::string>& uris);
    std::shared_ptr<const Analysis> analysis_of(const json& params);
    void respond_error(const json& id, int code, const std::string& message);

    Transport& transport_;
    std::ostream& log_;
    const ServerOptions& options_;
    Workspace workspace_;
    bool initialized_ = false;
    bool shutdown_ = false;
    bool exit_ = false;
    bool hierarchical_symbols_ = false;
    std::vector<std::string> unpublished_; // URIs changed since their diagnostics were sent
};

void Server::respond_error(const json& id, int code, const std::string& message) {
    transport_.write(
        {{"jsonrpc", "2.0"}, {"id", id}, {"error", {{"code", code}, {"message", message}}}});
}

bool Server::handle(const std::string& body) {
    const json message = json::parse(body, nullptr, false);
    if (message.is_discarded()) {
        log_ << "culture lsp: error: a message is not valid JSON\n";
        respond_error(nullptr, kParseError, "the message is not valid JSON");
        return true;
    }
    const bool has_id = message.is_object() && message.contains("id");
    const json id = has_id ? message["id"] : json(nullptr);
    if (!message.is_object() || !message.contains("method") || !message["method"].is_string() ||
        (has_id && !id.is_number_integer() && !id.is_string())) {
        if (message.is_object() && !message.contains("method") &&
            (message.contains("result") || message.contains("error"))) {
            return true; // a response to a request of ours: the server sends none
        }
        log_ << "culture lsp: error: a message is not a JSON-RPC request or notification\n";
        respond_error(id.is_number_integer() || id.is_string() ? id : json(nullptr),
                      kInvalidRequest, "not a JSON-RPC request or notification");
        return true;
    }
    const std::string method = message["method"].get<std::string>();
    const json params = message.contains("params") ? message["params"] : json::object();
    if (method != "textDocument/didChange") {
        flush(); // whatever this message answers or does comes after the changes' diagnostics
    }
    if (!has_id) {
        try {
            notification(method, params);
        } catch (const json::exception& e) {
            log_ << "culture lsp: error: bad parameters of " << method << ": " << e.what() << "\n";
        }
        return !exit_;
    }
    try {
        json result = request(method, params);
        transport_.write({{"jsonrpc", "2.0"}, {"id", id}, {"result", std::move(result)}});
    } catch (const RpcError& e) {
        respond_error(id, e.code, e.message);
    } catch (const json::exception& e) {
        respond_error(id, kInvalidParams, std::string("bad parameters: ") + e.what());
    } catch (const std::exception& e) {
        log_ << "culture lsp: internal error in " << method << ": " << e.what() << "\n";
        respond_error(id, kInternalError, e.what());
    }
    return true;
}

Position position_of(const json& params) {
    const json& p = params.at("position");
    return {p.at("line").get<std::uint32_t>(), p.at("character").get<std::uint32_t>()};
}

json Server::request(const std::string& method, const json& params) {
    if (method == "initialize") {
        if (initialized_) {
            throw RpcError{kInvalidRequest, "initialize was already received"};
        }
        initialized_ = true;
        const json* symbols = nullptr;
        if (params.contains("capabilities")) {
            symbols = &params["capabilities"];
        }
        hierarchical_symbols_ =
            symbols != nullptr &&
            symbols->value(json::json_pointer(
                               "/textDocument/documentSymbol/hierarchicalDocumentSymbolSupport"),
                           false);
        return {{"capabilities",
                 {{"positionEncoding", "utf-16"},
                  {"textDocumentSync", {{"openClose", true}, {"change", 1}}},
                  {"hoverProvider", true},
                  {"definitionProvider", true},
                  {"completionProvider", {{"triggerCharacters", {"."}}}},
                  {"documentSymbolProvider", true}}},
                {"serverInfo", {{"name", "culture"}, {"version", options_.version}}}};
    }
    if (!initialized_) {
        throw RpcError{kServerNotInitialized, "the server has not been initialized"};
    }
    if (shutdown_) {
        throw RpcError{kInvalidRequest, "the server is shutting down"};
    }
    if (method == "shutdown") {
        shutdown_ = true;
        return nullptr;
    }
    if (method == "textDocument/hover") {
        const auto a = analysis_of(params);
        return a ? hover(*a, position_of(params)) : json(nullptr);
    }
    if (method == "textDocument/definition") {
        const auto a = analysis_of(params);
        return a ? definition(*a, position_of(params), workspace_.search_path()) : json(nullptr);
    }
    if (method == "textDocument/completion") {
        const auto a = analysis_of(params);
        return a ? completion(*a, position_of(params), workspace_.search_path())
                 : json{{"isIncomplete", false}, {"items", json::array()}};
    }
    if (method == "textDocument/documentSymbol") {
        const auto a = analysis_of(params);
        return a ? document_symbols(*a, hierarchical_symbols_) : json(nullptr);
    }
    throw RpcError{kMethodNotFound, "unknown method `" + method + "`"};
}

std::shared_ptr<const Analysis> Server::analysis_of(const json& params) {
    const std::string uri = params.at("textDocument").at("uri").get<std::string>();
    if (workspace_.find(uri) == nullptr) {
        throw RpcError{kInvalidParams, "the document " + uri + " is not open"};
    }
    return workspace_.analysis(uri);
}

void Server::notification(const std::string& method, const json& params) {
    if (method == "exit") {
        exit_ = true;
        return;
    }
    if (!initialized_ || shutdown_) {
        return; // LSP: notifications before initialize (and after shutdown) are dropped
    }
    if (method == "textDocument/didOpen") {
        const json& doc = params.at("textDocument");
        publish(workspace_.open(doc.at("uri").get<std::string>(), doc.at("text").get<std::string>(),
                                doc.value("version", 0)));
    } else if (method == "textDocument/didChange") {
        const json& doc = params.at("textDocument");
        const std::string uri = doc.at("uri").get<std::string>();
        const Document* open = workspace_.find(uri);
        std::string text = open != nullptr ? open->text : std::string();
        // Full synchronisation is what the server asks for (textDocumentSync.change = 1), but a
        // change with a range (incremental) is applied too rather than taken for the whole text.
        for (const json& change : params.at("contentChanges")) {
            const std::string& replacement = change.at("text").get_ref<const std::string&>();
            if (!change.contains("range")) {
                text = replacement;
                continue;
            }
            const LineIndex lines(text);
            const json& range = change.at("range");
            const auto at = [&](const char* end) {
                return lines.offset({range.at(end).at("line").get<std::uint32_t>(),
                                     range.at(end).at("character").get<std::uint32_t>()});
            };
            const std::uint32_t begin = at("start");
            const std::uint32_t end = std::max(begin, at("end"));
            text.replace(begin, end - begin, replacement);
        }
        defer(workspace_.change(uri, std::move(text), doc.value("version", 0)));
    } else if (method == "textDocument/didClose") {
        const std::string uri = params.at("textDocument").at("uri").get<std::string>();
        std::vector<std::string> touched = workspace_.close(uri);
        // The closed document's diagnostics are cleared; its importers recompile from disk.
        transport_.write({{"jsonrpc", "2.0"},
                          {"method", "textDocument/publishDiagnostics"},
                          {"params", {{"uri", uri}, {"diagnostics", json::array()}}}});
        touched.erase(touched.begin());
        publish(touched);
    }
    // Anything else ($/cancelRequest, initialized, didSave, ...) needs nothing from the server.
}

void Server::defer(const std::vector<std::string>& uris) {
    for (const std::string& uri : uris) {
        if (std::find(unpublished_.begin(), unpublished_.end(), uri) == unpublished_.end()) {
            unpublished_.push_back(uri);
        }
    }
}

void Server::flush() {
    std::vector<std::string> uris;
    uris.swap(unpublished_);
    publish(uris);
}

void Server::publish(const std::vector<std::string>& uris) {
    for (const std::string& uri : uris) {
        const std::shared_ptr<const Analysis> a = workspace_.analysis(uri);
        if (!a) {
            continue;
        }
        json params = {{"uri", uri}, {"diagnostics", diagnostics_of(*a)}};
        if (const Document* doc = workspace_.find(uri)) {
            params["version"] = doc->version;
        }
        transport_.write({{"jsonrpc", "2.0"},
                          {"method", "textDocument/publishDiagnostics"},
                          {"params", std::move(params)}});
    }
}

} // namespace

int serve(std::istream& in, std::ostream& out, std::ostream& log, const ServerOptions& options) {
    Transport transport(in, out, log, options.max_message_bytes);
    Server server(transport, log, options);
    std::optional<Incoming> ahead; // read to look at, not yet handled
    for (;;) {
        if (!ahead && !transport.input_waiting()) {
            server.flush(); // idle: the last change of a burst gets its diagnostics now
        }
        Incoming incoming = ahead ? std::move(*ahead) : transport.read();
        ahead.reset();
        // A didChange that the waiting message replaces with a whole text is dropped unparsed:
        // its diagnostics would have been deferred and superseded anyway (skim.h).
        // Only a didChange looks ahead, so that messages are otherwise read (and their framing
        // errors logged) in turn.
        while (incoming.kind == Incoming::Kind::Message && transport.input_waiting() &&
               skim_change(incoming.body).has_value()) {
            Incoming next = transport.read();
            if (next.kind == Incoming::Kind::Message && supersedes(next.body, incoming.body)) {
                incoming = std::move(next);
                continue;
            }
            ahead = std::move(next);
            break;
        }
        if (incoming.kind == Incoming::Kind::End || incoming.kind == Incoming::Kind::Broken) {
            if (!server.shut_down()) {
                log << "culture lsp: the input ended without shutdown and exit\n";
            }
            return server.shut_down() ? 0 : 1;
        }
        if (incoming.kind == Incoming::Kind::Skipped) {
            continue;
        }
        if (!server.handle(incoming.body)) {
            return server.shut_down() ? 0 : 1;
        }
    }
}

} // namespace culture::lsp
