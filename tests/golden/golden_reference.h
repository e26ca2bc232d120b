#pragma once
// A golden's error against the CPU reference at the moment it is accepted (the manifest's
// "reference" entry), by the case's `reference` kind:
//  sky:           the radiance of every third pixel in each direction against the converged orders solver (all orders, ground
//                 included; tests/support/reference_cache.h), relative error per pixel and
//                 channel where the reference is >= 1e-4 of its largest value, the sun's disc
//                 (3 radii) left out: median / p95 / max;
//  sky_single:    the same against order 1 by quadrature (luts/reference/single_scattering.h);
//  clouds_single: the cloud layer (L_c, T_c) against the single-scattering reference image
//                 (tests/support/cloud_layer_error.h): relative RMSE and T_c RMSE where the cloud
//                 is visible (T_c <= 0.95);
//  clouds_full:   the same against the path-traced all-orders image (64 paths per pixel), with
//                 the reference's own noise beside it.
#include <vector>

#include <nlohmann/json.hpp>

#include "golden_render.h"
#include "golden_set.h"

namespace sky::golden {

// Answers the reference queries of every `sky` case not yet in the reference cache, one solver
// per distinct atmosphere (referenceError would otherwise precompute one per case).
void prefillSkyReference(const std::vector<const GoldenCase*>& cases);

// {"metric": ..., values...}, or {"none": reason}.
nlohmann::json referenceError(const GoldenCase& c, const GoldenFrame& frame);

}  // namespace sky::golden
