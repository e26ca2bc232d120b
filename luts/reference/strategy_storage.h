#pragma once
// The storage strategies of the theory on one cloud (docs/strategies.md): the demo cloud's 2 km
// column (strategy_scenes.h) as the procedural field it is defined by (noise volumes + weather
// map, "combined" storage), as trilinear grids and as fitted point sets at several
// resolutions. Each row: memory, the cost of one density evaluation (ns, one thread, random
// points of the column), the density difference from the procedural field at those points
// (RMS relative to the mean density, and the largest absolute difference), and the optical
// depth difference along random rays through the column (RMS relative to the mean optical
// depth; exact quadrature on both).
#include <string>
#include <vector>

#include "strategy_scenes.h"

namespace sky::ref::strategy {

struct StorageRow {
  std::string representation, parameter;
  size_t memory_bytes = 0;
  double build_seconds = 0;
  double eval_ns = 0;
  double rho_rms_rel = 0, rho_max_abs = 0;
  double tau_rms_rel = 0, transmittance_rms = 0;
  long points = 0, rays = 0;
};

std::vector<StorageRow> compareStorage(const CloudSceneSpec& spec, const std::vector<double>& grid_texels_m,
                                       const std::vector<double>& point_spacings_m, long points, long rays,
                                       bool progress);

std::string storageCsvHeader();
std::string storageCsvLine(const StorageRow& r);

}  // namespace sky::ref::strategy
