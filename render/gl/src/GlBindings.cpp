#include "halo/GlBindings.h"

#include "halo/FramePlan.h"
#include "halo/Halo.h"
#include "halo/Scene.h"

#include <charconv>
#include <system_error>

namespace halo {

namespace {
// The shortest decimal that reads back as the same double, written as a GLSL float literal.
std::string floatLiteral(double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    std::string s(buf, r.ptr);
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
}
} // namespace

std::vector<std::string> shaderConstantDefines() {
    auto i = [](const char* n, int v) { return std::string(n) + " " + std::to_string(v); };
    auto f = [](const char* n, double v) { return std::string(n) + " " + floatLiteral(v); };
    return {
        i("MAX_HALOS", kMaxHalos),
        i("MAX_HALO_GROUPS", kMaxHaloGroups),
        i("TF_SIZE", kTfSize),
        i("HV_SIZE", kHvSize),
        i("HD_SIZE", kHdSize),
        i("PROFILE_SIZE", kProfileSize),
        f("DIRECTION_EPSILON", kDirectionEpsilon),
        f("GRADIENT_EPSILON", kGradientEpsilon),
        f("SEED_EDGE_CAP", kSeedEdgeCap),
        f("PROFILE_FADE", kProfileFade),
        f("EMISSIVE_MIX_MIN_KEEP", kEmissiveMixMinKeep),
        f("POW_MIN_BASE", kPowMinBase),
        f("POW_MIN_EXPONENT", kPowMinExponent),
        f("POW_MAX_EXPONENT", kPowMaxExponent),
        f("SPREAD_TAP_OUTER", kSpreadTapOuter),
        f("SPREAD_TAP_CENTRE", kSpreadTapCentre),
        f("SEED_MASK_TAP_OUTER", kSeedMaskTapOuter),
        f("SEED_MASK_TAP_CENTRE", kSeedMaskTapCentre),
        f("SUBSTEP_CENTRE", kSubstepCentre),
        f("SURFACE_SUBSAMPLE_WEIGHT", kSurfaceSubsampleWeight),
        f("PROFILE_FILTER_MIN", kProfileFilterMin),
        i("UNIT_VOLUME", kUnitVolume),
        i("UNIT_TF", kUnitTf),
        i("UNIT_COLOR", kUnitColor),
        i("UNIT_ACCUMULATED", kUnitAccumulated),
        i("UNIT_PROFILE", kUnitProfile),
        i("UNIT_HV", kUnitHv),
        i("UNIT_HD", kUnitHd),
        i("UNIT_SLICE_RANGE", kUnitSliceRange),
        i("UNIT_GRADIENT", kUnitGradient),
        i("UNIT_SEED_REDUCED", kUnitSeedReduced),
        i("UNIT_FIELD", kUnitField),
        i("UNIT_SEED", kUnitSeed),
        i("UNIT_CHUNK_SEED", kUnitChunkSeed),
        i("UNIT_SPREAD_IN", kUnitSpreadIn),
        i("UNIT_H0", kUnitH0),
        i("UNIT_LABELS", kUnitLabels),
        i("UNIT_LABEL_TABLE", kUnitLabelTable),
        i("UNIT_SOLID_FIELD", kUnitSolidField),
        i("UNIT_COLOR_VOLUME", kUnitColorVolume),
        i("UNIT_FIELD_NEXT", kUnitFieldNext),
        i("UNIT_PREV_POINT", kUnitPrevPoint),
        i("UNIT_ACCUMULATED_NEW", kUnitAccumulatedNew),
        i("LABEL_ROW_HALO", kLabelRowHalo),
        i("LABEL_ROW_COLOR", kLabelRowColor),
        i("LABEL_ROW_SHOW", kLabelRowShow),
        i("GENERATION_TILE", kGenerationTile),
        i("SEED_MARK", kSeedMark),
        i("MAX_CLIP_PLANES", kMaxClipPlanes),
        i("BUFFER_DIRTY_TILES", kBufferDirtyTiles),
        i("BUFFER_OPEN_TILES", kBufferOpenTiles),
        i("BUFFER_TILE_COMMANDS", kBufferTileCommands),
        i("BUFFER_TILE_POINTS", kBufferTilePoints),
        i("BUFFER_TILE_STATE", kBufferTileState),
        i("BUFFER_TILE_STATS", kBufferTileStats),
        i("MAX_TILE_PASSES", kMaxTilePasses),
    };
}

} // namespace halo
