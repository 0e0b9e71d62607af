// halo-bench peer: our reference renderer against VTK's GPU ray caster, in the same run.
#include "Bench.h"

namespace halo::bench {

std::string shellQuote(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

/// The volume as the renderer uploads it: normalised over its value range to uint16.
void writeNormalizedRaw(const Volume& v, const std::string& path) {
    const glm::ivec3 d = v.dims();
    std::vector<std::uint16_t> out(v.voxelCount());
    const double lo = v.minValue(), hi = v.maxValue();
    const double scale = hi > lo ? 65535.0 / (hi - lo) : 0.0;
    std::size_t i = 0;
    for (int z = 0; z < d.z; ++z)
        for (int y = 0; y < d.y; ++y)
            for (int x = 0; x < d.x; ++x, ++i) {
                const double val = v.value(x, y, z);
                out[i] = std::isfinite(val) ? std::uint16_t(std::clamp((val - lo) * scale + 0.5, 0.0, 65535.0)) : 0;
            }
    std::ofstream f(path, std::ios::binary);
    f.write(reinterpret_cast<const char*>(out.data()), std::streamsize(out.size() * 2));
    if (!f) throw InputError(path + ": cannot write");
}

nlohmann::json poseJson(const Camera& c) {
    const glm::dvec3 eye = c.eye(), up = c.rotation * glm::dvec3(0, 1, 0);
    return {{"position", {eye.x, eye.y, eye.z}},
            {"focal_point", {c.target.x, c.target.y, c.target.z}},
            {"view_up", {up.x, up.y, up.z}},
            {"parallel_scale", c.orthoHeight * 0.5}};
}

int Bench::peer() {
    std::ofstream csv;
    if (!o.csv.empty()) {
        csv = openCsv(o.csv);
        csv << "dataset,renderer,median_ms,fps,frames,vtk_over_ours\n";
    }
    const std::string work = o.workDir.empty() ? (fs::temp_directory_path() / ("halo-bench-peer-" + std::to_string(::getpid()))).string()
                                               : o.workDir;
    fs::create_directories(work);
    std::printf("Peer: our reference renderer vs VTK vtkGPUVolumeRayCastMapper, ds = %g voxel, shading on, "
                "%d poses per axis, %d rounds alternating, work dir %s\n",
                o.sampleDistance, o.steps, o.rounds, work.c_str());
    int status = 0;
    for (const std::string& name : o.datasets) {
        const Dataset d = loadDataset(name, o);
        use(d);
        Scene s = baseScene(*d.volume, o.size, o.sampleDistance);
        // VTK's ray caster stops at alpha > 1 - 1/255; use the same threshold.
        s.render.earlyTermination = 1.0 - 1.0 / 255.0;
        const auto poses = rotationPoses(s.camera, o.steps);
        const Volume& v = *d.volume;
        const std::string raw = work + "/" + d.name + ".raw";
        writeNormalizedRaw(v, raw);
        nlohmann::json spec;
        spec["volume"] = {{"path", raw},
                          {"dims", {v.dims().x, v.dims().y, v.dims().z}},
                          {"spacing", {v.spacing().x, v.spacing().y, v.spacing().z}}};
        nlohmann::json tf = nlohmann::json::array();
        for (const ColorPoint& p : s.transferFunction.points())
            tf.push_back({{"value", p.pos * 65535.0}, {"rgba", {p.rgba.r, p.rgba.g, p.rgba.b, p.rgba.a}}});
        spec["transfer_function"] = tf;
        const Lighting& L = s.render.lighting;
        spec["shading"] = {{"enabled", s.render.shading}, {"ambient", L.ambient}, {"diffuse", L.diffuse},
                           {"specular", L.specular}, {"shininess", L.shininess}};
        spec["sample_distance_mm"] = o.sampleDistance * v.unitLength();
        spec["opacity_unit_distance_mm"] = v.unitLength();
        spec["background"] = {s.render.background.r, s.render.background.g, s.render.background.b};
        spec["size"] = {o.size, o.size};
        nlohmann::json pj = nlohmann::json::array();
        for (const Camera& c : poses) pj.push_back(poseJson(c));
        spec["poses"] = pj;
        spec["warmup"] = 1;
        const std::string vtkImage = work + "/" + d.name + "_vtk.png";
        spec["image"] = vtkImage;
        const std::string specPath = work + "/" + d.name + "_spec.json";
        {
            std::ofstream f(specPath);
            f << spec.dump(1);
        }

        std::vector<double> ours, theirs;
        std::string vtkGl;
        Image ourImage;
        for (int round = 0; round < o.rounds; ++round) {
            Timing t = timeFrames(*renderer, s, poses, round == 0, log, "ours (round " + std::to_string(round + 1) + ")");
            if (round == 0) ourImage = t.first;
            ours.insert(ours.end(), t.ms.begin(), t.ms.end());
            const std::string resultPath = work + "/" + d.name + "_vtk_result.json";
            fs::remove(resultPath);
            std::string cmd;
            if (!o.xvfb.empty())
                cmd = o.xvfb + " -s " + shellQuote("-screen 0 " + std::to_string(std::max(o.size, 64) + 16) + "x" +
                                                    std::to_string(std::max(o.size, 64) + 16) + "x24") + " ";
            cmd += shellQuote(o.python) + " " + shellQuote(o.peerScript) + " " + shellQuote(specPath) + " " +
                   shellQuote(resultPath) + (round == 0 ? "" : " --no-image") + (o.quiet ? " --quiet" : "");
            log("  vtk (round %d): %s\n", round + 1, cmd.c_str());
            const int rc = std::system(cmd.c_str());
            std::ifstream rf(resultPath);
            if (rc != 0 || !rf) {
                std::fprintf(stderr, "halo-bench: the VTK peer failed (exit %d): %s\n", rc, cmd.c_str());
                return kRender;
            }
            nlohmann::json res = nlohmann::json::parse(rf);
            for (double ms : res.at("frame_ms")) theirs.push_back(ms);
            vtkGl = res.value("gl_renderer", std::string("?")) + ", " + res.value("gl_version", std::string("?"));
        }
        const double mo = median(ours), mt = median(theirs);
        std::printf("\n%-8s %-44s %10s %8s %7s\n", "dataset", "renderer", "median ms", "fps", "frames");
        std::printf("%-8s %-44s %10.1f %8.3f %7zu\n", d.name.c_str(), "halo reference (no halos)", mo, 1000.0 / mo, ours.size());
        std::printf("%-8s %-44s %10.1f %8.3f %7zu\n", d.name.c_str(), "VTK vtkGPUVolumeRayCastMapper", mt, 1000.0 / mt,
                    theirs.size());
        std::printf("VTK's GL: %s\n", vtkGl.c_str());
        std::printf("ratio: VTK time / our time = %.3f (ours is %.2fx %s)\n", mt / mo, mt >= mo ? mt / mo : mo / mt,
                    mt >= mo ? "faster" : "slower");
        if (csv) {
            csv << d.name << ",halo_reference," << fmt("%.3f", mo) << ',' << fmt("%.4f", 1000.0 / mo) << ','
                << ours.size() << ',' << fmt("%.4f", mt / mo) << '\n';
            csv << d.name << ",vtk_gpu_raycast," << fmt("%.3f", mt) << ',' << fmt("%.4f", 1000.0 / mt) << ','
                << theirs.size() << ',' << fmt("%.4f", mt / mo) << '\n';
        }
        // The same pose from both: how close the settings are.
        try {
            const Image theirsImg = readImage(vtkImage);
            const Image ourOpaque = overBackground(ourImage, glm::dvec3(s.render.background));
            const ImageDifference diff = compareImages(ourOpaque, theirsImg);
            std::printf("first pose, ours vs VTK: RMSE %.4f, max %.3f, SSIM %.4f\n", diff.rmse, diff.maxAbs, diff.ssim);
            writeIfAsked(o, d.name + "_peer_ours", ourOpaque);
            writeIfAsked(o, d.name + "_peer_vtk", theirsImg);
            writeIfAsked(o, d.name + "_peer_diff_x4", differenceImage(ourOpaque, theirsImg, 4.0f));
        } catch (const Error& e) {
            std::printf("first pose comparison failed: %s\n", e.what());
        }
    }
    if (o.workDir.empty()) fs::remove_all(work);
    return status;
}

} // namespace halo::bench
