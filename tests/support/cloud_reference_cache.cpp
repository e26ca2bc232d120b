#include "cloud_reference_cache.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cache_hash.h"
#include "reference/cloud_scene.h"
#include "reference/scattering_orders.h"

namespace sky::test {
namespace {

// Every input of the reference image: atmosphere, sun, camera, size and the cloud model (the
// GPU-only quality knobs are left out: they do not change the reference).
std::string cacheKey(const Scene& s, const ref::CloudImageOptions& o) {
  const CloudsDesc& c = s.clouds;
  std::ostringstream k;
  k.precision(17);
  k << "cloud-ref-v1|orders r" << ref::kOrdersSolverRevision << "|" << s.atmosphere.preset << "|" << s.atmosphere.file << "|" << s.sun.zenith_deg << ","
    << s.sun.azimuth_deg << "|" << s.camera.altitude_m << "," << static_cast<int>(s.camera.projection) << ","
    << s.camera.heading_deg << "," << s.camera.pitch_deg << "," << s.camera.fov_deg << "|" << s.width << "x"
    << s.height << "|" << c.bottom_m << "," << c.top_m << "," << c.coverage << "," << c.cloud_type << ","
    << c.type_variation << "," << c.extinction_per_m << "," << c.albedo << "," << c.weather_period_m << ","
    << c.base_scale_m << "," << c.detail_scale_m << "," << c.detail_strength << "," << c.curl_distortion_m << ","
    << c.offset_m[0] << "," << c.offset_m[1] << "," << c.wind_mps[0] << "," << c.wind_mps[1] << "," << c.time_s
    << "," << c.seed << "," << static_cast<int>(c.phase) << "," << c.g_forward << "," << c.g_back << ","
    << c.forward_weight << "," << c.droplet_diameter_um << "," << c.ambient << "|" << static_cast<int>(o.mode)
    << "," << o.spp << "," << o.seed << "," << o.step_m << "," << o.sun_step_m << "," << o.tau_stop_view << ","
    << o.tau_stop_sun << "," << o.rr_throughput;
  return k.str();
}

std::filesystem::path cacheFile(const Scene& s, const ref::CloudImageOptions& o, const std::string& name) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(cacheKey(s, o))));
  return std::filesystem::path(SKY_REFERENCE_CACHE_DIR) / (name + "-" + hex + ".txt");
}

void writeVector(std::ostream& o, const std::vector<double>& v) {
  o << v.size();
  for (double x : v) o << " " << x;
  o << "\n";
}

bool readVector(std::istream& in, std::vector<double>& v) {
  size_t n = 0;
  if (!(in >> n)) return false;
  v.resize(n);
  for (double& x : v) in >> x;
  return static_cast<bool>(in);
}

bool readCache(const std::filesystem::path& file, ref::CloudImage& img) {
  std::ifstream in(file);
  if (!in) return false;
  if (!(in >> img.width >> img.height >> img.seconds)) return false;
  return readVector(in, img.wavelengths_nm) && readVector(in, img.radiance) && readVector(in, img.radiance_se) &&
         readVector(in, img.transmittance) &&
         img.radiance.size() == static_cast<size_t>(img.width) * img.height * img.wavelengths_nm.size() &&
         img.transmittance.size() == static_cast<size_t>(img.width) * img.height;
}

void writeCache(const std::filesystem::path& file, const ref::CloudImage& img) {
  std::filesystem::create_directories(file.parent_path());
  const std::filesystem::path tmp = file.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream o(tmp);
    o.precision(17);
    o << img.width << " " << img.height << " " << img.seconds << "\n";
    writeVector(o, img.wavelengths_nm);
    writeVector(o, img.radiance);
    writeVector(o, img.radiance_se);
    writeVector(o, img.transmittance);
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace

ref::CloudImage cloudReferenceImage(const Scene& scene, const ref::CloudImageOptions& options,
                                    const std::string& name, bool* rendered_now) {
  const std::filesystem::path file = cacheFile(scene, options, name);
  ref::CloudImage img;
  if (readCache(file, img)) {
    if (rendered_now) *rendered_now = false;
    return img;
  }
  img = ref::renderSceneClouds(scene, options);
  writeCache(file, img);
  if (rendered_now) *rendered_now = true;
  return img;
}

}  // namespace sky::test
