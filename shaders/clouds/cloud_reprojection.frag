#version 450 core
#extension GL_GOOGLE_include_directive : enable
// cloud_reprojection: the full-resolution clouds of this frame from the march's fresh samples
// (one pixel o of every b x b block: cloud_jitter.glsl) and the previous frame's resolved
// history (engine/src/clouds/cloud_reprojection.h). Per full-resolution cloud pixel p:
//
// 1. Reproject: the world point x = c + t_r d(p) on p's ray at the distance t_r of the fresh
//    clouds around p (their transmittance-weighted mean distance, sum (1 - T_i) t_i / sum (1 - T_i);
//    CLEAR_DISTANCE where they are clear) sat last frame at x + (q0 - q0_prev), 0): the field
//    moves by its origin q0 = offset_m + wind_mps time_s (docs/clouds.md section 1: q = p.xy + q0).
//    Projected through the previous camera it gives the history's position; off its image or
//    behind it, no history. A frame where nothing moved (params.motion.z = 1) reads p itself.
// 2. Reject and clamp (only where something moved): the 3x3 fresh samples around p's block
//    bound what p can be now; the history's (L_c, T_c) is clamped to their min/max box, and a
//    cloudy history whose distance lies outside [t_min / 1.5, 1.5 t_max] of the cloudy fresh
//    samples (a disocclusion: it was another cloud) is dropped.
// 3. Blend: with n history samples (capped at params.motion.w), a pixel marched this frame becomes the
//    running mean (n h + f) / (n + 1) with n + 1 samples, so on a static camera every pixel is
//    the mean of its own fresh samples; a pixel not marched keeps its history, or, with none,
//    the samples around it (n = 0): on a still camera its 3x3 neighbours that hold samples, else
//    this frame's fresh samples bilinearly upsampled. The distance is averaged weighted by
//    (1 - T_c), as t_c itself is (cloud_march.glsl).
// Out 0: (L_c, T_c); out 1: (t_c, n).
#include "../common/constants.glsl"
#include "../common/view.glsl"

layout(binding = UNIT_CLOUD_FRESH_LAYER) uniform sampler2D fresh_layer;        // march target (L_c, T_c)
layout(binding = UNIT_CLOUD_FRESH_DISTANCE) uniform sampler2D fresh_distance;  // march target t_c
layout(binding = UNIT_CLOUD_HISTORY_LAYER) uniform sampler2D history_layer;    // last frame (L_c, T_c)
layout(binding = UNIT_CLOUD_HISTORY_AUX) uniform sampler2D history_aux;        // last frame (t_c, n)

#include "../contract/passes/cloud_reprojection.glsl"

layout(location = 0) out vec4 out_layer;
layout(location = 1) out vec2 out_aux;

const float CLEAR_DISTANCE = 30e3;        // m: reprojection depth of clear pixels (no parallax of their own)
const float CLOUDY = 0.999;               // T_c below it: the sample has cloud
const float DISTANCE_TOLERANCE = 1.5;     // history distance within [t_min / 1.5, 1.5 t_max]

// Pixel coordinates (gl_FragCoord convention, viewport pixels) of the point x (this frame's
// local frame) in the previous image; false behind the previous camera. The inverse of
// viewDirection (common/view.glsl) for the previous view.
bool previousImagePixel(vec3 x, out vec2 frag) {
  const vec2 size = view.viewport;
#if SKY_EQUIRECT
  const vec3 d = normalize(x - params.previous_camera.xyz);
  const float phi = atan(d.y, d.x) - params.previous_camera.w;
  const float theta = acos(clamp(d.z, -1.0, 1.0));
  frag = vec2(fract(phi / (2.0 * PI)) * size.x, size.y - theta / PI * size.y);
  return true;
#else
  const vec4 clip = params.previous_local_to_clip * vec4(x, 1.0);
  if (clip.w <= 1e-6) return false;
  frag = (0.5 * clip.xy / clip.w + 0.5) * size;
  return true;
#endif
}

// Step 3 for a pixel with history (h, (t_h, n)): the running mean where it was marched (its
// fresh sample at `cell`), the history elsewhere.
void blend(bool marched, ivec2 cell, vec4 h, vec2 h_aux) {
  const float n = min(h_aux.y, params.motion.w);
  if (!marched) {
    out_layer = h;
    out_aux = vec2(h_aux.x, n);
    return;
  }
  const vec4 f = texelFetch(fresh_layer, cell, 0);
  const float t_f = texelFetch(fresh_distance, cell, 0).r;
  out_layer = (n * h + f) / (n + 1.0);
  const float w_h = n * (1.0 - h.a), w_f = 1.0 - f.a;
  out_aux = vec2(w_h + w_f > 0.0 ? (w_h * h_aux.x + w_f * t_f) / (w_h + w_f) : 0.0, n + 1.0);
}

