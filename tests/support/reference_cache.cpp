#include "reference_cache.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "reference/atmosphere_file.h"
#include "reference/scattering_orders.h"

namespace sky::test {
namespace {

uint64_t fnv1a(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

}  // namespace

std::vector<std::vector<double>> referenceRadiance(const ref::Atmosphere& atm,
                                                   const std::vector<ReferenceQuery>& queries,
                                                   const std::string& name) {
  std::ostringstream key;
  key.precision(17);
  // The solver's resolution is part of the key, so a change of its defaults recomputes.
  const ref::OrdersOptions opt;
  key << ref::atmosphereToJson(atm).dump() << "|orders|" << opt.convergence << "," << opt.order_cap << ","
      << opt.grid.n_r << "," << opt.grid.n_mu_s << "," << opt.grid.n_mu_half << "," << opt.grid.n_phi << ","
      << opt.table_r << "," << opt.table_x << "," << opt.table_sun_u << "," << opt.transport_level_fraction << ","
      << opt.transport_max_step_m << "," << opt.transport_gauss << "|";
  for (const ReferenceQuery& q : queries) {
    key << q.altitude_m << "," << q.sun_zenith_deg << "," << q.view_zenith_deg << "," << q.view_azimuth_deg << ";";
  }
  const std::filesystem::path dir(SKY_REFERENCE_CACHE_DIR);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(key.str())));
  const std::filesystem::path file = dir / (name + "-" + hex + ".txt");
  const size_t nw = atm.wavelengths_nm.size();
  std::vector<std::vector<double>> out;
  if (std::ifstream in(file); in) {
    std::vector<double> row(nw);
    while (true) {
      for (size_t c = 0; c < nw; ++c) in >> row[c];
      if (!in) break;
      out.push_back(row);
    }
    if (out.size() == queries.size()) return out;
    out.clear();
  }
  constexpr double kDeg = std::numbers::pi / 180.0;
  const ref::ScatteringOrdersSolver solver(atm, opt);  // all orders, converged to 0.1%
  std::printf("reference: %d orders, precompute %.1f s, %zu queries\n", solver.report().orders,
              solver.report().precompute_seconds, queries.size());
  for (const ReferenceQuery& q : queries) {
    out.push_back(solver.radiance({q.altitude_m, q.sun_zenith_deg * kDeg, q.view_zenith_deg * kDeg,
                                   q.view_azimuth_deg * kDeg}).radiance);
  }
  std::filesystem::create_directories(dir);
  const std::filesystem::path tmp = file.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream o(tmp);
    o.precision(17);
    for (const auto& row : out) {
      for (double v : row) o << v << " ";
      o << "\n";
    }
  }
  std::filesystem::rename(tmp, file);
  return out;
}

}  // namespace sky::test
