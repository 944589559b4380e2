#include "culture/sim/svg.h"

#include "culture/base/text.h"
#include "culture/sim/encounter.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace culture::sim {

namespace {

// Boat colours by fleet: blues and greens for the first (the parade's west), reds and oranges
// for the second (its east), then purples, browns and greys.
std::string boat_colour(std::uint32_t i, std::uint32_t fleet) {
    static constexpr const char* palettes[][8] = {
        {"#1f77b4", "#2ca02c", "#17becf", "#4e79a7", "#59a14f", "#76b7b2", "#3366cc", "#109618"},
        {"#d62728", "#ff7f0e", "#e377c2", "#e15759", "#f28e2b", "#b07aa1", "#dc3912", "#ff9900"},
        {"#9467bd", "#6a3d9a", "#8e6bb8", "#5b4b8a", "#a05195", "#7a5195", "#665191", "#bc5090"},
        {"#8c564b", "#a0522d", "#7f4f24", "#b07d48", "#936639", "#6f4e37", "#a47148", "#8b5a2b"},
        {"#555555", "#7f7f7f", "#2f4f4f", "#696969", "#4d5d53", "#5f6a6a", "#3e4a52", "#707b7c"},
    };
    return palettes[fleet % 5][i % 8];
}

struct Box {
    double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
    void add(double x, double y) {
        x0 = std::min(x0, x);
        y0 = std::min(y0, y);
        x1 = std::max(x1, x);
        y1 = std::max(y1, y);
    }
};

} // namespace

