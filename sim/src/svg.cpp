#include "culture/sim/svg.h"

#include "culture/base/text.h"

#include <fmt/format.h>

namespace culture::sim {

namespace {

// Boat colours: blues and greens for the west side, reds and oranges for the east.
std::string boat_colour(std::uint32_t i, bool from_west) {
    static constexpr const char* west[] = {"#1f77b4", "#2ca02c", "#17becf", "#4e79a7",
                                           "#59a14f", "#76b7b2", "#3366cc", "#109618"};
    static constexpr const char* east[] = {"#d62728", "#ff7f0e", "#e377c2", "#e15759",
                                           "#f28e2b", "#b07aa1", "#dc3912", "#ff9900"};
    return from_west ? west[i % 8] : east[i % 8];
}

} // namespace

std::string trajectories_svg(const ReplayInput& in) {
    const ScenarioParams& sp = in.params.scenario;
    constexpr double width = 1600.0, height = 420.0, top = 40.0, plot_height = 340.0;
    const double half_span = 2.5 * sp.band; // metres shown each side of the midline
    const double sx = width / sp.length;
    const double sy = plot_height / (2.0 * half_span);
    auto X = [&](double x) { return x * sx; };
    auto Y = [&](double y) { return top + plot_height / 2.0 - y * sy; };

    std::string out =
        fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" "
                    "viewBox=\"0 0 {:.0f} {:.0f}\" font-family=\"sans-serif\" font-size=\"12\">\n"
                    "<rect width=\"100%\" height=\"100%\" fill=\"#eef5fa\"/>\n",
                    width, height, width, height);
    out += fmt::format("<text x=\"8\" y=\"18\" font-size=\"14\">culture sim {}: trial {} (seed "
                       "{}), strategy {}, budget {} per boat. Solid Nominal, dashed Subjective, "
                       "dotted Objective. Lateral scale x{:.1f}.</text>\n",
                       base::clip_text(in.culture.name), in.trial, in.seed, in.strategy, in.budget,
                       sy / sx);
    // The midline and a 1 km grid.
    out += fmt::format("<line x1=\"0\" y1=\"{0:.1f}\" x2=\"{1:.0f}\" y2=\"{0:.1f}\" "
                       "stroke=\"#9ab\" stroke-dasharray=\"2,4\"/>\n",
                       Y(0.0), width);
    for (double x = 0.0; x <= sp.length; x += 1000.0) {
        out += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.0f}\" x2=\"{0:.1f}\" y2=\"{2:.0f}\" "
                           "stroke=\"#d5e3ee\"/><text x=\"{0:.1f}\" y=\"{3:.0f}\" "
                           "fill=\"#678\" font-size=\"10\">{4:.0f} km</text>\n",
                           X(x), top, top + plot_height, top + plot_height + 14, x / 1000.0);
    }
    static constexpr const char* dash[] = {"", " stroke-dasharray=\"8,5\"",
                                           " stroke-dasharray=\"2,3\""};
    for (std::size_t i = 0; i < in.scenario.boats.size(); ++i) {
        const BoatPlan& plan = in.scenario.boats[i];
        const std::string colour = boat_colour(static_cast<std::uint32_t>(i), plan.from_west);
        for (RunKind kind : kRunKinds) {
            const auto k = static_cast<std::size_t>(kind);
            const BoatTrack& track = in.workspace.runs[k].boats[i];
            std::string points;
            for (const PathSample& s : track.path) {
                points += fmt::format("{:.1f},{:.1f} ", X(s.x), Y(s.y));
            }
            out += fmt::format("<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"{}\"{} "
                               "points=\"{}\"><title>boat {} {}</title></polyline>\n",
                               colour, k == 0 ? 1.6 : 1.2, dash[k], points, i, run_kind_name(kind));
        }
        out += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"{}\"/>\n",
                           X(plan.start.x()), Y(plan.start.y()), colour);
        out += fmt::format("<path d=\"M{0:.1f},{1:.1f}l6,6m0,-6l-6,6\" stroke=\"{2}\" "
                           "transform=\"translate(-3,-3)\"/>\n",
                           X(plan.goal.x()), Y(plan.goal.y()), colour);
    }
    const RunSummary& n = in.result.runs[0];
    out += fmt::format("<text x=\"8\" y=\"{:.0f}\">Nominal: {} steps, {}/{} arrived, {} "
                       "collisions, min separation {:.0f} m; {} dialogues, {} conceded.</text>\n",
                       height - 10, n.steps, n.arrived, in.scenario.boats.size(), n.collisions,
                       n.min_separation, in.result.dialogues, in.result.conceded);
    out += "</svg>\n";
    return out;
}

} // namespace culture::sim
