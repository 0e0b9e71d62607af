// Classification (slab.frag, Section 3.1): the transfer function at a sample's value, with the
// colour volume's colours and the labels applied.

// The transfer function's colour and opacity at p of value f (the volume's own colours where it
// has them; the opacity stays the transfer function's), labels applied. solidShow: a solid
// label's least opacity there (0 elsewhere); lGrad: the gradients of the labels' h_l (written
// only with LABELS, read only with LABEL_MASK).
vec4 classifiedAt(vec3 p, float f, out float solidShow, out mat3x4 lGrad[HALO_GROUPS]) {
    vec4 tf = texture(uTF, (f * float(TF_SIZE - 1) + 0.5) / float(TF_SIZE));
    volumeColor(p, tf);
    return withLabels(p, tf, solidShow, lGrad);
}

// The transfer function's opacity at p of value f, labels applied: what h_v reads at a point that
// seeds without being composited (the last chunk's sample, seed sub-samples). lGrad as in
// classifiedAt.
float seedOpacityAt(vec3 p, float f, out mat3x4 lGrad[HALO_GROUPS]) {
    float tfa = texture(uTF, (f * float(TF_SIZE - 1) + 0.5) / float(TF_SIZE)).a;
    float solidShow;
    return withLabels(p, vec4(0.0, 0.0, 0.0, tfa), solidShow, lGrad).a;
}
