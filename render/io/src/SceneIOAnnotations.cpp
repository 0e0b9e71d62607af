// A scene's "annotations" (scene version 13): the scale bar, the orientation letters and the
// callouts, read with the same checks as the rest of the scene file (JsonFields.h).
#include "JsonFields.h"

namespace halo::sceneio {

void readAnnotations(Obj& root, Annotations& a) {
    if (!root.has("annotations")) return;
    Obj o(root.at("annotations"), "$.annotations", root.ctx());
    a.scaleBarMm = o.number("scaleBarMm", a.scaleBarMm, 0, 10000);
    if (o.has("scaleBarCorner")) {
        const std::string c = o.string("scaleBarCorner", "auto");
        if (!parseFigureCorner(c, a.scaleBarCorner))
            o.ctx().fail(o.sub("scaleBarCorner"), "'" + c + "' is not auto, bottom-left, bottom-right, top-left or top-right");
    }
    a.orientationLetters = o.boolean("orientationLetters", a.orientationLetters);
    if (o.has("callouts")) {
        const json& arr = arrayAt(o, "callouts");
        a.callouts.clear();
        for (std::size_t i = 0; i < arr.size(); ++i) {
            Obj c(arr[i], o.sub("callouts") + "[" + std::to_string(i) + "]", o.ctx());
            Callout co;
            co.name = c.string("name", "");
            co.value = c.integer("value", 0, 0, 1 << 30);
            if (co.name.empty() && co.value == 0) c.ctx().fail(c.sub("name"), "a callout needs a label name or value");
            if (c.has("anchor")) {
                co.anchor = c.vec<3>("anchor", co.anchor, -1e6, 1e6);
                co.anchored = true;
            }
            a.callouts.push_back(co);
        }
    }
}

json writeAnnotations(const Annotations& a) {
    json j = json::object();
    if (a.scaleBarMm > 0) j["scaleBarMm"] = a.scaleBarMm;
    if (a.scaleBarCorner != FigureCorner::Auto) j["scaleBarCorner"] = figureCornerName(a.scaleBarCorner);
    if (a.orientationLetters) j["orientationLetters"] = true;
    if (!a.callouts.empty()) {
        json arr = json::array();
        for (const auto& c : a.callouts) {
            json e = json::object();
            if (!c.name.empty()) e["name"] = c.name;
            if (c.value) e["value"] = c.value;
            if (c.anchored) e["anchor"] = vecJson<3>(c.anchor);
            arr.push_back(e);
        }
        j["callouts"] = arr;
    }
    return j;
}

} // namespace halo::sceneio
