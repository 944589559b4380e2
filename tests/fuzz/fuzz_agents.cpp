// libFuzzer target for agent descriptions: `--agents FILE` JSON and inline specs
// (`--pro "name:feature=value,..."`, the REPL's `agent`), read against examples/seat.culture.
// Each must give agents or a SpecError, never a crash; and what it accepts must be agents of the
// culture: one value per feature, each inside its feature's domain.

#include "culture/agents/agent_spec.h"
#include "fuzz_support.h"

#include <cstdint>
#include <string_view>

using namespace culture;

namespace {

void check_agent(const model::Culture& culture, const model::Agent& agent) {
    if (agent.values.size() != culture.features.size() || !agents::is_agent_name(agent.name)) {
        __builtin_trap();
    }
    for (std::size_t f = 0; f < culture.features.size(); ++f) {
        const model::Feature& feature = culture.features[f];
        if (agent.values[f] < feature.min || agent.values[f] > feature.max) {
            __builtin_trap(); // a value outside the domain was accepted
        }
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const model::Culture& culture = fuzz::example_culture("seat.culture");
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const auto json = agents::parse_agents_json(culture, text, culture.agents);
    if (const auto* parsed = std::get_if<std::vector<model::Agent>>(&json)) {
        for (const model::Agent& agent : *parsed) {
            check_agent(culture, agent);
        }
    }
    const auto spec = agents::parse_agent_spec(culture, text, culture.agents);
    if (const auto* agent = std::get_if<model::Agent>(&spec)) {
        check_agent(culture, *agent);
    }
    return 0;
}
