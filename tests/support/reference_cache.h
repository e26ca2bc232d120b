#pragma once
// Reference sky radiance for GL tests: the CPU reference's successive-orders solver (all orders,
// converged to 0.1%), answered for a list of queries and cached on disk in the build tree, so the
// second backend's test process (and a rerun) reuses the 30 s precomputation. The cache key is an
// FNV-1a hash of the atmosphere (as JSON), the solver options and the queries.
#include <string>
#include <vector>

#include "reference/atmosphere.h"

namespace sky::test {

struct ReferenceQuery {
  double altitude_m, sun_zenith_deg, view_zenith_deg, view_azimuth_deg;
};

// radiance[i] holds one value per wavelength of `atm` for query i.
std::vector<std::vector<double>> referenceRadiance(const ref::Atmosphere& atm,
                                                   const std::vector<ReferenceQuery>& queries,
                                                   const std::string& name);

// Whether the cache holds the answer (referenceRadiance would then only read it).
bool referenceCached(const ref::Atmosphere& atm, const std::vector<ReferenceQuery>& queries, const std::string& name);

struct NamedQueries;  // reference_queries.h
// Answers every set not yet cached with one shared solver; returns how many it answered.
size_t fillReferenceCache(const ref::Atmosphere& atm, const std::vector<NamedQueries>& sets);

}  // namespace sky::test
