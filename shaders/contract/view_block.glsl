// One view, in the shaders' frame: the local frame at the camera's ground point (origin on the
// ground below the camera, +Z up there, the camera on +Z at camera_altitude, the planet's centre
// at (0, 0, -R_ground)). engine/src/frame/view_params.cpp makes it in double from the host's
// matrices and the world frame (sky/view.h).
#include "prelude.glsl"
#include "bindings.glsl"

SKY_BLOCK(ViewBlock, BLOCK_VIEW)
  // Clip -> camera-relative local frame: R_local<-eye inverse(projection). A clip point
  // (x, y, z, 1) maps to a homogeneous point whose xyz / w is its position from the camera.
  SKY_MEMBER(mat4, clip_to_local)
  // Local frame (origin on the ground) -> clip: projection view (local -> host coordinates).
  SKY_MEMBER(mat4, local_to_clip)
  SKY_MEMBER(vec4, sun_direction)    // xyz: unit vector towards the sun's centre
  SKY_MEMBER(vec2, viewport)         // size, pixels
  SKY_MEMBER(vec2, viewport_origin)  // lower-left pixel of the viewport in its target
  SKY_MEMBER(float, camera_altitude) // m above the ground
  SKY_MEMBER(float, sun_azimuth)     // radians, from +X towards +Y (equirect column 0 looks this way)
  SKY_MEMBER(int, primary_steps)     // brute_force_sky
  SKY_MEMBER(int, light_steps)
  // x: clip z of the near plane (ray directions), y: window depth of empty pixels (1, or 0 with
  // reversed Z), z: 1 when window depth is clip z (ZeroToOne), 0 when it is (z + 1) / 2.
  SKY_MEMBER(vec4, depth_params)
SKY_END_BLOCK(ViewBlock, view)
