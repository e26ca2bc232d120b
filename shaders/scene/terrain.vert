#version 450 core
#extension GL_GOOGLE_include_directive : enable
// terrain: a grid of cells x cells quads (6 vertices each, no vertex buffer) over a square of
// side `extent` around the camera's ground point, on cell corners fixed in the world (its centre
// snapped to whole cells, so the grid does not swim as the camera flies), displaced by
// terrainHeight of the world position and lowered by the planet's curvature,
// z -= (x^2 + y^2) / (2 R), so it sits on the same sphere as the sky pass's ground.
#include "../common/constants.glsl"
#include "../common/view.glsl"
#include "../contract/atmosphere_block.glsl"
#include "terrain_height.glsl"

#include "../contract/passes/terrain.glsl"
layout(location = 0) out vec3 world_position;
layout(location = 1) out vec3 world_normal;

void main() {
  const int quad = gl_VertexID / 6, corner = gl_VertexID % 6;
  const ivec2 offsets[6] = ivec2[6](ivec2(0, 0), ivec2(1, 0), ivec2(1, 1), ivec2(0, 0), ivec2(1, 1), ivec2(0, 1));
  const ivec2 cell = ivec2(quad % params.cells, quad / params.cells) + offsets[corner];
  // Local (camera ground point) and world-plane positions of the vertex.
  const vec2 xy = (vec2(cell) / float(params.cells) - 0.5) * params.extent + params.grid.xy;
  const vec2 q = xy + params.grid.zw;
  const float h = terrainHeight(q, params.height_scale);
  const float e = params.extent / float(params.cells);
  const vec3 dx = vec3(2.0 * e, 0.0, terrainHeight(q + vec2(e, 0.0), params.height_scale) - terrainHeight(q - vec2(e, 0.0), params.height_scale));
  const vec3 dy = vec3(0.0, 2.0 * e, terrainHeight(q + vec2(0.0, e), params.height_scale) - terrainHeight(q - vec2(0.0, e), params.height_scale));
  world_normal = normalize(cross(dx, dy));
  world_position = vec3(xy, h - dot(xy, xy) / (2.0 * atmosphere.bottom_radius));
  gl_Position = view.local_to_clip * vec4(world_position, 1.0);
}
