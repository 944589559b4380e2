#include "culture/argu/workspace.h"

namespace culture::argu {

Workspace::Workspace() = default;
Workspace::~Workspace() = default;
Workspace::Workspace(Workspace&&) noexcept = default;
Workspace& Workspace::operator=(Workspace&&) noexcept = default;

void Workspace::prepare(std::uint32_t n) {
    if (in.size() != n) {
        in.resize(n);
        out.resize(n);
    }
    if (live_attackers.size() < n) {
        live_attackers.resize(n);
        queue.resize(n);
        local_id.resize(n, kNoLocal);
        residual.reserve(n);
    }
}

} // namespace culture::argu
