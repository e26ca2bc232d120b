// Aerial perspective over opaque geometry at distance t along the pixel's ray: the surface's
// radiance is attenuated by T and the in-scattering in front of it added,
//   L = L_surface T(0, t) + L_in(0, t),
// from the froxel LUTs (aerial_perspective_lut.comp; w = sqrt(t / D_max), texel-centred: the
// first slice is t = 0, where (T, L_in) = (1, 0)). Beyond D_max the last slice is used.
// Also the host's library (sky/lighting.h: hostShaderLibrary, SKY_HOST_LIBRARY 1), where the host
// binds the two volumes to samplers of its choice. Needs model/lut_mapping.glsl.
#ifdef SKY_HOST_LIBRARY
uniform sampler3D sky_aerial_inscatter;
uniform sampler3D sky_aerial_transmittance;
#else
layout(binding = UNIT_AERIAL_PERSPECTIVE) uniform sampler3D sky_aerial_inscatter;
layout(binding = UNIT_AERIAL_TRANSMITTANCE) uniform sampler3D sky_aerial_transmittance;
#endif

vec3 applyAerialPerspective(vec3 surface, vec2 screen_uv, float t, float max_distance) {
  const float n = float(textureSize(sky_aerial_inscatter, 0).z);
  const float w = sqrt(clamp(t / max_distance, 0.0, 1.0));
  const vec3 uvw = vec3(screen_uv, texelCoordFromUnit(w, n));
  return surface * textureLod(sky_aerial_transmittance, uvw, 0.0).rgb + textureLod(sky_aerial_inscatter, uvw, 0.0).rgb;
}
