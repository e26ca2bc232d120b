#pragma once
// cloud_reprojection (shaders/clouds/cloud_reprojection.frag): temporal reprojection of the
// clouds (clouds.quality.reprojection). Each frame cloud_march marches one pixel of every
// b x b block (b = sqrt(reprojection_pixels)), the pixel taken from a Bayer order that visits
// all b^2 in b^2 frames, with blue-noise jitter (cloud_jitter.glsl); the resolve pass keeps a
// full-resolution history (L_c, T_c | t_c, samples n) in two ping-pong targets and writes this
// frame's layer, which the sky composite reads instead of the march target.
//
// The history is reset (every pixel starts from its fresh samples again) when what a pixel
// converges to changes: the atmosphere or its LUT quality, the sun, any clouds field other than
// offset_m, wind_mps and time_s (the field's motion, which is reprojected), the image or cloud
// target size, reprojection_pixels, or the march's permutation (projection, pass, opaque
// geometry, shadow map). Camera heading, pitch, fov and altitude are reprojected.
#include <string>

#include "clouds/cloud_march.h"
#include "clouds/cloud_sampling.h"
#include "frame/view_params.h"
#include "gl/handles.h"

namespace sky {

// The b x b block's pixel marched in frame i: o(i) with Bayer(o) = i mod b^2 (the ordered-
// dithering matrix, so consecutive frames' pixels lie far apart in the block).
void cloudBlockPixel(int block, long long frame, int& x, int& y);

class CloudReprojection {
 public:
  // This frame's march: called by the cloud_march pass. Resets the history when the scene
  // invalidates it; with reprojection off releases it and marches every pixel (sample index 0).
  // `atmosphere_key` names the atmosphere and its LUT quality.
  CloudMarchSampling beginFrame(const Scene& scene, const PlannedPass& march, const std::string& atmosphere_key);
  // The cloud_reprojection pass: resolves this frame's full-resolution layer from `fresh`.
  void resolve(PassContext& ctx, const PlannedPass& pass, const CloudTargets& fresh);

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
  std::string key_;
  CloudsDesc clouds_;
  GpuView previous_view_{};
  double previous_origin_[2] = {0, 0};
};

}  // namespace sky
