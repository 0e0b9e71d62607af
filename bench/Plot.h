#pragma once
// The error grid's points and its plots of halo-bench error (OpenImageIO's drawing, no plotting
// library): error against frame time, one plot for RMSE and one for the stripe measure.
#include "Bench.h"

namespace halo::bench {

/// Which error a plot or a Pareto front is about.
enum class Metric { Rmse, Stripe };

/// One configuration of the error grid, measured.
struct GridPoint {
    std::string dataset, preset;
    int m = 0, n = 0;
    bool half = false;
    double ds = 0;
    Reconstruction recon = Reconstruction::Linear;
    int sub = 1;  ///< surface sub-samples
    double ms = 0;  ///< what it is ranked by: wallMs or cpuMs (Options::cost)
    double wallMs = 0, cpuMs = 0;  ///< medians of FrameStats::milliseconds and of the CPU time
    double convergedMs = 0;  ///< the converged render's, the same measure, same N and reconstruction
    double slices = 0, generations = 0;  ///< FrameStats means: the work, counted
    ImageDifference err;                 ///< against the converged render (err.stripe: stripeMeasure)
    /// The no-halo pair: the same setting with the halos off against the converged render with
    /// them off; what the volume's own sampling differs by, which the halos cannot be asked to beat.
    double floorRmse = 0, floorStripe = 0;
    bool pareto = false, paretoStripe = false;  ///< on the (time, RMSE) / (time, stripe) front
    bool sceneDefault = false;  ///< what a new scene with this template renders (Parameters.h)
    double value(Metric k) const { return k == Metric::Rmse ? err.rmse : err.stripe; }
    bool onFront(Metric k) const { return k == Metric::Rmse ? pareto : paretoStripe; }
};

/// "M4 ds0.5 N4 half cubic s4": a point's configuration (half, cubic and sub-samples when set).
std::string pointLabel(const GridPoint& p);

/// A horizontal line across a plot: an error level and what it is.
struct PlotLevel {
    double value = 0;
    std::string label;
};

/// The error-vs-time scatter of one metric, log-log, colour by M, size by ds, the Pareto front
/// joined and labelled, the scene default marked, `levels` drawn as dashed lines.
void drawPlot(const std::string& path, const std::vector<GridPoint>& pts, Metric metric, const std::string& title,
              double refMs, const GridPoint* deflt, const std::vector<PlotLevel>& levels = {});

} // namespace halo::bench
