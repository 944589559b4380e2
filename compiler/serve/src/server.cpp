// Framing and dispatch: a line in, a line out, every failure an error answer.
#include "culture/agents/agent_spec.h"
#include "state.h"

#include <fmt/format.h>

namespace culture::serve {

namespace {

Json error_answer(const Json& id, const RequestError& e) {
    return {{"id", id}, {"ok", false}, {"error", {{"code", e.code}, {"message", e.message}}}};
}

std::string dump(const Json& j) {
    return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

using Op = Json (*)(Server::State&, const Json&);

struct NamedOp {
    const char* name;
    Op op;
};

constexpr NamedOp kOps[] = {
    {"compile", op_compile},
    {"play", op_play},
    {"omega", op_omega},
    {"table", op_table},
    {"solve", [](Server::State&, const Json& r) { return op_solve(r); }},
    {"check", op_check},
    {"hover", op_hover},
    {"complete", op_complete},
    {"definition", op_definition},
    {"test", op_test},
    {"export", op_export},
    {"agents", op_agents},
    {"study", op_study},
    {"audit", op_audit},
};

Json answer(Server::State& state, const Json& request) {
    if (!request.is_object()) {
        throw RequestError{"request", "a request is a JSON object"};
    }
    const std::string op = string_field(request, "op", true);
    std::string names;
    for (const NamedOp& o : kOps) {
        if (op == o.name) {
            return o.op(state, request);
        }
        names += std::string(o.name) + ", ";
    }
    throw RequestError{"request", fmt::format("unknown op \"{}\" (ops: {}quit)", op, names)};
}

} // namespace

const Json* field(const Json& request, const char* name) {
    auto it = request.find(name);
    return it == request.end() ? nullptr : &*it;
}

std::string string_field(const Json& request, const char* name, bool required,
                         std::string fallback) {
    const Json* value = field(request, name);
    if (value == nullptr) {
        if (required) {
            throw RequestError{"request", fmt::format("missing \"{}\"", name)};
        }
        return fallback;
    }
    if (!value->is_string()) {
        throw RequestError{"request", fmt::format("\"{}\" must be a string", name)};
    }
    return value->get<std::string>();
}

std::int64_t integer_field(const Json& request, const char* name, std::int64_t lo, std::int64_t hi,
                           std::int64_t fallback) {
    const Json* value = field(request, name);
    if (value == nullptr) {
        return fallback;
    }
    if (!value->is_number_integer() || value->get<std::int64_t>() < lo ||
        value->get<std::int64_t>() > hi) {
        throw RequestError{"request",
                           fmt::format("\"{}\" must be an integer in {}..{}", name, lo, hi)};
    }
    return value->get<std::int64_t>();
}

Loaded& Server::State::culture() {
    if (!loaded) {
        throw RequestError{"request", "no culture is loaded: send a compile request first"};
    }
    return *loaded;
}

Json Server::State::load(model::Culture c) {
    loaded = std::make_unique<Loaded>(std::move(c));
    const model::Culture& k = loaded->culture;
    Json agents = Json::array();
    for (const model::Agent& a : k.agents) {
        agents.push_back(a.name);
    }
    Json motions = Json::array();
    for (const model::Argument& a : k.arguments) {
        if (a.motion) {
            motions.push_back(a.name);
        }
    }
    return {{"culture", k.name},       {"arguments", k.arguments.size()},
            {"nodes", k.nodes.size()}, {"attacks", k.node_attacks.size()},
            {"agents", agents},        {"motions", motions}};
}

Server::Server(Options options) : state_(std::make_unique<State>(std::move(options))) {}
Server::~Server() = default;

std::string Server::too_long(std::size_t line_number) {
    return dump(
        error_answer(nullptr, RequestError{"request", fmt::format("line {}: longer than {} bytes",
                                                                  line_number, max_line())}));
}

Server::Answer Server::handle(std::string_view line, std::size_t line_number) {
    Json id = nullptr;
    Json out;
    try {
        Json request = Json::parse(line, nullptr, false);
        if (request.is_discarded()) {
            throw RequestError{"json", fmt::format("line {}: not JSON", line_number)};
        }
        if (request.is_object()) {
            if (const Json* given = field(request, "id")) {
                id = *given;
            }
            if (field(request, "op") != nullptr && request["op"] == "quit") {
                return {dump(Json{{"id", id}, {"ok", true}}), true};
            }
        }
        out = answer(*state_, request);
        Json framed = {{"id", id}, {"ok", true}};
        framed.update(out);
        out = std::move(framed);
    } catch (const RequestError& e) {
        out = error_answer(id, e);
    } catch (const std::exception& e) {
        // Whatever a request makes throw (a culture too large for a table, memory) is its
        // answer; the server keeps what it had loaded.
        out = error_answer(id, RequestError{"internal", e.what()});
    }
    return {dump(out), false};
}

} // namespace culture::serve
