#pragma once
// cloud_noise and cloud_weather (shaders/clouds/cloud_noise.comp, cloud_weather.comp): the
// seed's noise volumes and weather map of docs/clouds.md section 4. Made once per seed; the
// frame plan leaves them out while the seed is unchanged.
#include <string>
#include <vector>

#include "gl/handles.h"
#include "sky/testing.h"

namespace sky {

inline constexpr int kCloudBaseSize = 128, kCloudDetailSize = 32, kCloudCurlSize = 128, kCloudWeatherSize = 512;

struct CloudVolumes {
  gl::Texture base;     // cloud_base_noise   128^3 R16F
  gl::Texture detail;   // cloud_detail_noise  32^3 R16F
  gl::Texture curl;     // cloud_curl_noise   128^2 RG16F
  gl::Texture weather;  // cloud_weather      512^2 RGBA16F
  int noise_seed = -1, weather_seed = -1;  // what they hold; -1 before the first build
};

struct PassContext;
// cloud_noise: allocates (first time) and fills the three noise volumes of clouds.seed.
void runCloudNoise(PassContext& ctx);
// cloud_weather: allocates (first time) and fills the weather map of clouds.seed.
void runCloudWeather(PassContext& ctx);

// A volume's texels as floats (sky/testing.h: VolumeImage). Name:
// cloud_base_noise|cloud_detail_noise|cloud_curl_noise|cloud_weather.
testing::VolumeImage readCloudVolume(const CloudVolumes& volumes, const std::string& name);

}  // namespace sky
