// cloud_jitter: which pixels the cloud march takes this frame and where in its steps it samples
// (the estimator, not the model: docs/clouds.md is unchanged). Included by cloud_march.glsl.
//
// Reprojection (CLOUD_REPROJECTION_BLOCK b > 1): the march target is ceil(W / b) x ceil(H / b);
// its texel (i, j) marches the full-resolution cloud pixel (b i + o_x, b j + o_y), where
// o = sampling.block.xy is this frame's pixel of every b x b block (a Bayer order on the CPU:
// engine/src/clouds/cloud_reprojection.cpp). b = 1, o = 0 is the full-resolution march.
//
// Jitter: step n of the ray samples at t_n + u dt_n, with, for the pixel's k-th own sample,
//   u_0 = 1/2 (the midpoint),  u_k = fract(B(x, y) + 1/2 + k phi) for k >= 1,  phi = (sqrt 5 - 1) / 2,
// B the pixel's value in a 64^2 void-and-cluster blue-noise tile (spatially blue: neighbours
// get well-separated offsets). Over k >= 1 this is the golden-ratio sequence, the 1D sequence
// of lowest discrepancy, so each pixel's running mean covers [0, 1) evenly and converges to the
// step integral instead of the midpoint rule's slicing. k = 0 is the midpoint for every pixel:
// the full-resolution march (reprojection off) is frame 0 of this sequence, and the first N
// reprojected frames take exactly its samples (after N frames the layer is that march); a
// single full-resolution frame keeps the midpoint rule's smooth error, not jitter noise.
// sampling.jitter: x = fract(1/2 + k phi) (made in double on the CPU), y = 1 for k >= 1 with
// jitter on, 0 for midpoints.
#ifndef CLOUD_REPROJECTION_BLOCK
#define CLOUD_REPROJECTION_BLOCK 1
#endif
layout(binding = UNIT_CLOUD_BLUE_NOISE) uniform sampler2D cloud_blue_noise;

// Where in each step this invocation's march samples, u in [0, 1) (set by marchCloudPixel).
float cloud_step_fraction = 0.5;

// Centre of the full-resolution cloud pixel that the march target's texel centred at `frag`
// stands for this frame.
vec2 cloudMarchedPixel(vec2 frag) {
  return floor(frag) * float(CLOUD_REPROJECTION_BLOCK) + vec2(sampling.block.xy) + 0.5;
}

// u of the full-resolution cloud pixel centred at `pixel`.
float cloudStepFraction(vec2 pixel) {
  const ivec2 tile = textureSize(cloud_blue_noise, 0);
  const float b = texelFetch(cloud_blue_noise, ivec2(pixel) % tile, 0).r;
  return sampling.jitter.y > 0.0 ? fract(b + sampling.jitter.x) : 0.5;
}
