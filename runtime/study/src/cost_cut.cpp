// The replay behind the culture report's counterfactual (cost_cut.h).

#include "cost_cut.h"

#include "culture/base/error.h"
#include "culture/study/options.h"
#include "engine.h"
#include "pool.h"

#include <algorithm>
#include <fmt/format.h>
#include <thread>

namespace culture::study {

namespace {

// Plays the sample of `o` for `culture` and sums the budget rows and `argument`'s audit rows.
AuditCounts replay(const StudyOptions& o, const model::Culture& culture, model::ArgumentId argument,
                   std::int64_t trials, Pool& pool) {
    const std::vector<results::TableSchema> tables = study_tables(Kind::Culture);
    const auto table = [&](std::string_view name) {
        return std::find_if(tables.begin(), tables.end(),
                            [&](const results::TableSchema& t) { return t.name == name; }) -
               tables.begin();
    };
    const auto budgets_table = static_cast<std::size_t>(table("budgets"));
    const auto audit_table = static_cast<std::size_t>(table("audit"));
    const std::size_t rows = static_cast<std::size_t>(o.budget_hi - o.budget_lo) + 2;
    // Row of a budget: LO..HI in order, then unlimited (-1), as the engine writes them.
    const auto row_of = [&](std::int64_t budget) {
        return budget < 0 ? rows - 1 : static_cast<std::size_t>(budget - o.budget_lo);
    };
    AuditCounts sum{std::vector<std::int64_t>(rows, 0), std::vector<std::int64_t>(rows, 0),
                    std::vector<std::int64_t>(rows, 0)};
    Engine engine(o, &culture, pool);
    for (std::int64_t t = 0; t < trials; ++t) {
        const results::UnitRows unit = engine.run(t);
        const auto each = [&](std::size_t t_index, const auto& body) {
            const results::TableSchema& schema = tables[t_index];
            const std::vector<std::int64_t>& flat = unit.rows[t_index];
            for (std::size_t at = 0; at + schema.width() <= flat.size(); at += schema.width()) {
                body(results::RowView(schema, std::span(flat).subspan(at, schema.width())));
            }
        };
        each(budgets_table, [&](const results::RowView& r) {
            sum.dialogues[row_of(r["budget"])] += r["dialogues"];
            sum.conceded[row_of(r["budget"])] += r["conceded"];
        });
        each(audit_table, [&](const results::RowView& r) {
            if (r["argument"] == static_cast<std::int64_t>(argument)) {
                sum.unaffordable[row_of(r["budget"])] += r["unaffordable"];
            }
        });
    }
    return sum;
}

} // namespace

CostCut measure_cost_cut(const results::Store& store, const model::Culture& culture,
                         const std::string& strategy, model::ArgumentId argument,
                         std::int32_t hypothesis_cost, std::int32_t fact_cost) {
    StudyOptions o;
    o.kind = Kind::Culture;
    o.culture_file = "(the report's replay)";
    o.out = o.culture_file;
    o.seed = std::stoull(store.require("seed").value);
    o.budgets = store.require("budgets").value;
    o.strategies = {strategy};
    o.y1 = store.require_number("y1");
    o.y2 = store.require_number("y2");
    const auto study_agents = static_cast<std::int64_t>(store.require_number("agents"));
    const auto study_trials = static_cast<std::int64_t>(store.require_number("trials"));
    if (auto problem = validate(o)) {
        throw base::Error(base::Fault::Internal, "the report's replay: " + *problem);
    }
    // The largest agent count whose ordered pairs fit both bounds, then as many trials as fit.
    const std::int64_t rows = o.budget_hi - o.budget_lo + 2;
    const std::int64_t pairs =
        std::min(kCostCutPairs, std::max<std::int64_t>(2, kCostCutDialogues / rows));
    CostCut cut;
    cut.agents = std::min<std::int64_t>(study_agents, 200);
    while (cut.agents > 2 && cut.agents * (cut.agents - 1) > pairs) {
        --cut.agents;
    }
    cut.trials = std::clamp<std::int64_t>(pairs / (cut.agents * (cut.agents - 1)), 1, study_trials);
    o.agents = cut.agents;
    o.trials = cut.trials;
    if (argument >= culture.arguments.size()) {
        throw base::Error(base::Fault::Internal,
                          fmt::format("the report's replay: no argument {}", argument));
    }
    const unsigned threads = std::clamp<unsigned>(std::thread::hardware_concurrency(), 1,
                                                  static_cast<unsigned>(cut.agents));
    Pool pool(threads);
    cut.before = replay(o, culture, argument, cut.trials, pool);
    model::Culture changed = culture;
    changed.arguments[argument].hypothesis_cost = hypothesis_cost;
    changed.arguments[argument].fact_cost = fact_cost;
    cut.after = replay(o, changed, argument, cut.trials, pool);
    return cut;
}

} // namespace culture::study
