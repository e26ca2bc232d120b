// Lookup of the sky-view LUT for a view direction d in the camera's local frame (+Z up).
// Needs contract/bindings.glsl, contract/atmosphere_block.glsl, lut_mapping.glsl, view.glsl.
layout(binding = UNIT_SKY_VIEW) uniform sampler2D sky_view_lut;

vec3 lookupSkyView(vec3 d) {
  const float r0 = atmosphere.bottom_radius + view.camera_altitude;
  const float theta = acos(clamp(d.z, -1.0, 1.0));
  const float phi = atan(d.y, d.x) - view.sun_azimuth;  // azimuth from the sun's
  const vec2 uv = skyViewUvFromZenithAzimuth(atmosphere.bottom_radius, r0, theta, phi,
                                             vec2(textureSize(sky_view_lut, 0)));
  return textureLod(sky_view_lut, uv, 0.0).rgb;
}
