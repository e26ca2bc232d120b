#version 450 core
#extension GL_GOOGLE_include_directive : enable
// terrain: a grid of cells x cells quads (6 vertices each, no vertex buffer) over a square of
// side `extent` centred below the camera, displaced by terrainHeight and lowered by the planet's
// curvature, z -= (x^2 + y^2) / (2 R), so it sits on the same sphere as the sky pass's ground.
#include "../common/constants.glsl"
#include "../common/view.glsl"
#include "../atmosphere/atmosphere_params.glsl"
#include "terrain_height.glsl"

// Locations 4-6 (3: terrain.frag's albedo; 0, 10, 11: cloud_march.glsl's, included by
// terrain.frag for the cloud shadows).
layout(location = 4) uniform int cells;
layout(location = 5) uniform float extent;
layout(location = 6) uniform float height_scale;
layout(location = 0) out vec3 world_position;
layout(location = 1) out vec3 world_normal;

void main() {
  const int quad = gl_VertexID / 6, corner = gl_VertexID % 6;
  const ivec2 offsets[6] = ivec2[6](ivec2(0, 0), ivec2(1, 0), ivec2(1, 1), ivec2(0, 0), ivec2(1, 1), ivec2(0, 1));
  const ivec2 cell = ivec2(quad % cells, quad / cells) + offsets[corner];
  const vec2 xy = (vec2(cell) / float(cells) - 0.5) * extent;
  const float h = terrainHeight(xy, height_scale);
  const float e = extent / float(cells);
  const vec3 dx = vec3(2.0 * e, 0.0, terrainHeight(xy + vec2(e, 0.0), height_scale) - terrainHeight(xy - vec2(e, 0.0), height_scale));
  const vec3 dy = vec3(0.0, 2.0 * e, terrainHeight(xy + vec2(0.0, e), height_scale) - terrainHeight(xy - vec2(0.0, e), height_scale));
  world_normal = normalize(cross(dx, dy));
  world_position = vec3(xy, h - dot(xy, xy) / (2.0 * atmosphere.bottom_radius));
  gl_Position = view.view_projection * vec4(world_position, 1.0);
}
