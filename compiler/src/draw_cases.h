#pragma once
// The agents a population can draw, seen through the features a check reads: every combination
// of the values the population can draw for them, each with its probability (exact), or, when
// there are more than kExactCombinations combinations, kSampledDraws draws with a fixed seed (an
// estimate). The population checks (E058, W007, W008, W009) all measure through this, so they
// share one rule for when a figure is exact.
//
// A case is one agent. The `require` constraints are not applied here: the caller decides what
// a case that breaks them means (E058 counts how far draws get through them; the argument
// checks skip such cases, as the drawer rejects them).

#include "culture/ir/culture_ir.h"
#include "culture/model/culture.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace culture::compiler {

inline constexpr std::uint64_t kExactCombinations = std::uint64_t{1} << 16;
inline constexpr int kSampledDraws = 5000;

// Marks the features an IR expression reads through `self` (into self_reads) and `other`
// (into other_reads; pass the same vector twice to merge them).
void mark_reads(const ir::Culture& c, ir::ExprId root, std::vector<bool>& self_reads,
                std::vector<bool>& other_reads);

class DrawCases {
  public:
    using Visit = std::function<void(const std::vector<model::Value>& values, double weight)>;

    // The features read vary; every other feature holds a value the population can draw.
    DrawCases(const model::Culture& culture, const std::vector<bool>& reads);

    bool exact() const { return exact_; }
    // The combinations visited (exact) or the draws (sampled).
    std::uint64_t count() const { return exact_ ? combinations_ : kSampledDraws; }
    // Every case with its probability (the weights add up to 1; none when some feature read has
    // no value the population can draw).
    void visit(const Visit& visit) const;

  private:
    struct Slot {
        model::FeatureId feature = 0;
        std::vector<model::Value> values;
        std::vector<double> probability;
    };
    const model::Culture& culture_;
    std::vector<Slot> slots_;
    std::vector<model::Value> base_; // every feature at a value the population can draw
    bool exact_ = true;
    std::uint64_t combinations_ = 1;
};

} // namespace culture::compiler
