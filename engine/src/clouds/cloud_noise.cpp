#include "clouds/cloud_noise.h"

#include "frame/pass_context.h"

#include <stdexcept>

namespace sky {
namespace {

// Lookups wrap (the tiles repeat) and filter linearly, one level: the CPU reference
// interpolates its double-precision texels the same way; mipmaps it could not reproduce.
void setRepeatLinear(GLuint t, bool three_d) {
  glTextureParameteri(t, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(t, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(t, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTextureParameteri(t, GL_TEXTURE_WRAP_T, GL_REPEAT);
  if (three_d) glTextureParameteri(t, GL_TEXTURE_WRAP_R, GL_REPEAT);
}

gl::Texture makeVolume(int n, GLenum format) {
  gl::Texture t = gl::createTexture(GL_TEXTURE_3D);
  glTextureStorage3D(t.id(), 1, format, n, n, n);
  setRepeatLinear(t.id(), true);
  return t;
}

gl::Texture makeMap(int n, GLenum format) {
  gl::Texture t = gl::createTexture(GL_TEXTURE_2D);
  glTextureStorage2D(t.id(), 1, format, n, n);
  setRepeatLinear(t.id(), false);
  return t;
}

void dispatchVolume(GLuint program, GLuint texture, GLenum format, int n, bool three_d) {
  glUseProgram(program);
  glBindImageTexture(contract::IMAGE_OUT_0, texture, 0, three_d ? GL_TRUE : GL_FALSE, 0, GL_WRITE_ONLY, format);
  const int g = three_d ? contract::GROUP_SIZE_3D : contract::GROUP_SIZE_2D;
  const GLuint groups = contract::groups(n, g);
  glDispatchCompute(groups, groups, three_d ? groups : 1);
}

void setSeed(PassContext& ctx, int seed) {
  contract::CloudNoiseParams params{};
  params.seed = static_cast<contract::uint>(seed);
  ctx.blocks.set(params);
}

}  // namespace

void runCloudNoise(PassContext& ctx) {
  CloudVolumes& v = ctx.clouds.volumes;
  if (!v.base) {
    v.base = makeVolume(kCloudBaseSize, GL_R16F);
    v.detail = makeVolume(kCloudDetailSize, GL_R16F);
    v.curl = makeMap(kCloudCurlSize, GL_RG16F);
  }
  const int seed = ctx.content.clouds.seed;
  setSeed(ctx, seed);
  // The pass's programs are CLOUD_NOISE_VOLUME 0, 1, 2 (frame/pass_table.cpp).
  dispatchVolume(ctx.program(0), v.base.id(), GL_R16F, kCloudBaseSize, true);
  dispatchVolume(ctx.program(1), v.detail.id(), GL_R16F, kCloudDetailSize, true);
  dispatchVolume(ctx.program(2), v.curl.id(), GL_RG16F, kCloudCurlSize, false);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
  v.noise_seed = seed;
}

void runCloudWeather(PassContext& ctx) {
  CloudVolumes& v = ctx.clouds.volumes;
  if (!v.weather) v.weather = makeMap(kCloudWeatherSize, GL_RGBA16F);
  const int seed = ctx.content.clouds.seed;
  setSeed(ctx, seed);
  glBindImageTexture(contract::IMAGE_OUT_0, v.weather.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
  dispatch2D(ctx.program(), kCloudWeatherSize, kCloudWeatherSize);
  v.weather_seed = seed;
}

testing::VolumeImage readCloudVolume(const CloudVolumes& v, const std::string& name) {
  testing::VolumeImage d;
  GLuint texture = 0;
  GLenum format = GL_RED;
  if (name == "cloud_base_noise") {
    texture = v.base.id();
    d = {kCloudBaseSize, kCloudBaseSize, kCloudBaseSize, 1, {}};
  } else if (name == "cloud_detail_noise") {
    texture = v.detail.id();
    d = {kCloudDetailSize, kCloudDetailSize, kCloudDetailSize, 1, {}};
  } else if (name == "cloud_curl_noise") {
    texture = v.curl.id();
    d = {kCloudCurlSize, kCloudCurlSize, 1, 2, {}};
    format = GL_RG;
  } else if (name == "cloud_weather") {
    texture = v.weather.id();
    d = {kCloudWeatherSize, kCloudWeatherSize, 1, 4, {}};
    format = GL_RGBA;
  } else {
    throw std::invalid_argument("no cloud volume named " + name +
                                " (cloud_base_noise|cloud_detail_noise|cloud_curl_noise|cloud_weather)");
  }
  if (texture == 0) throw std::logic_error("readCloudVolume: " + name + " not built (no cloud frame rendered)");
  d.texels.resize(static_cast<size_t>(d.width) * static_cast<size_t>(d.height) * static_cast<size_t>(d.depth) *
                  static_cast<size_t>(d.channels));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(texture, 0, format, GL_FLOAT, static_cast<GLsizei>(d.texels.size() * sizeof(float)), d.texels.data());
  return d;
}

}  // namespace sky