void main() {
  const ivec2 p = ivec2(gl_FragCoord.xy);
  const ivec2 full_size = textureSize(history_layer, 0);
  const ivec2 low_size = textureSize(fresh_layer, 0);
  const int b = params.block.z;
  const ivec2 cell = p / b;
  const bool marched = all(equal(p - cell * b, params.block.xy));
  const bool still = params.block.w != 0 && params.motion.z > 0.5;

  // Still camera, pixel with samples: its own history, no neighbourhood (the common case).
  if (still) {
    const vec2 a = texelFetch(history_aux, p, 0).rg;
    if (a.y > 0.0) {
      blend(marched, cell, texelFetch(history_layer, p, 0), a);
      return;
    }
  }

  // The fresh samples around p: their box, and their transmittance-weighted distance.
  vec4 lo = vec4(1e30), hi = vec4(-1e30);
  float t_lo = 1e30, t_hi = 0.0, w_sum = 0.0, wt_sum = 0.0;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const ivec2 q = clamp(cell + ivec2(dx, dy), ivec2(0), low_size - 1);
      const vec4 s = texelFetch(fresh_layer, q, 0);
      const float t = texelFetch(fresh_distance, q, 0).r;
      lo = min(lo, s);
      hi = max(hi, s);
      if (s.a < CLOUDY) {
        t_lo = min(t_lo, t);
        t_hi = max(t_hi, t);
      }
      w_sum += 1.0 - s.a;
      wt_sum += (1.0 - s.a) * t;
    }
  }
  const float t_near = w_sum > 0.0 ? wt_sum / w_sum : 0.0;

  vec4 h = vec4(0.0);
  vec2 h_aux = vec2(0.0);
  bool valid = params.block.w != 0 && !still;  // a still pixel here has no samples yet
  if (valid) {
    const vec2 image = (vec2(p) + 0.5) / vec2(full_size) * view.viewport;
    const vec3 d = viewDirection(image);
    const float t_r = w_sum > 0.0 ? t_near : CLEAR_DISTANCE;
    // The same cloud material a frame ago: its field coordinate q = p + q0 is fixed, so it sat at
    // p + (q0 - q0_prev) (motion.xy, in this frame's local axes).
    const vec3 x_prev = vec3(0.0, 0.0, view.camera_altitude) + t_r * d + vec3(params.motion.xy, 0.0);
    vec2 prev_image;
    valid = previousImagePixel(x_prev, prev_image);
    const vec2 prev_pixel = prev_image / view.viewport * vec2(full_size);
    valid = valid && all(greaterThanEqual(prev_pixel, vec2(0.0))) && all(lessThan(prev_pixel, vec2(full_size)));
    if (valid) {
      const vec2 uv = prev_pixel / vec2(full_size);
      h = textureLod(history_layer, uv, 0.0);
      h_aux = textureLod(history_aux, uv, 0.0).rg;
      if (h.a < CLOUDY && t_hi > 0.0 &&
          (h_aux.x < t_lo / DISTANCE_TOLERANCE || h_aux.x > t_hi * DISTANCE_TOLERANCE)) {
        valid = false;
      }
      h = clamp(h, lo, hi);
    }
  }
  if (valid && h_aux.y > 0.0) {
    blend(marched, cell, h, h_aux);
    return;
  }
  if (marched) {  // its first sample
    out_layer = texelFetch(fresh_layer, cell, 0);
    out_aux = vec2(texelFetch(fresh_distance, cell, 0).r, 1.0);
    return;
  }
  // No sample of its own yet. On a still camera the 3x3 pixels around p that hold samples (in
  // the history, or fresh this frame) fill it, weighted (2 - |dx|)(2 - |dy|): they grow denser
  // with every frame of the Bayer cycle, so the fill improves until p gets its own sample.
  if (still) {
    vec4 sum = vec4(0.0);
    float w_total = 0.0, wt = 0.0, w_cloud = 0.0;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const ivec2 q = p + ivec2(dx, dy);
        if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, full_size))) continue;
        const float w = float((2 - abs(dx)) * (2 - abs(dy)));
        const ivec2 q_cell = q / b;
        vec4 v;
        float t;
        if (all(equal(q - q_cell * b, params.block.xy))) {
          v = texelFetch(fresh_layer, q_cell, 0);
          t = texelFetch(fresh_distance, q_cell, 0).r;
        } else {
          const vec2 a = texelFetch(history_aux, q, 0).rg;
          if (a.y <= 0.0) continue;
          v = texelFetch(history_layer, q, 0);
          t = a.x;
        }
        sum += w * v;
        w_total += w;
        wt += w * (1.0 - v.a) * t;
        w_cloud += w * (1.0 - v.a);
      }
    }
    if (w_total > 0.0) {
      out_layer = sum / w_total;
      out_aux = vec2(w_cloud > 0.0 ? wt / w_cloud : 0.0, 0.0);
      return;
    }
  }
  // Otherwise the fresh samples, whose centres lie at b cell + o + 0.5, bilinearly.
  const vec2 uv = ((vec2(p) - vec2(params.block.xy)) / float(b) + 0.5) / vec2(low_size);
  out_layer = textureLod(fresh_layer, uv, 0.0);
  out_aux = vec2(t_near, 0.0);
}
