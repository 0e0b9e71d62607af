// halo-bench: the benchmarks (Table 1 of the paper as ratios, the VTK peer, error against run time).
//   table1  the paper's Table 1: the reference renderer against the halo renderer at M = 1, 2, 4, 8
//           with one and with four halos, median frame times over rotations about each axis.
//   peer    our reference renderer against VTK's GPU ray-cast volume mapper (bench/vtk_peer.py,
//           run under Xvfb) at equal settings, in the same invocation, with the ratio.
//   error   image error (RMSE, max, SSIM, stripe measure) against a converged render (M = 1,
//           ds = 0.125) over a grid of settings, per scan and template, against frame time: a CSV,
//           tables, two PNGs with the Pareto fronts, and the draft and final recommendation.
//   scaling the halo frame's share of the reference against the volume's and the output's size,
//           every row in one run, interleaved (rounds repeated: medians a cell).
//   edit    edits (a beta drag, a spread drag, a type switch, a template change) replayed through
//           the studio's preview path: each step's latency and the programs compiled.
// Every frame time is FrameStats::milliseconds (render() including glFinish); a warm-up frame per
// configuration (program compilation, target allocation) is not counted. See bench/README.md.
// Exit codes: 0 done, 2 usage error, 3 an input cannot be read, 4 rendering or the peer failed.
#include "Bench.h"

using namespace halo;
using namespace halo::bench;

int main(int argc, char** argv) {
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress (stderr) and results in order
    Options o;
    try {
        o = parse(argc, argv);
    } catch (const UsageError& e) {
        std::fprintf(stderr, "halo-bench: %s\n(see halo-bench --help)\n", e.msg.c_str());
        return kUsage;
    }
    Bench b;
    b.o = o;
    b.log.quiet = o.quiet;
    try {
        if (o.mode == "error" && !o.fromCsv.empty()) {
            if (o.plot.empty()) throw UsageError{"--from-csv needs --plot"};
            return replot(o);
        }
        b.start();
        int rc = 0;
        if (o.mode == "table1") rc = b.table1();
        else if (o.mode == "peer") rc = b.peer();
        else if (o.mode == "edit") rc = b.edit();
        else if (o.mode == "scaling") rc = b.scaling();
        else rc = b.error();
        std::fflush(stdout);
        return rc;
    } catch (const UsageError& e) {
        std::fprintf(stderr, "halo-bench: %s\n", e.msg.c_str());
        return kUsage;
    } catch (const InputError& e) {
        std::fprintf(stderr, "halo-bench: %s\n", e.what());
        return kInput;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "halo-bench: %s\n", e.what());
        return kRender;
    }
}
