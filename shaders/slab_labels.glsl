// Labels (slab.frag; docs/halo-pipeline.md, "Label influence"): a label map's labels hidden,
// tinted, recoloured or made solid (LABEL_DISPLAY, LABEL_SOLID), and their halo influences h_l
// (LABEL_MASK: the seeds of those channels, slab_label_seeds.glsl). withLabels and solidNormal
// are stubs without them.
#if defined(LABEL_DISPLAY) || defined(LABEL_MASK)
#define LABELS
layout(binding = UNIT_LABELS) uniform usampler3D uLabels;       // dense label index per voxel
layout(binding = UNIT_LABEL_TABLE) uniform sampler2D uLabelTable; // FramePlan::labelTable, one row each
// The label index of voxel i (inside the volume), from the brick that holds it (bricks.glsl).
#ifdef VOLUME_BRICKS
layout(binding = UNIT_LABEL_BRICKS) uniform usampler3D uLabelBricks[VOLUME_BRICKS - 1];
uint labelFetch(ivec3 i) {
    int b = brickAt(float(i[BRICK_AXIS]));
    i[BRICK_AXIS] -= int(uBrickStart[b]);
    uint r = texelFetch(uLabels, i, 0).r;
    for (int c = 1; c < VOLUME_BRICKS; ++c)
        if (c == b) r = texelFetch(uLabelBricks[c - 1], i, 0).r;
    return r;
}
#else
uint labelFetch(ivec3 i) { return texelFetch(uLabels, i, 0).r; }
#endif
// The label tables at p: the entries of the labels of the 8 voxels around it (nearest lookups,
// clamped at the edges) blended with the trilinear weights, so a label's boundary is a smooth
// ramp (CpuReference.cpp, LabelSampler). Inside a label one lookup does. hGrad[g] receives the
// gradient of the blended h_l of group g's four channels along the index axes (per voxel).
void labelsAt(vec3 p, out vec4 halo[HALO_GROUPS], out vec4 color, out vec2 show, out mat3x4 hGrad[HALO_GROUPS]) {
    vec3 u = p * uVolumeDims - 0.5;
    vec3 fl = floor(u);
    vec3 w = u - fl;
    ivec3 i0 = ivec3(fl), hi = ivec3(uVolumeDims) - 1;
    int l[8];
    bool same = true;
    for (int c = 0; c < 8; ++c) {
        l[c] = int(labelFetch(clamp(i0 + ivec3(c & 1, (c >> 1) & 1, (c >> 2) & 1), ivec3(0), hi)));
        same = same && l[c] == l[0];
    }
    for (int g = 0; g < HALO_GROUPS; ++g) hGrad[g] = mat3x4(0.0);
    if (same) {
        for (int g = 0; g < HALO_GROUPS; ++g) halo[g] = texelFetch(uLabelTable, ivec2(l[0], LABEL_ROW_HALO + g), 0);
        color = texelFetch(uLabelTable, ivec2(l[0], LABEL_ROW_COLOR), 0);
        show = texelFetch(uLabelTable, ivec2(l[0], LABEL_ROW_SHOW), 0).rg;
        return;
    }
    for (int g = 0; g < HALO_GROUPS; ++g) halo[g] = vec4(0.0);
    color = vec4(0.0);
    show = vec2(0.0);
    for (int c = 0; c < 8; ++c) {
        vec3 s = vec3(c & 1, (c >> 1) & 1, (c >> 2) & 1);
        vec3 t = mix(1.0 - w, w, s);
        float wt = t.x * t.y * t.z;
        vec3 sg = 2.0 * s - 1.0;  // d t / d w along each axis
        for (int g = 0; g < HALO_GROUPS; ++g) {
            vec4 h = texelFetch(uLabelTable, ivec2(l[c], LABEL_ROW_HALO + g), 0);
            hGrad[g][0] += (sg.x * t.y * t.z) * h;
            hGrad[g][1] += (t.x * sg.y * t.z) * h;
            hGrad[g][2] += (t.x * t.y * sg.z) * h;
            halo[g] += wt * h;
        }
        color += wt * texelFetch(uLabelTable, ivec2(l[c], LABEL_ROW_COLOR), 0);
        show += wt * texelFetch(uLabelTable, ivec2(l[c], LABEL_ROW_SHOW), 0).rg;
    }
}
// The transfer function's colour with the labels applied: recoloured, hidden, faded or made solid
// (show: the opacity factor and the least opacity).
vec4 labelled(vec4 tf, vec4 color, vec2 show) {
#ifdef LABEL_DISPLAY
    return vec4(tf.rgb * (1.0 - color.a) + color.rgb, max(tf.a * show.x, show.y));
#else
    return tf;
#endif
}
// tf with the labels at p applied; solidShow and lGrad as in classifiedAt.
vec4 withLabels(vec3 p, vec4 tf, out float solidShow, out mat3x4 lGrad[HALO_GROUPS]) {
    vec4 lHalo[HALO_GROUPS], lColor;
    vec2 lShow;
    labelsAt(p, lHalo, lColor, lShow, lGrad);
    solidShow = lShow.y;
    return labelled(tf, lColor, lShow);
}
#else
vec4 withLabels(vec3 p, vec4 tf, out float solidShow, out mat3x4 lGrad[HALO_GROUPS]) {
    solidShow = 0.0;
    return tf;
}
#endif

#ifdef LABEL_SOLID
layout(binding = UNIT_SOLID_FIELD) uniform sampler3D uSolidField;  // solidLabelField, trilinear
#ifdef VOLUME_BRICKS
layout(binding = UNIT_SOLID_BRICKS) uniform sampler3D uSolidBricks[VOLUME_BRICKS - 1];  // bricks.glsl
float solidRead(vec3 p) {
    int b;
    vec3 q = inBrick(p, uVolumeDims[BRICK_AXIS], 0.0, b);
    float r;
    BRICK_TEXTURE(r, uSolidField, uSolidBricks, q, b, r);
    return r;
}
#else
float solidRead(vec3 p) { return texture(uSolidField, p).r; }
#endif
// Central differences of the solid labels' blurred field, index-axis units (as gradientAt).
vec3 solidGradientAt(vec3 p) {
    return vec3(solidRead(p + vec3(uTexStep.x, 0.0, 0.0)) - solidRead(p - vec3(uTexStep.x, 0.0, 0.0)),
                solidRead(p + vec3(0.0, uTexStep.y, 0.0)) - solidRead(p - vec3(0.0, uTexStep.y, 0.0)),
                solidRead(p + vec3(0.0, 0.0, uTexStep.z)) - solidRead(p - vec3(0.0, 0.0, uTexStep.z))) * uGradAxis;
}
// Within a solid label (solidShow > 0) its blurred field's normal shades it (the tissue inside is
// noise, the label map a staircase).
void solidNormal(vec3 p, float solidShow, inout vec3 n, inout bool hasNormal) {
    if (solidShow > 0.0) {
        vec3 gs = uAxes * solidGradientAt(p);
        if (length(gs) > GRADIENT_EPSILON) {
            n = -normalize(gs);
            hasNormal = true;
        }
    }
}
#else
void solidNormal(vec3 p, float solidShow, inout vec3 n, inout bool hasNormal) {}
#endif
