#version 450 core
#extension GL_GOOGLE_include_directive : enable
// tonemap: physical radiance -> display. The channels hold spectral radiance at (680, 550, 440)
// nm; spectral_to_srgb (3x3 matrices fitted on the CPU, one per sun angle, to full-spectrum CIE
// 1931 colour of reference sky spectra, set each frame for its sun zenith at the camera:
// engine/src/post/spectral_to_srgb.h) turns them into linear sRGB scaled so that Y is luminance
// in cd m^-2. Exposure, then the ACES fit (Narkowicz 2015),
// then the sRGB transfer function. Only here does the image leave physical units.
#include "../common/constants.glsl"
#include "../contract/bindings.glsl"
#include "../common/view.glsl"
layout(binding = UNIT_RADIANCE) uniform sampler2D radiance;

#include "../contract/post_block.glsl"

layout(location = 0) out vec4 out_color;

vec3 acesFit(vec3 x) {
  return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

vec3 srgbEncode(vec3 c) {
  return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, greaterThan(c, vec3(0.0031308)));
}

void main() {
  // The tone-mapped target starts at the viewport's origin of the colour it reads.
  const vec3 L = texelFetch(radiance, ivec2(gl_FragCoord.xy + view.viewport_origin), 0).rgb;
  const vec3 rgb = max(post.spectral_to_srgb * L, vec3(0.0)) * post.exposure;
  out_color = vec4(srgbEncode(acesFit(rgb)), 1.0);
}
