#include "strategy_scenes.h"

#include <cmath>
#include <cstdio>
#include <mutex>
#include <numbers>
#include <stdexcept>

#include "sky/model/atmosphere_file.h"
#include "cloud_image.h"
#include "parallel.h"
#include "strategy_media.h"

namespace sky::ref::strategy {

namespace {

constexpr double kDeg = std::numbers::pi / 180;

Vec3 direction(double zenith_deg, double azimuth_deg) {
  const double z = zenith_deg * kDeg, a = azimuth_deg * kDeg;
  return {std::sin(z) * std::cos(a), std::sin(z) * std::sin(a), std::cos(z)};
}
double norm(const Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// An emitter over the whole sunlit cross-section of a sphere of radius R about `centre_of_sphere`,
// focused on `focus` with scale D; the emitting plane lies outside the sphere.
PhotonEmitter focusedEmitter(const Vec3& sphere_centre, double R, const Sun& sun, const Vec3& focus, double D) {
  const Vec3 s = sun.to_sun;
  const Vec3 rel{focus.x - sphere_centre.x, focus.y - sphere_centre.y, focus.z - sphere_centre.z};
  const double along = dot(rel, s);
  const Vec3 perp{rel.x - along * s.x, rel.y - along * s.y, rel.z - along * s.z};
  PhotonEmitter e;
  e.kind = PhotonEmitter::Kind::Focused;
  e.centre = focus;
  e.distance = R * (1 + 1e-6) + 1 - along;
  e.radius = R + norm(perp) + 1;
  e.focus_m = D;
  return e;
}

// Camera of the cloud scenes: 6 km up, 20 deg below the horizon, azimuth 45 deg.
Ray cloudCamera() { return {{0, 0, 6000}, direction(110, 45)}; }

// Where the camera ray comes down through the layer's top.
Vec3 cloudEntry(const CloudField& f) {
  const Ray cam = cloudCamera();
  double a = 0, b = 1e5;
  for (int it = 0; it < 200; ++it) {  // altitude decreases along this ray over [0, 1e5]
    const double m = 0.5 * (a + b);
    (f.altitude(cam.at(m)) > f.params().top_m ? a : b) = m;
  }
  return cam.at(b);
}

// The noise volumes' sizes, in the descriptions (the truth cache keys on them).
std::string volumeNote(const CloudSceneSpec& spec) {
  const clouds::VolumeSizes& v = spec.volume_sizes;
  return "; noise volumes " + std::to_string(v.base) + "/" + std::to_string(v.detail) + "/" + std::to_string(v.curl) +
         "/" + std::to_string(v.weather);
}

Sun cloudSun(const CloudSceneSpec& spec) {
  Sun s;
  s.to_sun = direction(spec.sun_zenith_deg, spec.sun_azimuth_deg);
  s.irradiance = 1;
  return s;
}

// The kd-tree's traversal cost c_t (a leaf visit in units of a tentative collision) per scene:
// the measured cost of a kd-tree segment over that of a density evaluation plus ~30 ns of
// sampling (this machine, 2026-12-18: segments 64-186 ns; evaluations: slab 4 ns, atmosphere
// 34 ns, cloud 533 ns, grid 87 ns, points 2045 ns).
constexpr double kTraversalSlab = 2, kTraversalEarth = 2.5, kTraversalCloud = 0.3, kTraversalGrid = 0.8,
                 kTraversalPoints = 0.1;

void commonCloudKnobs(StrategyScene& s) {
  s.march_step_m = 50;
  s.march_tolerance = 1e-2;
  s.photon_radius_m = 100;
  s.base_samples = 1000;
  s.base_photons = 5000;
  s.grid_cells = 64;
}

}  // namespace

void setShadowRay(StrategyScene& s) {
  const Medium& m = *s.problem.medium;
  const Ray& cam = s.problem.camera;
  const RayExtent e = m.extent(cam);
  Vec3 x = cam.o;
  if (!e.empty && e.t_out > e.t_in) {
    TrackStats st;
    const double total = opticalDepth(m, cam, e.t_in, e.t_out, st);
    const double t = invertOpticalDepth(m, cam, e.t_in, e.t_out, std::min(1.0, 0.5 * total), st);
    x = cam.at(std::isfinite(t) ? t : 0.5 * (e.t_in + e.t_out));
  }
  s.shadow_ray = {x, s.problem.sun.to_sun};
}

StrategyScene makeSlabScene() {
  StrategyScene s;
  s.name = "slab";
  s.description = "DISORT case 3a: tau 1, albedo 1, HG g 0.75, mu0 1; I/(mu0 F) reflected at mu 0.5";
  SlabSpec spec;
  spec.tau = 1;
  spec.albedo = 1;
  spec.phase.kind = PhaseFunction::Kind::HenyeyGreenstein;
  spec.phase.g = 0.75;
  s.problem.medium = makeSlabMedium(spec);
  s.problem.sun.to_sun = {0, 0, 1};
  s.problem.sun.irradiance = 1;
  const double mu = 0.5;
  s.problem.camera = {{0.3, 0.7, 0}, {std::sqrt(1 - mu * mu), 0, -mu}};
  s.truth = 1.01103e-1 / std::numbers::pi;
  s.truth_se = 0.5e-6 / std::numbers::pi;  // the table's last printed digit
  s.truth_source = "DISORT test suite case 3a (UU at the top, umu 0.5) / pi";
  s.emitter.kind = PhotonEmitter::Kind::Periodic;
  s.emitter.period = 1;
  s.emitter.z_top = 0;
  s.march_step_m = 0.25;
  s.march_tolerance = 1e-3;
  s.photon_radius_m = 0.2;
  s.base_samples = 4000;
  s.base_photons = 20000;
  s.grid_cells = 16;
  s.kdtree.traversal_cost = kTraversalSlab;
  s.storage = "analytic (homogeneous)";
  setShadowRay(s);
  return s;
}

StrategyScene makeEarthScene(bool orbit) {
  StrategyScene s;
  auto atm = std::make_shared<Atmosphere>(loadPreset("earth", {550}));
  s.atmosphere = atm;
  s.query = orbit ? ViewQuery{400e3, 45 * kDeg, 150 * kDeg, 30 * kDeg} : ViewQuery{0, 30 * kDeg, 60 * kDeg, 90 * kDeg};
  s.name = orbit ? "earth-orbit" : "earth-ground";
  s.description = orbit ? "earth preset 550 nm, camera 400 km, sun zenith 45, view zenith 150, azimuth 30"
                        : "earth preset 550 nm, camera on the ground, sun zenith 30, view zenith 60, azimuth 90";
  s.problem.medium = makeAtmosphereMedium(*atm, 0);
  const ViewQuery& q = s.query;
  s.problem.sun.to_sun = {std::sin(q.sun_zenith), 0, std::cos(q.sun_zenith)};
  s.problem.sun.irradiance = atm->solar_irradiance[0];
  const double st = std::sin(q.view_zenith);
  s.problem.camera = {{0, 0, atm->bottom_radius_m + q.altitude_m},
                      {st * std::cos(q.view_azimuth), st * std::sin(q.view_azimuth), std::cos(q.view_zenith)}};
  // Photons focused on the camera (ground) or on the ground point the camera looks at (orbit).
  Vec3 focus = s.problem.camera.o;
  if (orbit) {
    const RayExtent e = s.problem.medium->extent(s.problem.camera);
    focus = s.problem.medium->onSurface(s.problem.camera.at(e.t_out));
  }
  s.emitter = focusedEmitter({0, 0, 0}, atm->top_radius_m, s.problem.sun, focus, 30e3);
  s.march_step_m = 2000;
  s.march_tolerance = 1e-3;
  s.photon_radius_m = 1000;
  s.base_samples = 2000;
  s.base_photons = 20000;
  s.grid_cells = 64;
  s.kdtree.max_nodes = 1 << 18;
  s.kdtree.traversal_cost = kTraversalEarth;
  s.storage = "analytic (exponential and tent profiles)";
  setShadowRay(s);
  return s;
}

void computeOrdersTruth(std::vector<StrategyScene*> scenes, const OrdersOptions& options) {
  if (scenes.empty()) return;
  const ScatteringOrdersSolver solver(*scenes.front()->atmosphere, options);
  for (StrategyScene* s : scenes) {
    s->truth = solver.radiance(s->query).radiance[0];
    s->truth_se = 1.5e-3 * s->truth;
    s->truth_source = "successive orders, converged (" + std::to_string(solver.report().orders) +
                      " orders, default grid); uncertainty 0.15% from its measured agreement with the path tracer";
  }
}

std::shared_ptr<const CloudField> sharedCloudField(const CloudSceneSpec& spec) {
  if (!(spec.grid_texel_m >= 1 && spec.grid_texel_m <= 1000))
    throw std::invalid_argument("cloud scene: grid_texel_m must be in [1, 1000]");
  if (!(spec.point_spacing_m >= 2 && spec.point_spacing_m <= 1000))
    throw std::invalid_argument("cloud scene: point_spacing_m must be in [2, 1000]");
  CloudParams p = spec.params;
  p.ambient = false;  // no sky light in these scenes
  CloudFieldOptions fo;
  fo.threads = spec.threads;
  fo.volume_sizes = spec.volume_sizes;
  // The noise volumes are baked once per seed and size (sharedCloudVolumes); the field is cheap.
  return std::make_shared<const CloudField>(p, fo);
}

StrategyScene makeCloudScene(const CloudSceneSpec& spec) {
  StrategyScene s;
  s.name = "cloud";
  s.description = "demo cloud layer (clouds.json), no atmosphere, black ground; camera 6 km, view zenith 110, azimuth 45";
  const auto field = sharedCloudField(spec);
  const Vec3 entry = cloudEntry(*field);
  // The structure window: 12 km around where the camera ray reaches the layer.
  s.problem.medium = makeCloudMedium(field, entry.x, entry.y, 12000);
  s.problem.sun = cloudSun(spec);
  s.problem.camera = cloudCamera();
  s.emitter = focusedEmitter({0, 0, -spec.params.planet_radius_m}, spec.params.planet_radius_m + spec.params.top_m,
                             s.problem.sun, entry, 2000);
  commonCloudKnobs(s);
  s.kdtree.traversal_cost = kTraversalCloud;
  s.storage = "procedural: noise volumes + weather map (cloud_field.h)";
  s.description += volumeNote(spec);
  setShadowRay(s);
  return s;
}

Box cloudColumnBox(const CloudSceneSpec& spec) {
  const auto field = sharedCloudField(spec);
  // Centred (horizontally) where the camera ray's optical depth in the cloud reaches 1: the
  // column holds the cloud the camera sees first.
  const Vec3 top = cloudEntry(*field);
  const auto cloud = makeCloudMedium(field, top.x, top.y, 12000);
  const Ray cam = cloudCamera();
  const RayExtent e = cloud->extent(cam);
  TrackStats st;
  const double t1 = e.empty ? kInf : invertOpticalDepth(*cloud, cam, e.t_in, e.t_out, 1.0, st);
  if (!std::isfinite(t1)) throw std::invalid_argument("cloud column: the camera ray meets no cloud (optical depth < 1)");
  const Vec3 entry = cam.at(t1);
  const double half = 1000, R = spec.params.planet_radius_m;
  const double dx = std::abs(entry.x) + half, dy = std::abs(entry.y) + half;
  const double rb = R + spec.params.bottom_m;
  const double z_low = std::sqrt(rb * rb - dx * dx - dy * dy) - R;
  return {{entry.x - half, entry.y - half, z_low - 1}, {entry.x + half, entry.y + half, spec.params.top_m}};
}

namespace {

StrategyScene columnScene(const CloudSceneSpec& spec, std::shared_ptr<const Medium> medium) {
  StrategyScene s;
  const Box box = cloudColumnBox(spec);
  s.problem.medium = std::move(medium);
  s.problem.sun = cloudSun(spec);
  s.problem.camera = cloudCamera();
  const Vec3 c{0.5 * (box.lo.x + box.hi.x), 0.5 * (box.lo.y + box.hi.y), 0.5 * (box.lo.z + box.hi.z)};
  const double r = 0.5 * norm({box.hi.x - box.lo.x, box.hi.y - box.lo.y, box.hi.z - box.lo.z});
  s.emitter.kind = PhotonEmitter::Kind::Disc;
  s.emitter.centre = c;
  s.emitter.radius = r;
  s.emitter.distance = r + 1;
  commonCloudKnobs(s);
  s.truth_source = "converged path tracing (delta tracking on the native majorant)";
  return s;
}

}  // namespace

StrategyScene makeCloudGridScene(const CloudSceneSpec& spec) {
  const auto field = sharedCloudField(spec);
  const Box box = cloudColumnBox(spec);
  auto g = std::make_shared<DensityGrid>();
  g->lo = box.lo;
  g->hi = box.hi;
  g->nx = static_cast<int>(std::ceil((box.hi.x - box.lo.x) / spec.grid_texel_m));
  g->ny = static_cast<int>(std::ceil((box.hi.y - box.lo.y) / spec.grid_texel_m));
  g->nz = static_cast<int>(std::ceil((box.hi.z - box.lo.z) / spec.grid_texel_m));
  g->values.assign(static_cast<size_t>(g->nx) * g->ny * g->nz, 0.0);
  parallelFor(g->values.size(), spec.threads, [&](size_t idx) {
    const size_t i = idx % static_cast<size_t>(g->nx), j = (idx / static_cast<size_t>(g->nx)) % static_cast<size_t>(g->ny),
                 k = idx / (static_cast<size_t>(g->nx) * static_cast<size_t>(g->ny));
    const Vec3 p{g->lo.x + (static_cast<double>(i) + 0.5) * (g->hi.x - g->lo.x) / g->nx,
                 g->lo.y + (static_cast<double>(j) + 0.5) * (g->hi.y - g->lo.y) / g->ny,
                 g->lo.z + (static_cast<double>(k) + 0.5) * (g->hi.z - g->lo.z) / g->nz};
    g->values[idx] = field->density(p);
  });
  GridSpec gs;
  gs.grid = g;
  gs.sigma_scale = field->params().extinction_per_m;
  gs.albedo = field->params().albedo;
  gs.phase = cloudPhaseFunction(field->params());
  StrategyScene s = columnScene(spec, makeGridMedium(gs));
  s.name = "grid";
  char d[160];
  std::snprintf(d, sizeof d, "the cloud's 2 km column as a %dx%dx%d trilinear grid (%g m texels)", g->nx, g->ny, g->nz,
                spec.grid_texel_m);
  s.description = d;
  s.storage = "3D grid, trilinear";
  s.kdtree.traversal_cost = kTraversalGrid;
  s.elements = g->values.size();
  s.description += volumeNote(spec);
  setShadowRay(s);
  return s;
}

StrategyScene makeCloudPointsScene(const CloudSceneSpec& spec) {
  const auto field = sharedCloudField(spec);
  PointSetFit fit;
  fit.spacing_m = spec.point_spacing_m;
  fit.threads = spec.threads;
  PointSetSpec ps;
  ps.particles = fitPointSet([&](const Vec3& p) { return field->density(p); }, cloudColumnBox(spec), fit);
  ps.sigma_scale = field->params().extinction_per_m;
  ps.albedo = field->params().albedo;
  ps.phase = cloudPhaseFunction(field->params());
  StrategyScene s = columnScene(spec, makePointSetMedium(ps));
  s.name = "points";
  char d[160];
  std::snprintf(d, sizeof d, "the cloud's 2 km column as %zu Wendland particles (%g m lattice, support 2x)",
                ps.particles.size(), spec.point_spacing_m);
  s.description = d;
  s.storage = "point set + BVH";
  s.kdtree.traversal_cost = kTraversalPoints;
  s.elements = ps.particles.size();
  s.description += volumeNote(spec);
  setShadowRay(s);
  return s;
}

namespace {
// The cloud image renderer's atmosphere for a cloud alone: no components, so T_atm = 1 (0 behind
// the planet), and E_sun the scene's.
Atmosphere emptyAtmosphere(const StrategyScene& scene, const CloudSceneSpec& spec) {
  Atmosphere empty;
  empty.wavelengths_nm = {550};
  empty.solar_irradiance = {scene.problem.sun.irradiance};
  empty.ground_albedo = {0};
  empty.bottom_radius_m = spec.params.planet_radius_m;
  empty.top_radius_m = spec.params.planet_radius_m + 60e3;
  return empty;
}
}  // namespace

void computeCloudSingleScatteringTruth(StrategyScene& scene, const CloudSceneSpec& spec) {
  const auto field = sharedCloudField(spec);
  const Atmosphere empty = emptyAtmosphere(scene, spec);
  CloudImageOptions o;
  o.mode = CloudImageMode::Single;
  sky::ref::TrackingStats st;
  std::int64_t events = 0;
  const CloudPixel px = renderCloudRay(empty, *field, scene.problem.camera.o, scene.problem.camera.d,
                                       scene.problem.sun.to_sun, o, {}, 0, st, events);
  if (st.violations > 0) throw std::runtime_error("cloud single-scattering truth: majorant violations");
  scene.problem.max_orders = 1;
  scene.truth = px.radiance[0];
  scene.truth_se = px.radiance_se[0];
  scene.truth_source = "the cloud image's single-scattering quadrature (10 m / 20 m steps, step-halving error)";
}

void computeCloudTruth(StrategyScene& scene, const CloudSceneSpec& spec, long paths, int threads, bool progress) {
  const auto field = sharedCloudField(spec);
  const Atmosphere empty = emptyAtmosphere(scene, spec);
  CloudImageOptions o;
  o.mode = CloudImageMode::Full;
  o.spp = 1000;
  o.seed = 0x5eed;
  const long calls = std::max(2L, paths / o.spp);
  std::vector<double> v(static_cast<size_t>(calls));
  std::mutex mutex;
  long done = 0;
  sky::ref::TrackingStats total;
  parallelFor(v.size(), threads, [&](size_t i) {
    sky::ref::TrackingStats st;
    std::int64_t events = 0;
    const CloudPixel px = renderCloudRay(empty, *field, scene.problem.camera.o, scene.problem.camera.d,
                                         scene.problem.sun.to_sun, o, {}, i, st, events);
    v[i] = px.radiance[0];
    std::lock_guard<std::mutex> lock(mutex);
    total.merge(st);
    if (progress && ++done % std::max(1L, calls / 10) == 0)
      std::fprintf(stderr, "[strategies] cloud truth: %ld / %ld x %d paths\n", done, calls, o.spp);
  });
  if (total.violations > 0) throw std::runtime_error("cloud truth: majorant violations in the reference tracer");
  double s1 = 0, s2 = 0;
  for (double x : v) {
    s1 += x;
    s2 += x * x;
  }
  const double n = static_cast<double>(calls), mean = s1 / n;
  scene.truth = mean;
  scene.truth_se = std::sqrt(std::max(0.0, s2 / n - mean * mean) / (n - 1));
  scene.truth_source = "the reference cloud path tracer (renderCloudRay, full mode), " + std::to_string(calls * o.spp) +
                       " paths";
}

void computeSelfTruth(StrategyScene& scene, long paths, int threads, bool progress) {
  const auto native = scene.problem.medium->nativeMajorant();
  const auto flight = makeDeltaFlight(native);
  const auto shadow = makeRatioTransmittance(native, false);
  RunOptions o;
  o.samples = paths;
  o.seed = (1ull << 32) + 7;
  o.threads = threads;
  if (progress) std::fprintf(stderr, "[strategies] %s truth: %ld paths\n", scene.name.c_str(), paths);
  const Estimate e = pathTrace(scene.problem, *flight, *shadow, o);
  scene.truth = e.value;
  scene.truth_se = e.std_error;
  scene.truth_source += ", " + std::to_string(e.samples) + " paths";
}

}  // namespace sky::ref::strategy