std::string trajectories_svg(const ReplayInput& in) {
    // What is drawn: every path, start, goal and obstacle, and the whole water unless they are
    // a long narrow band (the parade's: 20 km of paths a few hundred metres wide, drawn with
    // its short axis exaggerated), with a margin.
    const Water& water = in.scenario.water;
    Box box;
    for (const RunRecord& run : in.workspace.runs) {
        for (const BoatTrack& t : run.boats) {
            for (const PathSample& s : t.path) {
                box.add(s.x, s.y);
            }
        }
    }
    for (const BoatPlan& b : in.scenario.boats) {
        box.add(b.start.x(), b.start.y());
        box.add(b.goal.x(), b.goal.y());
    }
    for (const Polygon& o : in.scenario.water.obstacles) {
        for (const Eigen::Vector2d& v : o.points) {
            box.add(v.x(), v.y());
        }
    }
    auto padded = [](const Box& b) {
        const double pad = std::max(50.0, 0.05 * std::max(b.x1 - b.x0, b.y1 - b.y0));
        return Box{b.x0 - pad, b.y0 - pad, b.x1 + pad, b.y1 + pad};
    };
    // A band drawn 1600 x 340 px (so exaggerated at least x1); anything else at one scale, as
    // large as fits 1600 x 900 px, the picture as wide as its plot (at least the 900 px its two
    // lines of text take).
    constexpr double max_width = 1600.0, max_height = 900.0, band_height = 340.0;
    constexpr double min_width = 900.0, top = 58.0, bottom = 62.0;
    const Box outline = padded(box);
    const bool exaggerate =
        outline.x1 - outline.x0 > max_width / band_height * (outline.y1 - outline.y0);
    if (exaggerate) { // the band's margin across it is a tenth of its own width
        const double pad_y = std::max(50.0, 0.1 * (box.y1 - box.y0));
        box = {outline.x0, box.y0 - pad_y, outline.x1, box.y1 + pad_y};
    } else {
        box.add(water.min.x(), water.min.y());
        box.add(water.max.x(), water.max.y());
        box = padded(box);
    }
    const double w = box.x1 - box.x0, h = box.y1 - box.y0;
    const double sx = exaggerate ? max_width / w : std::min(max_width / w, max_height / h);
    const double plot_height = exaggerate ? band_height : h * sx;
    const double sy = exaggerate ? plot_height / h : sx;
    const double plot_width = w * sx;
    const double width = std::max(min_width, plot_width);
    const double height = top + plot_height + bottom;
    auto X = [&](double x) { return (x - box.x0) * sx; };
    auto Y = [&](double y) { return top + (box.y1 - y) * sy; };

    std::string out =
        fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" "
                    "viewBox=\"0 0 {:.0f} {:.0f}\" font-family=\"sans-serif\" font-size=\"12\">\n"
                    "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n"
                    "<rect x=\"0\" y=\"{:.0f}\" width=\"{:.0f}\" height=\"{:.0f}\" "
                    "fill=\"#eef5fa\"/>\n",
                    width, height, width, height, top, plot_width, plot_height);
    out +=
        fmt::format("<text x=\"8\" y=\"20\" font-size=\"14\">{}: trial {} (seed {}), "
                    "strategy {}, budget {} per boat.</text>\n"
                    "<text x=\"8\" y=\"40\">Solid Nominal, dashed Subjective, dotted "
                    "Objective.{}</text>\n",
                    base::xml_text(view_title(in)), in.trial, in.seed, base::xml_text(in.strategy),
                    in.budget, exaggerate ? fmt::format(" Lateral scale x{:.1f}.", sy / sx) : "");
    // A grid, then the water's edges inside the plot's clip (a water larger than the view
    // would draw its edges over the title and the axes).
    const double grid = std::max(w, h) > 4000.0 ? 1000.0 : 100.0;
    double grid_y = grid; // the exaggerated axis: lines at least 30 px apart
    for (double step : {100.0, 200.0, 500.0}) {
        if (exaggerate && step * sy >= 30.0 && grid_y == grid) {
            grid_y = step;
        }
    }
    for (double x = std::ceil(box.x0 / grid) * grid; x <= box.x1; x += grid) {
        // A label at the right edge ends there rather than running off the picture.
        const char* anchor = X(x) > width - 40.0 ? " text-anchor=\"end\"" : "";
        out += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.0f}\" x2=\"{0:.1f}\" y2=\"{2:.0f}\" "
                           "stroke=\"#d5e3ee\"/><text x=\"{0:.1f}\" y=\"{3:.0f}\" "
                           "fill=\"#678\" font-size=\"10\"{5}>{4:g} km</text>\n",
                           X(x), top, top + plot_height, top + plot_height + 14, x / 1000.0 + 0.0,
                           anchor); // + 0.0: no "-0 km"
    }
    for (double y = std::ceil(box.y0 / grid_y) * grid_y; y <= box.y1; y += grid_y) {
        out += fmt::format("<line x1=\"0\" y1=\"{0:.1f}\" x2=\"{1:.0f}\" y2=\"{0:.1f}\" "
                           "stroke=\"#d5e3ee\"/><text x=\"2\" y=\"{2:.1f}\" fill=\"#678\" "
                           "font-size=\"10\">{3:g} km</text>\n",
                           Y(y), plot_width, Y(y) < top + 12.0 ? Y(y) + 11 : Y(y) - 2,
                           y / 1000.0 + 0.0); // at the top, below its line: not over the legend
    }
    // The clip keeps an exaggerated path inside the plot.
    out += fmt::format("<clipPath id=\"plot\"><rect x=\"0\" y=\"{:.0f}\" width=\"{:.0f}\" "
                       "height=\"{:.0f}\"/></clipPath>\n<g clip-path=\"url(#plot)\">\n",
                       top, plot_width, plot_height);
    out += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" "
                       "fill=\"none\" stroke=\"#7fa9c6\" stroke-width=\"2\"/>\n",
                       X(water.min.x()), Y(water.max.y()), X(water.max.x()) - X(water.min.x()),
                       Y(water.min.y()) - Y(water.max.y()));
    for (const Polygon& o : water.obstacles) {
        std::string points;
        for (const Eigen::Vector2d& v : o.points) {
            points += fmt::format("{:.1f},{:.1f} ", X(v.x()), Y(v.y()));
        }
        out += fmt::format("<polygon points=\"{}\" fill=\"#c8b48a\" stroke=\"#7a6a48\"><title>"
                           "{}</title></polygon>\n",
                           points, base::xml_text(base::clip_text(o.name)));
    }
    static constexpr const char* dash[] = {"", " stroke-dasharray=\"8,5\"",
                                           " stroke-dasharray=\"2,3\""};
    for (std::size_t i = 0; i < in.scenario.boats.size(); ++i) {
        const BoatPlan& plan = in.scenario.boats[i];
        const std::string colour = boat_colour(static_cast<std::uint32_t>(i), plan.fleet);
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
    out += "</g>\n";
    const RunSummary& n = in.result.runs[0];
    std::string encounters;
    for (Encounter type : kEncounters) {
        const EncounterSummary& e = in.result.encounters[static_cast<std::size_t>(type)];
        encounters +=
            fmt::format("{}{} {}", encounters.empty() ? "" : ", ", encounter_name(type), e.pairs);
    }
    // Infinite when no two boats were ever in the water together.
    const std::string separation =
        std::isfinite(n.min_separation) ? fmt::format("{:.0f} m", n.min_separation) : "-";
    out += fmt::format("<text x=\"8\" y=\"{:.0f}\">Nominal: {} steps, {}/{} arrived, {} "
                       "collisions, {} obstacle hits, min separation {};</text>\n"
                       "<text x=\"8\" y=\"{:.0f}\">{} dialogues, {} conceded; encounters: "
                       "{}.</text>\n",
                       height - 30, n.steps, n.arrived, in.scenario.boats.size(), n.collisions,
                       n.obstacle_hits, separation, height - 12, in.result.dialogues,
                       in.result.conceded, encounters);
    out += "</svg>\n";
    return out;
}

} // namespace culture::sim
