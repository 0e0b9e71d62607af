// The parameter table's list (Parameters.h) and the markdown docs/parameters.md holds of it.
#include "halo/Parameters.h"

#include <array>
#include <sstream>

namespace halo {

std::span<const Param* const> allParams() {
    using namespace param;
    static constexpr std::array all{
        &kType, &kSpread, &kAlpha, &kBeta, &kGradientScale, &kOpacityScale,
        &kFocusPoint, &kFocusRadius, &kFocusTransition,
        &kDirectionCenter, &kDirectionWidth, &kDirectionSoftness,
        &kFadeNear, &kFadeFar, &kFadeFarStrength, &kFadeColorAmount,
        &kSlicesPerGeneration, &kGenerations, &kSpreadingPasses, &kDepthWindow, &kResolution, &kReferenceSize,
        &kSampleDistance, &kShading, &kAmbient, &kDiffuse, &kSpecular, &kShininess,
        &kTransparentBackground, &kEarlyTermination, &kPrecomputedGradients, &kSeedSubsteps,
        &kSeedCrossings, &kSurfaceSubsamples, &kProfileFilter, &kVolumeColors, &kReconstruction,
        &kGradientSmoothing};
    return all;
}

namespace {

// 1e+06 reads as 1e6 in the docs.
std::string num(double v) {
    std::ostringstream s;
    s << v;
    std::string t = s.str();
    if (const auto e = t.find("e+"); e != std::string::npos) t.erase(e + 1, t.find_first_not_of("+0", e + 1) - e - 1);
    return t;
}

const char* kindName(ParamKind k) {
    switch (k) {
    case ParamKind::Number: return "number";
    case ParamKind::Integer: return "integer";
    case ParamKind::Boolean: return "true/false";
    case ParamKind::Choice: return "word";
    case ParamKind::Vector: return "3 numbers";
    }
    return "";
}

std::string range(const Param& p) {
    if (p.kind == ParamKind::Boolean) return "";
    if (p.kind == ParamKind::Choice) return p.choices;
    std::string r = (p.openLo ? "(" : "[") + num(p.lo) + ", " + num(p.hi) + "]";
    if (p.kind == ParamKind::Vector) r += " each";
    if (p.defaultText && p.defaultText[0] == '"') r += " or " + std::string(p.defaultText);
    return r;
}

std::string defaultOf(const Param& p) {
    if (p.defaultText) return p.defaultText;
    if (p.kind == ParamKind::Boolean) return p.def != 0 ? "true" : "false";
    return num(p.def);
}

// A table cell: a '|' of the text (|n·v|) would end it.
std::string cell(const std::string& t) {
    std::string r;
    for (char ch : t) r += ch == '|' ? std::string("\\|") : std::string(1, ch);
    return r;
}

} // namespace

std::string parametersMarkdown() {
    std::ostringstream s;
    s << "| key | type | range | default | unit | widget | what it does |\n";
    s << "|---|---|---|---|---|---|---|\n";
    for (const Param* p : allParams())
        s << "| `" << p->path() << "` | " << kindName(p->kind) << " | " << range(*p) << " | " << defaultOf(*p)
          << " | " << p->unit << " | " << cell(p->label) << " | " << cell(p->tooltip) << " |\n";
    return s.str();
}

} // namespace halo
