#include "reference_cache.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <sstream>

#include "sky/model/atmosphere_file.h"
#include "reference/parallel.h"
#include "reference/scattering_orders.h"
#include "cache_hash.h"
#include "reference_queries.h"

namespace sky::test {
namespace {

std::filesystem::path cacheFile(const ref::Atmosphere& atm, const std::vector<ReferenceQuery>& queries,
                                const std::string& name) {
  std::ostringstream key;
  key.precision(17);
  // The solver's resolution is part of the key, so a change of its defaults recomputes.
  const ref::OrdersOptions opt;
  key << ref::atmosphereToJson(atm).dump() << "|orders r" << ref::kOrdersSolverRevision << "|" << opt.convergence << "," << opt.order_cap << ","
      << opt.grid.n_r << "," << opt.grid.n_mu_s << "," << opt.grid.n_mu_half << "," << opt.grid.n_phi << ","
      << opt.grid.twilight_node_share << "," << opt.grid.twilight_knee_deg << "," << opt.grid.mu_distance_share << ","
      << opt.table_r << "," << opt.table_x << "," << opt.table_sun_u << "," << opt.transport_level_fraction << ","
      << opt.transport_max_step_m << "," << opt.transport_gauss << "|";
  for (const ReferenceQuery& q : queries) {
    key << q.altitude_m << "," << q.sun_zenith_deg << "," << q.view_zenith_deg << "," << q.view_azimuth_deg << ";";
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(key.str())));
  return std::filesystem::path(SKY_REFERENCE_CACHE_DIR) / (name + "-" + hex + ".txt");
}

bool readCache(const std::filesystem::path& file, size_t count, size_t nw, std::vector<std::vector<double>>& out) {
  std::ifstream in(file);
  if (!in) return false;
  out.clear();
  std::vector<double> row(nw);
  while (true) {
    for (size_t c = 0; c < nw; ++c) in >> row[c];
    if (!in) break;
    out.push_back(row);
  }
  return out.size() == count;
}

std::vector<std::vector<double>> answer(const ref::ScatteringOrdersSolver& solver,
                                        const std::vector<ReferenceQuery>& queries) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  // Every query is independent (radiance() is const): answered on all cores, in query order.
  std::vector<std::vector<double>> out(queries.size());
  ref::parallelFor(queries.size(), 0, [&](size_t i) {
    const ReferenceQuery& q = queries[i];
    out[i] = solver.radiance({q.altitude_m, q.sun_zenith_deg * kDeg, q.view_zenith_deg * kDeg,
                              q.view_azimuth_deg * kDeg}).radiance;
  });
  return out;
}

void writeCache(const std::filesystem::path& file, const std::vector<std::vector<double>>& rows) {
  std::filesystem::create_directories(file.parent_path());
  const std::filesystem::path tmp = file.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream o(tmp);
    o.precision(17);
    for (const auto& row : rows) {
      for (double v : row) o << v << " ";
      o << "\n";
    }
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace

std::vector<std::vector<double>> referenceRadiance(const ref::Atmosphere& atm,
                                                   const std::vector<ReferenceQuery>& queries,
                                                   const std::string& name) {
  const std::filesystem::path file = cacheFile(atm, queries, name);
  std::vector<std::vector<double>> out;
  if (readCache(file, queries.size(), atm.wavelengths_nm.size(), out)) return out;
  const ref::ScatteringOrdersSolver solver(atm, ref::OrdersOptions{});  // all orders, converged to 0.1%
  std::printf("reference: %d orders, precompute %.1f s, %zu queries\n", solver.report().orders,
              solver.report().precompute_seconds, queries.size());
  out = answer(solver, queries);
  writeCache(file, out);
  return out;
}

bool referenceCached(const ref::Atmosphere& atm, const std::vector<ReferenceQuery>& queries, const std::string& name) {
  std::vector<std::vector<double>> rows;
  return readCache(cacheFile(atm, queries, name), queries.size(), atm.wavelengths_nm.size(), rows);
}

size_t fillReferenceCache(const ref::Atmosphere& atm, const std::vector<NamedQueries>& sets) {
  std::unique_ptr<ref::ScatteringOrdersSolver> solver;
  size_t answered = 0;
  for (const NamedQueries& set : sets) {
    const std::filesystem::path file = cacheFile(atm, set.queries, set.name);
    std::vector<std::vector<double>> rows;
    if (readCache(file, set.queries.size(), atm.wavelengths_nm.size(), rows)) continue;
    if (!solver) solver = std::make_unique<ref::ScatteringOrdersSolver>(atm, ref::OrdersOptions{});
    writeCache(file, answer(*solver, set.queries));
    ++answered;
  }
  return answered;
}

}  // namespace sky::test
