// cloud_march: the clouds along one view ray (docs/clouds.md sections 5 and 6), shared by
// cloud_march.frag and cloud_march.comp so both give the same image. Returns the in-scattered
// radiance L_c of the clouds alone (W m^-2 sr^-1 nm^-1, the sky's units, before the atmosphere
// between camera and clouds), their grey transmittance T_c, and the transmittance-weighted
// cloud distance t_c = int t dT / int dT (where aerial perspective is applied).
//
// Stepping: fine steps grow geometrically with the distance t from the camera,
//   dt(t) = c (t + b),  b = layer thickness,  c = ln((t_end + b) / (t_start + b)) / quality.steps,
// so quality.steps fine steps cover the shell from its first entry t_start to its last exit
// t_end (a gap below the layer is skipped, not stepped), each step a similar fraction of its
// distance (a pixel's footprint grows the same way), floored near the camera by b: a camera
// inside the layer resolves the cloud it is in, and a ray grazing the layer for hundreds of km
// still reaches its end. In empty space the march probes coarse steps (2 dt) with the base shape only
// (erosion only lowers rho: a zero there is a zero of rho); a probe that finds cloud steps back
// to the start of its coarse step and marches fine from there; 4 empty fine steps in a row
// return to coarse. Each probe and fine step costs one density sample; the loop runs at most
// quality.steps + CLOUD_STEP_BACKS iterations.
//
// Per fine step of length d with sigma_t, sigma_s = albedo sigma_t and source S (radiance per
// unit sigma_s), the energy-conserving integral (Hillaire 2016)
//   L += T S sigma_s (1 - exp(-sigma_t d)) / sigma_t,   T *= exp(-sigma_t d),
// with (1 - e^-x) / sigma_t = d (1 - x/2 + x^2/6) for x = sigma_t d < 1e-3 (no 0/0). S is
// evaluated at the density sample (moving it to the step's u-quantile of in-scattering,
// -ln(1 - u (1 - e^-x)) / sigma_t, measured 11.6% against 11.9% at 64 x 6 but made the reprojected
// history lose to the upsampled fresh samples after a 5 deg turn: CloudReprojectionTest).
//
// Sun light: a light march of quality.light_steps, or (CLOUD_SHADOW_MAP 1) the optical depth
// from cloud_shadow_map inside its square, the light march outside it.
//
// Needs constants, bindings, ray_sphere, view, atmosphere_params, lut_mapping,
// transmittance_lookup, cloud_params, cloud_density, cloud_phase and cloud_shell.
#ifndef CLOUD_OPAQUE
#define CLOUD_OPAQUE 0  // 1: opaque geometry (scene depth) ends the ray
#endif
const int CLOUD_STEP_BACKS = 8;
const float CLOUD_COARSE_FACTOR = 2.0;
const int CLOUD_EMPTY_TO_COARSE = 4;
const float CLOUD_MIN_TRANSMITTANCE = 1e-4;  // below it the rest of the ray adds < 1e-4 of L_c's scale

#ifndef CLOUD_SHADOW_MAP
#define CLOUD_SHADOW_MAP 0  // 1: sun optical depth from cloud_shadow_map (light march outside it)
#endif
layout(binding = UNIT_IRRADIANCE) uniform sampler2D cloud_irradiance_lut;
#include "../contract/passes/cloud_sampling.glsl"
#include "cloud_jitter.glsl"
#if CLOUD_OPAQUE
layout(binding = UNIT_DEPTH) uniform sampler2D cloud_scene_depth;
#endif

struct CloudSample {
  vec3 radiance;       // L_c
  float transmittance; // T_c
  float distance;      // t_c, m from the camera (0 where T_c = 1)
};

// Altitude of o + t d for a camera at altitude h0 on the +Z axis above the planet centre:
// r^2 - R^2 = h0 (2 R + h0) + t (2 r0 mu + t), h = (r^2 - R^2) / (r + R): no cancellation of
// planet-scale squares.
float cloudAltitudeAt(float R, float h0, float mu, float t) {
  const float A = h0 * (2.0 * R + h0) + t * (2.0 * (R + h0) * mu + t);
  return A / (sqrt(max(R * R + A, 0.0)) + R);
}

