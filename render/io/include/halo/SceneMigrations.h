#pragma once
// Scene and preset files of older versions are upgraded one version at a time, as JSON, before
// they are read: each step below turns a file of version v into one of version v + 1 that loads
// to the same scene (SceneIO.h says what each version added). The reader then knows only the
// current version. A step fails (InputError naming the file and the field) where the older
// version could not hold what the file says, and warns where it drops what that version ignored.
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace halo::migrate {

using nlohmann::json;

/// Names the file in a step's errors and warnings.
struct Upgrade {
    std::string origin;
    std::vector<std::string>* warnings = nullptr;
    [[noreturn]] void fail(const std::string& path, const std::string& msg) const;
    void warn(const std::string& path, const std::string& msg) const;
};
/// One step: `doc`, an object of version v, becomes one of version v + 1 ("version" included).
using Step = void (*)(json& doc, const Upgrade& u);

// Scene steps (the number is the version they upgrade from).
void scene1(json& doc, const Upgrade& u);   ///< version 1 had no halos: "halos", "haloSettings" dropped
void scene2(json& doc, const Upgrade& u);   ///< widths at the saved output size: its referenceSize
void scene6(json& doc, const Upgrade& u);   ///< at most four halos
void scene8(json& doc, const Upgrade& u);   ///< seedSubsteps 3 (the default then) is 1
void scene10(json& doc, const Upgrade& u);  ///< surfaceSubsamples 1 when absent
void scene11(json& doc, const Upgrade& u);  ///< a halo's alpha 0.125 when absent
void scene14(json& doc, const Upgrade& u);  ///< reconstruction "linear" when absent
void scene16(json& doc, const Upgrade& u);  ///< haloSettings.generations 0 (every M slices) when absent
// Preset steps.
void preset4(json& doc, const Upgrade& u);  ///< at most four halos, as scene6
void preset5(json& doc, const Upgrade& u);  ///< alpha 0.125 when absent, as scene11
void preset6(json& doc, const Upgrade& u);  ///< generations 0 when absent, as scene16

/// steps[v - 1] upgrades version v (steps that change nothing only count the version up).
std::span<const Step> sceneSteps();
std::span<const Step> presetSteps();
/// Upgrades `doc` (an object; its "version" read and checked already) from `version` to the
/// last version the steps reach.
void upgrade(json& doc, int version, std::span<const Step> steps, const Upgrade& u);

} // namespace halo::migrate
