// The strategy registry: built-ins first, then whatever users register (before starting threads).

#include "culture/base/suggest.h"
#include "culture/dialogue/builtin_strategies.h"
#include "culture/dialogue/strategy.h"

#include <mutex>

namespace culture::dialogue {

namespace {

struct Registry {
    std::mutex mutex;
    std::vector<BuiltinStrategy> entries = builtin_strategies();
};

Registry& registry() {
    static Registry r;
    return r;
}

} // namespace

std::unique_ptr<Strategy> make_strategy(std::string_view name, const DialogueTables& tables) {
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    for (const BuiltinStrategy& e : r.entries) {
        if (e.name == name) {
            return e.factory(tables);
        }
    }
    return nullptr;
}

std::vector<std::string> strategy_names() {
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    std::vector<std::string> names;
    for (const BuiltinStrategy& e : r.entries) {
        names.push_back(e.name);
    }
    return names;
}

std::string unknown_strategy_message(std::string_view name) {
    const std::vector<std::string> names = strategy_names();
    std::string list;
    for (const std::string& n : names) {
        list += (list.empty() ? "" : ", ") + n;
    }
    return "unknown strategy '" + std::string(name) + "' (strategies: " + list + ")" +
           base::did_you_mean(name, names);
}

std::string strategy_description(std::string_view name) {
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    for (const BuiltinStrategy& e : r.entries) {
        if (e.name == name) {
            return e.description;
        }
    }
    return {};
}

bool register_strategy(std::string name, std::string description, StrategyFactory factory) {
    Registry& r = registry();
    std::lock_guard lock(r.mutex);
    for (const BuiltinStrategy& e : r.entries) {
        if (e.name == name) {
            return false;
        }
    }
    r.entries.push_back({std::move(name), std::move(description), std::move(factory)});
    return true;
}

} // namespace culture::dialogue