// (1 - exp(-sigma_t d)) / sigma_t with its series for small sigma_t d.
float cloudStepIntegral(float sigma_t, float d) {
  const float x = sigma_t * d;
  return x < 1e-3 ? d * (1.0 - 0.5 * x + x * x / 6.0) : (1.0 - exp(-x)) / sigma_t;
}

// Light march steps grow geometrically beyond this length (m): t_j = b ((1 + L / b)^(j / n) - 1),
// dt = (ln(1 + L / b) / n) (t + b) (the view march's form). Measured on the high-sun 160x90 scene
// at 64 x 6 steps (relative RMSE of L_c, jittered light samples): b = 100 m 16.7%, 300 m 13.1%,
// 600 m 12.4%, 1000 m 13.5%, 2000 m 18.1%; quadratic t_j = L (j / n)^2 14.1% (midpoints: 22.2%;
// these with the source at the step's in-scattering quantile, see above). Short first steps
// lose: they leave the far steps hundreds of metres long, and the sun rays' error is the shadow of
// the clouds further along (it is also the detail noise's tile, detail_scale_m = 600 by default).
const float CLOUD_LIGHT_STEP_SCALE = 600.0;

// Where inside its light step each light sample lies, in [0, 1): set per view step by marchClouds.
float cloud_light_fraction = 0.5;

// Optical depth towards the sun from the point at altitude h (radial unit n) through the rest of
// the shell, by quality.light_steps geometrically growing steps (CLOUD_LIGHT_STEP_SCALE), one
// density sample each: the first (the shortest, next to the sample, where the density is smooth
// on its scale) at its midpoint, the others at the fraction cloud_light_fraction of their step:
// tau_hat = sum sigma_t(t_j') dt_j is then a stratified estimate of the far optical depth, which
// marchClouds decorrelates from one view step to the next (a fixed midpoint gives every view
// sample of a pixel the same error on the far steps). Measured at 64 x 6: the first step
// jittered too 12.4%, at its midpoint 11.6%; at 32 x 6 27.0% against 18.6% (the same variant).
float cloudLightOpticalDepth(vec3 p, vec3 n, float h, vec3 s, float mu_s) {
  const int steps = clouds.steps.y;
  if (steps <= 0) return 0.0;
  const float R = atmosphere.bottom_radius;
  const float r = R + h;
  float a0, a1, b0, b1;
  if (!cloudSphereRoots(r, mu_s, h - clouds.layer.y, R + clouds.layer.y, a0, a1)) return 0.0;
  float length_m = max(a1, 0.0);
  if (cloudSphereRoots(r, mu_s, h - clouds.layer.x, R + clouds.layer.x, b0, b1) && b0 > 0.0) {
    length_m = min(length_m, b0);
  }
  const float b = CLOUD_LIGHT_STEP_SCALE;
  // t_j + b = b q^j with q = (1 + L / b)^(1 / n): one exp per light march, a product per step.
  const float q = exp(log(1.0 + length_m / b) / float(steps));
  float tau = 0.0, t_prev = 0.0, scale = b;
  for (int j = 1; j <= 64; ++j) {
    if (j > steps) break;
    scale *= q;
    const float t = j == steps ? length_m : scale - b;  // t_n = L exactly
    const float tm = mix(t_prev, t, j == 1 ? 0.5 : cloud_light_fraction);
    // Altitude along the sun ray from the sample, by the same stable form.
    const float hj = cloudAltitudeAt(R, h, mu_s, tm);
    tau += clouds.layer.z * cloudDensity(p + tm * s, hj, true) * (t - t_prev);
    t_prev = t;
  }
  return tau;
}

#if CLOUD_SHADOW_MAP
layout(binding = UNIT_CLOUD_SHADOW_DEPTH) uniform sampler3D cloud_shadow_depth;
layout(binding = UNIT_CLOUD_SHADOW_RANGE) uniform sampler2D cloud_shadow_range;

