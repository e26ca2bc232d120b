#pragma once
// cloud_reprojection (shaders/clouds/cloud_reprojection.frag): temporal reprojection of the
// clouds (clouds.quality.reprojection). Each frame cloud_march marches one pixel of every
// b x b block (b = sqrt(reprojection_pixels)), the pixel taken from a Bayer order that visits
// all b^2 in b^2 frames, with blue-noise jitter (cloud_jitter.glsl); the resolve pass keeps a
// full-resolution history (L_c, T_c | t_c, samples n) in two ping-pong targets and writes this
// frame's layer, which the sky composite reads instead of the march target.
//
// The history is reset (every pixel starts from its fresh samples again) when what a pixel
// converges to changes: the atmosphere's LUTs (rebuilt), the sun, any clouds field other than
// offset_m, wind_mps and time_s (the field's motion, which is reprojected), the image or cloud
// target size, or the plan (projection, pass, opaque geometry, shadow map). The camera's motion
// and turn, in any projection, are reprojected.
#include <glm/glm.hpp>

#include "clouds/cloud_march.h"
#include "clouds/cloud_sampling.h"
#include "gl/handles.h"

namespace sky {

// The b x b block's pixel marched in frame i: o(i) with Bayer(o) = i mod b^2 (the ordered-
// dithering matrix, so consecutive frames' pixels lie far apart in the block).
void cloudBlockPixel(int block, long long frame, int& x, int& y);

struct PassContext;
// The cloud_reprojection pass's driver.
void runCloudReprojection(PassContext& ctx);

class CloudReprojection {
 public:
  // This frame's march: called by the cloud_march pass. Resets the history when the content
  // invalidates it; with reprojection off releases it and marches every pixel (sample index 0).
  const CloudMarchSampling& beginFrame(const PassContext& ctx);
  // The cloud_reprojection pass: resolves this frame's full-resolution layer from the march's
  // target.
  void resolve(PassContext& ctx);

  // The layer of the last resolve, (L_c, T_c) and (t_c, n); 0 with reprojection off.
  GLuint resolvedLayer() const { return has_resolved_ ? history_[resolved_].layer.id() : 0; }
  GLuint resolvedAux() const { return has_resolved_ ? history_[resolved_].aux.id() : 0; }
  int width() const { return width_; }
  int height() const { return height_; }
  bool historyAllocated() const { return static_cast<bool>(history_[0].layer); }
  bool blueNoiseAllocated() const { return static_cast<bool>(blue_noise_); }
  // Frames resolved since the last reset.
  long long framesSinceReset() const { return frame_; }
  // Test hook: false puts every sample at its step's midpoint (no jitter).
  void setJitter(bool on) { jitter_ = on; }

 private:
  struct History {
    gl::Texture layer, aux;  // RGBA32F (L_c, T_c), RG32F (t_c, n)
    gl::Framebuffer framebuffer;
  };
  void release();
  void ensureHistory(int width, int height);

  gl::Texture blue_noise_;
  History history_[2];
  int width_ = 0, height_ = 0;
  int next_ = 0, resolved_ = 0;  // history written next; the one written last
  bool has_resolved_ = false, history_valid_ = false, jitter_ = true;
  long long frame_ = 0;
  CloudMarchSampling sampling_;
  // What the history was made with (reset when it changes) and the previous frame's camera and
  // field origin (reprojected).
  struct Inputs {
    long long plan_version = -1, lut_builds = -1;
    SunDesc sun;
    CloudsDesc clouds;  // without the field's motion
    int width = 0, height = 0;
    bool jitter = true;
    bool operator==(const Inputs&) const = default;
  };
  Inputs inputs_;
  glm::dmat4 previous_world_to_clip_{1.0};
  glm::dvec3 previous_camera_{0.0};
  double previous_sun_azimuth_ = 0;
  double previous_origin_[2] = {0, 0};
};

}  // namespace sky
