// cloud_ground_shadow: the clouds' transmittance towards the sun from a point at or below the
// layer (the planet's ground in the sky pass, the demo terrain), T_cloud = exp(-tau) with
//   tau = int_0^inf sigma_t(p + u s) du      (docs/clouds.md section 6, the sun's cloud term),
// the same optical depth the cloud march gives its samples: from the cloud shadow map where it
// covers p (CLOUD_SHADOW_MAP 1; its lines run from the layer top down to the ground, so a point
// below the layer reads the whole column, w = 1), else by cloud_march.glsl's light march.
//
// The light march starts where the sun ray enters the layer from below, not at p: its steps grow
// from its start to the shell's exit, and started on the ground they would spend themselves on
// the empty air under the layer (6 quadratic steps from the ground to a 4 km top put 3 of them
// below a 1.5 km base). From the base all n steps lie in the layer.
//
// Needs cloud_march.glsl (and what it needs). Its uniform locations (0, 10, 11) are reserved in
// every program that includes this file.

// T_cloud from the point p (world frame of the sky passes) at altitude h towards the sun s.
float cloudSunTransmittance(vec3 p, float h, vec3 s) {
  const float R = atmosphere.bottom_radius;
  float tau = 0.0;
#if CLOUD_SHADOW_MAP
  if (cloudShadowOpticalDepth(p, s, tau)) return exp(-tau);
#endif
  const float bottom = clouds.layer.x;
  vec3 q = p;
  float h_q = h;
  if (h < bottom) {
    // Inside the base sphere the sun ray always leaves it, at its far root b1 > 0.
    float b0, b1;
    if (!cloudSphereRoots(R + h, dot(normalize(vec3(p.xy, R + p.z)), s), h - bottom, R + bottom, b0, b1)) return 1.0;
    q = p + max(b1, 0.0) * s;
    h_q = bottom;
  }
  const vec3 n = normalize(vec3(q.xy, R + q.z));
  tau = cloudLightOpticalDepth(q, n, h_q, s, dot(n, s));
  return exp(-tau);
}
