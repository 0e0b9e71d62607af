// Scene and preset JSON for label maps (scene version 4, preset version 3): the map's path and
// tables, the tint, label styles, and each halo's label influence; labels by name or value.
#include "JsonFields.h"

namespace halo::sceneio {

namespace {

// A label named by "name" and/or "value" (LabelWeight, LabelStyle).
void readLabelRef(Obj& o, std::string& name, int& value) {
    name = o.string("name", "");
    value = o.integer("value", -1, 0, 65535);
    if (name.empty() && value < 0) o.ctx().fail(o.sub("name"), "a label needs a \"name\" or a \"value\"");
}

void writeLabelRef(json& j, const std::string& name, int value) {
    if (!name.empty()) j["name"] = name;
    if (value >= 0) j["value"] = value;
}

} // namespace

LabelInfluence readLabelInfluence(Obj& o) {
    Obj li(o.at("labelInfluence"), o.sub("labelInfluence"), o.ctx());
    LabelInfluence r;
    r.enabled = li.boolean("enabled", true);
    if (li.has("labels")) {
        const json& arr = arrayAt(li, "labels");
        for (std::size_t i = 0; i < arr.size(); ++i) {
            Obj w(arr[i], li.sub("labels") + "[" + std::to_string(i) + "]", o.ctx());
            LabelWeight lw;
            readLabelRef(w, lw.name, lw.value);
            lw.weight = w.number("weight", 1, 0, 1);
            r.labels.push_back(lw);
        }
    }
    return r;
}

json writeLabelInfluence(const LabelInfluence& li) {
    json arr = json::array();
    for (const LabelWeight& w : li.labels) {
        json e = {{"weight", w.weight}};
        writeLabelRef(e, w.name, w.value);
        arr.push_back(e);
    }
    return {{"enabled", li.enabled}, {"labels", arr}};
}

// "labels": the label map (scenes only), its tables, the tint and the label styles.
void readLabelSettings(Obj& root, LabelSettings& ls, const std::string& baseDir, bool files) {
    if (!root.has("labels")) return;
    Obj o(root.at("labels"), root.sub("labels"), root.ctx());
    auto resolve = [&](const std::string& p) { return pathFromFile(p, baseDir); };
    if (files) {
        ls.path = o.string("path", "");
        if (o.has("path") && ls.path.empty()) o.ctx().fail(o.sub("path"), "empty");
        if (!ls.path.empty()) ls.path = resolve(ls.path);
        if (o.has("tables")) {
            const json& arr = arrayAt(o, "tables");
            for (std::size_t i = 0; i < arr.size(); ++i) {
                if (!arr[i].is_string() || arr[i].get<std::string>().empty())
                    o.ctx().fail(o.sub("tables") + "[" + std::to_string(i) + "]", "expected a file name");
                ls.tables.push_back(resolve(arr[i].get<std::string>()));
            }
        }
    }
    ls.tint = o.number("tint", ls.tint, 0, 1);
    if (o.has("styles")) {
        const json& arr = arrayAt(o, "styles");
        for (std::size_t i = 0; i < arr.size(); ++i) {
            Obj so(arr[i], o.sub("styles") + "[" + std::to_string(i) + "]", o.ctx());
            LabelStyle st;
            readLabelRef(so, st.name, st.value);
            st.visible = so.boolean("visible", st.visible);
            st.opacity = so.number("opacity", st.opacity, 0, 1);
            st.solid = so.number("solid", st.solid, 0, 1);
            if (so.has("color")) {
                st.recolor = true;
                st.color = so.vec<3>("color", st.color, 0, 1);
            }
            ls.styles.push_back(st);
        }
    }
}

json writeLabelSettings(const LabelSettings& ls, const std::string& baseDir, bool files) {
    json j = json::object();
    auto rel = [&](const std::string& p) { return pathForFile(p, baseDir); };
    if (files) {
        if (!ls.path.empty()) j["path"] = rel(ls.path);
        if (!ls.tables.empty()) {
            json t = json::array();
            for (const auto& p : ls.tables) t.push_back(rel(p));
            j["tables"] = t;
        }
    }
    j["tint"] = ls.tint;
    json st = json::array();
    for (const LabelStyle& s : ls.styles) {
        json e = {{"visible", s.visible}, {"opacity", s.opacity}};
        if (s.solid > 0) e["solid"] = s.solid;
        writeLabelRef(e, s.name, s.value);
        if (s.recolor) e["color"] = vecJson<3>(s.color);
        st.push_back(e);
    }
    j["styles"] = st;
    return j;
}

} // namespace halo::sceneio
