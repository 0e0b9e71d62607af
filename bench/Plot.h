#pragma once
// The error-vs-time plot of halo-bench error (OpenImageIO's drawing, no plotting library).
#include "Bench.h"

namespace halo::bench {

/// One configuration of the error grid, measured.
struct GridPoint {
    int m = 0, n = 0;
    bool half = false;
    double ds = 0;
    double ms = 0;
    ImageDifference err;
    bool pareto = false;
};

/// "M4 ds0.5 N4 half": a point's configuration.
std::string pointLabel(const GridPoint& p);

/// The error-vs-time scatter, log-log, colour by M, Pareto front joined and labelled.
void drawPlot(const std::string& path, const std::vector<GridPoint>& pts, const std::string& title,
              double refMs, const GridPoint* deflt);

} // namespace halo::bench
