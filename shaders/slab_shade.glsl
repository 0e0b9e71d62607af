// Shading (slab.frag; SHADING): Blinn-Phong with the headlight, the normal that of the volume's
// gradient (a solid label's own inside it: slab_labels.glsl), then the occlusive halos' tint.
uniform vec4 uLight;       // ambient, diffuse, specular, shininess

// A sample's colour: tf (classified, labels applied) shaded with the normal of the world
// gradient g (a solid label's own where solidShow > 0), tinted by the occlusive halos
// (rgb * occKeep + occAdd).
vec3 shadedColor(vec3 p, vec4 tf, vec3 g, float solidShow, vec3 dWorld, float occKeep, vec3 occAdd) {
    float gm = length(g);
    bool hasNormal = gm > GRADIENT_EPSILON;
    vec3 n = hasNormal ? -g / gm : vec3(0.0);
    solidNormal(p, solidShow, n, hasNormal);
    vec3 rgb = tf.rgb;
#ifdef SHADING
    if (hasNormal) {
        float ndl = abs(dot(n, dWorld));  // = |n.(-v)| exactly; written as the seed's n.v, computed once
        rgb = clamp(rgb * (uLight.x + uLight.y * ndl) + vec3(uLight.z * guardedPow(ndl, uLight.w)), 0.0, 1.0);
    }
#endif
    return tinted(rgb, occKeep, occAdd);
}