// Optical depth towards the sun from the shadow map (cloud_shadow_map.comp): the sample's
// position (x, y) in the map's plane picks the texel's line, its distance lambda along -s the
// slice: w = (lambda - lambda_in) / (lambda_out - lambda_in). False outside the map.
bool cloudShadowOpticalDepth(vec3 p, vec3 s, out float tau) {
  tau = 0.0;
  const vec3 q = p - clouds.shadow_origin.xyz;
  const float W = clouds.shadow_u.w;
  const vec2 xy = vec2(dot(q, clouds.shadow_u.xyz), dot(q, clouds.shadow_v.xyz));
  if (any(greaterThan(abs(xy), vec2(W)))) return false;
  const vec2 uv = 0.5 + 0.5 * xy / W;  // texel centres at (i + 0.5) / N
  const vec2 range = textureLod(cloud_shadow_range, uv, 0.0).rg;
  const float span = range.y - range.x;
  const float w = span > 0.0 ? clamp((-dot(q, s) - range.x) / span, 0.0, 1.0) : 0.0;
  const float K = float(textureSize(cloud_shadow_depth, 0).z);
  tau = textureLod(cloud_shadow_depth, vec3(uv, texelCoordFromUnit(w, K)), 0.0).r;
  return true;
}
#endif

// Radiance scattered towards the viewer per unit sigma_s at a cloud sample: the sun through
// the atmosphere (transmittance LUT at the sample's altitude, 0 where the planet hides it) and
// the clouds towards it (Wrenninge et al. 2013 octaves: extinction a^i, contribution b^i,
// eccentricity c^i; octave 0 alone is single scattering), plus the ambient sky.
vec3 cloudSource(vec3 p, float h, vec3 d, vec3 s) {
  const float R = atmosphere.bottom_radius;
  const vec3 n = normalize(vec3(p.xy, R + p.z));
  const float mu_s = dot(n, s);
  vec3 source = vec3(0.0);
  const vec3 T_atm = lookupSunTransmittance(R + h, mu_s);
  if (max(T_atm.r, max(T_atm.g, T_atm.b)) > 0.0) {
#if CLOUD_SHADOW_MAP
    float tau;
    if (!cloudShadowOpticalDepth(p, s, tau)) tau = cloudLightOpticalDepth(p, n, h, s, mu_s);
#else
    const float tau = cloudLightOpticalDepth(p, n, h, s, mu_s);
#endif
    const float nu = dot(d, s);
    float a = 1.0, b = 1.0, c = 1.0, sum = 0.0;
    for (int i = 0; i < 8; ++i) {
      if (i >= clouds.steps.z) break;
      sum += b * cloudPhase(nu, c) * exp(-a * tau);
      a *= clouds.multiple.x;
      b *= clouds.multiple.y;
      c *= clouds.multiple.z;
    }
    // Powder (Schneider 2015, "beer-powder"): 2 e^-tau (1 - e^-2 tau) / e^-tau, dark edges facing
    // the sun. Optional, off in the checked single-scattering mode.
    if (clouds.flags.y != 0) sum *= 2.0 * (1.0 - exp(-2.0 * tau));
    source += atmosphere.solar_irradiance.rgb * T_atm * sum;
  }
  if (clouds.flags.x != 0) {
    // L_amb = E_up(h_mid, mu_s) / pi from the upper hemisphere; an isotropic scatterer sees half
    // the sphere of it: int_upper L_amb / (4 pi) dw = L_amb / 2. Cloud occlusion is left out.
    const float h_mid = 0.5 * (clouds.layer.x + clouds.layer.y);
    const vec2 uv = irradianceUvFromHMuS(R, atmosphere.top_radius, h_mid, mu_s,
                                         vec2(textureSize(cloud_irradiance_lut, 0)));
    source += 0.5 * exp(textureLod(cloud_irradiance_lut, uv, 0.0).rgb) / PI;  // the LUT holds ln E
  }
  return source;
}

