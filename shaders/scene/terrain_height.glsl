// The demo terrain's height field (m) over the world plane (the world frame's x, y): a few
// rotated sine octaves, smooth and repeatable, up to ~height_scale.
float terrainHeight(vec2 p, float height_scale) {
  float h = 0.0, amplitude = 0.5, frequency = 1.0 / 9000.0;
  mat2 rot = mat2(0.8, 0.6, -0.6, 0.8);
  for (int i = 0; i < 5; ++i) {
    h += amplitude * (sin(p.x * frequency * 6.2831853) * cos(p.y * frequency * 6.2831853) * 0.5 + 0.5);
    p = rot * p + vec2(1733.0, -911.0);
    amplitude *= 0.45;
    frequency *= 2.1;
  }
  // Valleys stay near 0 so the camera at low altitude sees over them.
  return height_scale * max(h - 0.35, 0.0);
}
