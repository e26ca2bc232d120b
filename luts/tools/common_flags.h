#pragma once
// Flags shared by the atmosphere subcommands (radiance, irradiance): which atmosphere, at which
// wavelengths, under which sun, and how the orders solver runs.
#include <string>
#include <vector>

#include "args.h"
#include "reference/atmosphere.h"
#include "reference/scattering_orders.h"

namespace sky::ref::tools {

void addAtmosphereFlags(ArgParser& p);
void addOrdersFlags(ArgParser& p);
// Loads --preset NAME or --atmosphere FILE at --wavelengths (UsageError on bad input).
Atmosphere atmosphereFromFlags(const ArgParser& p);
// --orders N|all, --threads, --progress/--quiet into solver options.
OrdersOptions ordersFromFlags(const ArgParser& p);
// -1 for "all".
int ordersFlag(const ArgParser& p);
double degrees(double deg);

}  // namespace sky::ref::tools