// The clouds along direction d from the camera (altitude view.camera_altitude on +Z), up to
// t_max (opaque geometry; 1e30 if none).
CloudSample marchClouds(vec3 d, vec3 s, float t_max) {
  CloudSample result;
  result.radiance = vec3(0.0);
  result.transmittance = 1.0;
  result.distance = 0.0;
  const float R = atmosphere.bottom_radius;
  const float h0 = view.camera_altitude;
  const float mu = d.z;
  const CloudSegments shell = cloudShellSegments(R, h0, mu, clouds.layer.x, clouds.layer.y, t_max);
  if (shell.count == 0) return result;  // no cloud work for rays that never cross the shell
  const int steps = clouds.steps.x;
  const float b = clouds.layer.y - clouds.layer.x;
  const float t_end = shell.seg[shell.count - 1].y;
  const float c = log((t_end + b) / (shell.seg[0].x + b)) / float(steps);
  const vec3 o = vec3(0.0, 0.0, h0);
  int segment = 0;
  float t = shell.seg[0].x;
  bool fine_mode = false;
  int empty_run = 0;
  float T = 1.0, weight = 0.0, weighted_t = 0.0;
  vec3 L = vec3(0.0);
  for (int i = 0; i < steps + CLOUD_STEP_BACKS; ++i) {
    if (t >= shell.seg[segment].y) {  // the next segment, if any
      segment += 1;
      if (segment >= shell.count) break;
      t = shell.seg[segment].x;
    }
    const float seg_end = shell.seg[segment].y;
    const float fine = c * (t + b);
    if (!fine_mode) {
      const float dt = min(CLOUD_COARSE_FACTOR * fine, seg_end - t);
      const float tm = t + cloud_step_fraction * dt;  // jittered (cloud_jitter.glsl)
      if (cloudDensity(o + tm * d, cloudAltitudeAt(R, h0, mu, tm), false) <= 0.0) {
        t += dt;
        continue;
      }
      fine_mode = true;  // stay at t: step back to the start of the probed coarse step
      empty_run = 0;
      continue;
    }
    const float dt = min(fine, seg_end - t);
    const float tm = t + cloud_step_fraction * dt;  // jittered (cloud_jitter.glsl)
    const vec3 p = o + tm * d;
    const float h = cloudAltitudeAt(R, h0, mu, tm);
    const float rho = cloudDensity(p, h, true);
    if (rho > 0.0) {
      empty_run = 0;
      const float sigma_t = clouds.layer.z * rho;
      const float sigma_s = clouds.layer.w * sigma_t;
      // Light samples of view step i at fract(u + i phi) of their steps (phi = (sqrt 5 - 1) / 2): the
      // golden-ratio sequence over a pixel's view samples, so their sun optical depths err
      // independently and average out along the ray instead of repeating the midpoint's error.
      cloud_light_fraction = fract(cloud_step_fraction + 0.6180339887 * float(i));
      const vec3 S = cloudSource(p, h, d, s);
      L += T * S * sigma_s * cloudStepIntegral(sigma_t, dt);
      const float T_next = T * exp(-sigma_t * dt);
      weight += T - T_next;
      weighted_t += (T - T_next) * tm;
      T = T_next;
      // Opaque from here on: the rest of the cloud hides the background, whose brightest part,
      // the sun disc (~3e4 times the sky), would otherwise shine through a T_c of 1e-4.
      if (T < CLOUD_MIN_TRANSMITTANCE) {
        T = 0.0;
        break;
      }
    } else if (++empty_run >= CLOUD_EMPTY_TO_COARSE) {
      fine_mode = false;
    }
    t += dt;
  }
  result.radiance = L;
  result.transmittance = clamp(T, 0.0, 1.0);
  result.distance = weight > 0.0 ? weighted_t / weight : 0.0;
  return result;
}

// The cloud target's pixel whose centre is `frag` (in cloud-target pixels): its view direction
// is that of the same point of the full image (resolution_scale < 1 makes the target smaller).
// Under reprojection the texel stands for one pixel of its block (cloud_jitter.glsl).
CloudSample marchCloudPixel(vec2 frag) {
  const vec2 pixel = cloudMarchedPixel(frag);
  cloud_step_fraction = cloudStepFraction(pixel);
  const vec2 full = pixel / vec2(sampling.block.zw) * view.viewport;
  const vec3 d = viewDirection(full);
  float t_max = 1e30;
#if CLOUD_OPAQUE
  // The depth texture covers the viewport's target: its texel at the viewport's origin plus full.
  const ivec2 depth_size = textureSize(cloud_scene_depth, 0);
  const ivec2 texel = clamp(ivec2(full + view.viewport_origin), ivec2(0), depth_size - 1);
  const float depth = texelFetch(cloud_scene_depth, texel, 0).r;
  if (depthHasGeometry(depth)) t_max = distanceFromDepth(full, depth);
#endif
  return marchClouds(d, view.sun_direction.xyz, t_max);
}
