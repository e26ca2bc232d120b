#pragma once
// A View: what one frame looks through and where it goes, set by the host every frame.
//
// The world frame: planet-anchored, metres, +Z up at the world origin, which lies on the ground
// (the planet's centre is at (0, 0, -R_ground)); the sun's direction and the cloud field are
// fixed in it. A host keeps its own coordinates near its camera (a floating origin) and says
// where their origin is in the world frame (`origin_m`); its axes are the world's (a Y-up host
// folds its axis swap into `view`). The engine works in double on the CPU and hands the GPU
// only camera-relative quantities, so any camera position, from 1 mm above the ground to
// 36000 km, keeps float precision where it matters.
#include <glm/glm.hpp>

namespace sky {

// How clip-space z maps to window depth: glClipControl's depth mode.
enum class DepthConvention { NegativeOneToOne, ZeroToOne };

// The host's opaque geometry and the target the engine composites into. The engine attaches
// `color_texture` (RGBA16F or RGBA32F: physical radiance, the engine's units) to a framebuffer
// of its own, samples `depth_texture` (the same geometry's depth, made with `View::projection`)
// and composites sky, clouds and aerial perspective into the colour in place:
//   L = L_surface T + L_in  where depth holds geometry,  L = L_sky  where it is empty.
struct HostTargets {
  unsigned color_texture = 0;
  unsigned depth_texture = 0;
};

enum class ViewProjection {
  Perspective,  // `projection` is any perspective matrix: finite or infinite far, reversed Z
  Equirect,     // a 360 x 180 degree capture around the sun's azimuth (scene files, tests)
};

struct View {
  glm::dmat4 view{1.0};        // host coordinates -> eye (OpenGL: looking down -Z, +Y up)
  glm::dmat4 projection{1.0};  // eye -> clip
  glm::dvec3 origin_m{0.0};    // the host coordinates' origin in the world frame
  DepthConvention depth = DepthConvention::NegativeOneToOne;
  bool reversed_z = false;     // the far plane at window depth 0 (empty depth is 0, not 1)
  int x = 0, y = 0;            // viewport origin in the colour target, pixels
  int width = 0, height = 0;   // viewport size, pixels
  ViewProjection kind = ViewProjection::Perspective;
  HostTargets host;            // both 0: no host geometry; the engine renders into its own target
};

}  // namespace sky
