#pragma once
// The JSON walking the scene and preset readers share (SceneIO.cpp, SceneIOLabels.cpp): a
// reading context that names the file, and an object that checks each value's type and range,
// reports the keys nobody read, and fails with the value's JSON path.
#include "halo/Error.h"
#include "halo/Halo.h"
#include "halo/Parameters.h"
#include "halo/ReadReport.h"
#include "halo/Scene.h"

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace halo::sceneio {

using nlohmann::json;

struct Ctx {
    std::string origin;
    ReadReport* report;
    [[noreturn]] void fail(const std::string& path, const std::string& msg) const {
        throw InputError(origin + ": " + path + ": " + msg);
    }
    void warn(const std::string& path, const std::string& msg) const {
        if (report) report->warnings.push_back(origin + ": " + path + ": " + msg);
    }
};

inline std::string typeName(const json& j) { return j.type_name(); }

// A JSON object being read: remembers which keys were used to report the others.
class Obj {
public:
    Obj(const json& j, std::string path, const Ctx& c) : j_(j), path_(std::move(path)), c_(c) {
        if (!j.is_object()) c_.fail(path_, "expected an object, found " + typeName(j));
    }
    ~Obj() noexcept(false) {
        if (std::uncaught_exceptions()) return;
        for (auto it = j_.begin(); it != j_.end(); ++it)
            if (!used_.count(it.key())) c_.warn(path_ + "." + it.key(), "unknown key (ignored)");
    }
    bool has(const std::string& k) { used_.insert(k); return j_.contains(k); }
    const json& at(const std::string& k) { used_.insert(k); return j_.at(k); }
    std::string sub(const std::string& k) const { return path_ + "." + k; }
    const Ctx& ctx() const { return c_; }

    double number(const std::string& k, double def, double lo, double hi, bool openLo = false) {
        if (!has(k)) return def;
        return checkNumber(at(k), sub(k), lo, hi, openLo);
    }
    int integer(const std::string& k, int def, int lo, int hi) {
        if (!has(k)) return def;
        const json& v = at(k);
        if (!v.is_number_integer()) c_.fail(sub(k), "expected an integer, found " + typeName(v));
        const auto x = v.get<long long>();
        if (x < lo || x > hi)
            c_.fail(sub(k), std::to_string(x) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
        return int(x);
    }
    bool boolean(const std::string& k, bool def) {
        if (!has(k)) return def;
        const json& v = at(k);
        if (!v.is_boolean()) c_.fail(sub(k), "expected true or false, found " + typeName(v));
        return v.get<bool>();
    }
    std::string string(const std::string& k, const std::string& def) {
        if (!has(k)) return def;
        const json& v = at(k);
        if (!v.is_string()) c_.fail(sub(k), "expected a string, found " + typeName(v));
        return v.get<std::string>();
    }
    // A parameter of the table (Parameters.h): its key and range; `current` when absent.
    double number(const Param& p, double current) { return number(p.key, current, p.lo, p.hi, p.openLo); }
    int integer(const Param& p, int current) { return integer(p.key, current, int(p.lo), int(p.hi)); }
    bool boolean(const Param& p, bool current) { return boolean(p.key, current); }
    template <int N> glm::vec<N, double> vec(const Param& p, glm::vec<N, double> current) {
        return vec<N>(p.key, current, p.lo, p.hi);
    }
    template <int N> glm::vec<N, double> vec(const std::string& k, glm::vec<N, double> def, double lo, double hi) {
        if (!has(k)) return def;
        return checkVec<N>(at(k), sub(k), lo, hi);
    }

    double checkNumber(const json& v, const std::string& p, double lo, double hi, bool openLo = false) const {
        if (!v.is_number()) c_.fail(p, "expected a number, found " + typeName(v));
        const double x = v.get<double>();
        if (!std::isfinite(x) || x < lo || x > hi || (openLo && x <= lo)) {
            std::ostringstream s;
            s << x << " is out of range " << (openLo ? "(" : "[") << lo << ", " << hi << "]";
            c_.fail(p, s.str());
        }
        return x;
    }
    template <int N> glm::vec<N, double> checkVec(const json& v, const std::string& p, double lo, double hi) const {
        if (!v.is_array() || v.size() != N)
            c_.fail(p, "expected an array of " + std::to_string(N) + " numbers, found " +
                           (v.is_array() ? "an array of " + std::to_string(v.size()) : typeName(v)));
        glm::vec<N, double> r;
        for (int i = 0; i < N; ++i) r[i] = checkNumber(v[i], p + "[" + std::to_string(i) + "]", lo, hi);
        return r;
    }

private:
    const json& j_;
    std::string path_;
    const Ctx& c_;
    std::set<std::string> used_;
};

inline const json& arrayAt(Obj& o, const std::string& k) {
    const json& v = o.at(k);
    if (!v.is_array()) o.ctx().fail(o.sub(k), "expected an array, found " + typeName(v));
    return v;
}


template <int N> json vecJson(const glm::vec<N, double>& v) {
    json a = json::array();
    for (int i = 0; i < N; ++i) a.push_back(v[i]);
    return a;
}

/// A path read from a scene file: a relative one is taken relative to the file's folder.
inline std::string pathFromFile(const std::string& p, const std::string& baseDir) {
    namespace fs = std::filesystem;
    if (baseDir.empty() || !fs::path(p).is_relative()) return p;
    return (fs::path(baseDir) / p).lexically_normal().string();
}
/// A path written into a scene file: relative to the file's folder when it can be. A relative
/// path in memory is relative to the working directory (as the command line gave it, or as
/// pathFromFile made it), so it is made absolute first: written as it is, it would be read
/// against the file's folder and name another file (or none).
inline std::string pathForFile(const std::string& p, const std::string& baseDir) {
    namespace fs = std::filesystem;
    if (baseDir.empty() || p.empty()) return p;
    const fs::path abs = fs::absolute(p).lexically_normal();
    const fs::path rel = abs.lexically_relative(fs::absolute(baseDir).lexically_normal());
    return rel.empty() ? abs.string() : rel.string();
}

// Halos, their shared settings and colour ramps (SceneIOHalos.cpp).
ColorRamp readRamp(Obj& o, const std::string& k, const ColorRamp& def);
json writeRamp(const ColorRamp& r);
HaloSharedSettings readHaloSettings(Obj& parent);
json writeHaloSettings(const HaloSharedSettings& s);
/// "halos": at most kMaxHalos.
std::vector<HaloParams> readHalos(Obj& o);
json writeHalo(const HaloParams& h);
/// "annotations" of a scene (SceneIOAnnotations.cpp); the reader leaves `a` as it is when absent.
void readAnnotations(Obj& root, Annotations& a);
json writeAnnotations(const Annotations& a);
// Label references, label influences and label settings (SceneIOLabels.cpp).
LabelInfluence readLabelInfluence(Obj& o);
/// A camera object as scenes and animation keys hold it (SceneIO.cpp).
void readCamera(Obj& o, Camera& cam, ReadReport& local);
json writeCamera(const Camera& c);
json writeLabelInfluence(const LabelInfluence& li);
/// "labels": with `files`, the label map's path and tables (scenes), resolved against baseDir.
void readLabelSettings(Obj& root, LabelSettings& ls, const std::string& baseDir, bool files);
json writeLabelSettings(const LabelSettings& ls, const std::string& baseDir, bool files);

} // namespace halo::sceneio
