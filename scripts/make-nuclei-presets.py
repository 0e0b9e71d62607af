#!/usr/bin/env python3
"""Writes the deep-nuclei templates (resources/presets/deep-nuclei-8.json and -16.json): halos
limited to AAL atlas regions, each with a glow of its own hue. Run from the repository root after
changing the structures or hues below: python3 scripts/make-nuclei-presets.py"""
import colorsys
import json

# AAL region stem and hue (0..1) of its glow; left and right get _L / _R.
STRUCTURES = [("Caudate", 0.58), ("Putamen", 0.08), ("Pallidum", 0.17), ("Thalamus", 0.33),
              ("Hippocampus", 0.88), ("Amygdala", 0.0), ("Insula", 0.5), ("Cingulum_Ant", 0.75)]


def rgb(h, s=0.75, v=1.0):
    return [round(c, 3) for c in colorsys.hsv_to_rgb(h % 1.0, s, v)]


def halo(name, labels, hue):
    c, light = rgb(hue), rgb(hue, 0.35, 1.0)
    return {"name": name, "type": "emissive",
            "labelInfluence": {"enabled": True, "labels": [{"name": l} for l in labels]},
            "alpha": 0.125, "beta": 32, "gradientScale": "auto", "spread": 0.88,
            "profile": [{"pos": 0.0, "rgba": c + [0]}, {"pos": 0.5, "rgba": c + [0.75]},
                        {"pos": 1.0, "rgba": light + [0.95]}],
            "opacityScale": 1.0}


def styles():
    st = [{"name": "(none)", "visible": False}, {"name": "*", "opacity": 0.04, "color": [0.62, 0.66, 0.76]}]
    for n, h in STRUCTURES:
        for side in "LR":
            st.append({"name": f"{n}_{side}", "opacity": 1, "solid": 0.9, "color": rgb(h, 0.45, 0.85)})
    return st


def write(path, name, description, halos):
    lines = ["{", '  "format": "halo-studio-halo-preset", "version": 5,',
             f'  "name": {json.dumps(name)},', f'  "description": {json.dumps(description)},',
             '  "haloSettings": {"M": 4, "N": 4},', '  "labels": {"tint": 0, "styles": [']
    st = styles()
    lines += ["    " + json.dumps(x) + ("," if i < len(st) - 1 else "") for i, x in enumerate(st)]
    lines += ["  ]},", '  "halos": [']
    lines += ["    " + json.dumps(x) + ("," if i < len(halos) - 1 else "") for i, x in enumerate(halos)]
    lines += ["  ]", "}"]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


eight = [halo(n.replace("_", " ") + " glow", [n + "_L", n + "_R"], h) for n, h in STRUCTURES]
sixteen = [halo(f"{n.replace('_', ' ')} {side} glow", [f"{n}_{side}"], h + dh)
           for n, h in STRUCTURES for side, dh in (("L", 0.0), ("R", 0.04))]
write("resources/presets/deep-nuclei-8.json", "Deep nuclei, 8 halos (AAL)",
      "For an MRI with the AAL atlas: eight deep structures (caudate, putamen, pallidum, thalamus, "
      "hippocampus, amygdala, insula, anterior cingulum) opaque, each with a glow of its own colour "
      "(left and right alike); the rest of the brain faint, skull and skin hidden", eight)
write("resources/presets/deep-nuclei-16.json", "Deep nuclei, 16 halos (AAL)",
      "As the 8-halo template with the left and right structure each a halo of its own: 16 glows, "
      "four groups of four halo channels", sixteen)
