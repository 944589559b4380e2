#pragma once
// What one agent knows of its adversary: the feature values the adversary disclosed so far.
// Everything else is unknown to it (the VM's three-valued LOAD_OTHER). An agent always knows
// its own description in full, so that is not stored here.

#include "culture/model/culture.h"
#include "culture/vm/machine.h"

#include <cstdint>
#include <span>
#include <vector>

namespace culture::dialogue {

class Knowledge {
  public:
    Knowledge() = default;
    explicit Knowledge(std::size_t features) : values_(features, 0), known_(features, 0) {}

    bool knows(model::FeatureId f) const { return known_[f] != 0; }
    // The adversary's value of f; meaningful only if knows(f).
    model::Value value(model::FeatureId f) const { return values_[f]; }
    // Records a disclosure. Returns true if f was not known before.
    bool learn(model::FeatureId f, model::Value v) {
        bool fresh = known_[f] == 0;
        values_[f] = v;
        known_[f] = 1;
        return fresh;
    }
    std::size_t known_count() const;
    std::size_t features() const { return known_.size(); }

    // The view the verifier VM reads `other` through.
    vm::OtherView view() const { return vm::OtherView{values_, known_}; }

  private:
    std::vector<model::Value> values_;
    std::vector<std::uint8_t> known_;
};

} // namespace culture::dialogue
