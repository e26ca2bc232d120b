// The terrain pass's parameters (engine/src/scene/terrain_pass.cpp).
#include "../prelude.glsl"
#include "../bindings.glsl"

SKY_BLOCK(TerrainParams, BLOCK_PASS)
  SKY_MEMBER(vec4, albedo)          // rgb, Lambertian
  SKY_MEMBER(int, cells)            // quads per side
  SKY_MEMBER(float, extent)         // m, side of the square
  SKY_MEMBER(float, height_scale)   // m
  // xy: the grid centre (whole cells of the world plane) from the camera's ground point, m;
  // zw: the world-plane position of the camera's ground point, m.
  SKY_MEMBER(vec4, grid)
SKY_END_BLOCK(TerrainParams, params)
