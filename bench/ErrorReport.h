#pragma once
// halo-bench error's output: the table, the CSV, the two plots (RMSE and stripe measure against
// frame time) and the recommendation (--recommend, --recommend-json) per scan and template.
#include "Plot.h"

namespace halo::bench {

/// The bounds of the recommendation (bench/README.md, "Draft and final", says why these). Both
/// measures are bounded by a factor of a floor, the error the user's default view already has
/// without halos: the no-halo pair (halos off against the converged render with them off) of the
/// scene default (ds 0.5, four surface sub-samples, linear).
struct QualityBounds {
    /// Final: the halos and the faster setting add at most a quarter to that floor (the
    /// tests' stripe goal, at the setting's own sampling, is 1.5).
    static constexpr double kFinal = 1.25;
    /// Draft: four times the floor; for the view while editing, several times faster.
    static constexpr double kDraft = 4.0;
    /// Added to a stripe bound, in 1/255: the measure is a 99.5th percentile of 8-bit
    /// differences, so a floor under 1/255 is quantisation (the tests' slack, too).
    static constexpr double kStripeSlack = 1.0;
    /// The RMSE floor is at least one 8-bit level: a difference averaging under 1/255 over the
    /// image is no change of brightness a figure can show, and the no-halo pair's RMSE lies far
    /// below it (CT head 256^2: 0.0005), while the stripe measure catches the thin lines an
    /// RMSE averages away.
    static constexpr double kMinRmseFloor = 1.0 / 255.0;
};

/// The floor of a scan and template: its scene default's no-halo pair (RMSE at least
/// kMinRmseFloor).
struct Floor {
    double rmse = 0, stripe = 0;
};
Floor floorOf(const std::vector<GridPoint>& pts);

/// Marks the points no other point beats in both time and the metric.
void markPareto(std::vector<GridPoint>& pts, Metric metric);

/// The bound `factor` of the floor, in one measure.
double boundOf(const Floor& f, double factor, Metric metric);
/// Whether a point meets the bound `factor` of the floor in both measures.
bool withinBound(const GridPoint& p, const Floor& f, double factor);

/// The cheapest (median time) point within the bound; null when none is.
const GridPoint* cheapestWithin(const std::vector<GridPoint>& pts, double factor);

class ErrorReport {
public:
    explicit ErrorReport(const Options& o);
    /// One scan and template measured: prints its table, fronts and recommendation, writes its
    /// CSV rows and plots.
    void add(const std::string& dataset, const std::string& preset, std::vector<GridPoint> pts);
    /// After the last: the recommendation over all templates of each scan, and the JSON file.
    void finish();

private:
    void printTable(const std::vector<GridPoint>& pts) const;
    void writeRows(const std::vector<GridPoint>& pts);
    void plot(const std::vector<GridPoint>& pts, const std::string& dataset, const std::string& preset) const;
    void recommend(const std::vector<GridPoint>& pts, const std::string& dataset, const std::string& preset);
    void recommendJoint(const std::string& dataset);

    const Options& o_;
    std::ofstream csv_;
    std::size_t runs_ = 0;
    std::map<std::string, std::vector<std::vector<GridPoint>>> byDataset_;
    nlohmann::json json_ = nlohmann::json::array();
};

} // namespace halo::bench
