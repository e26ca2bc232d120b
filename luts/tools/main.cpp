// sky-ref: the command-line face of the CPU reference. A table of subcommands; adding one is one
// line here and one file implementing it.
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "args.h"
#include "commands.h"

namespace {

using Command = int (*)(int, char**);

struct Subcommand {
  const char* name;
  const char* summary;
  Command run;  // nullptr: announced, coming with a later issue
};

const Subcommand kSubcommands[] = {
    {"radiance", "sky radiance (W m^-2 sr^-1 nm^-1) in given directions, by scattering orders or path tracing",
     sky::ref::tools::runRadianceCommand},
    {"irradiance", "direct and diffuse irradiance (W m^-2 nm^-1) on a horizontal plane",
     sky::ref::tools::runIrradianceCommand},
    {"slab", "plane-parallel slab / semi-infinite medium by Monte Carlo (reflectance, transmittance)",
     sky::ref::tools::runSlabCommand},
    {"lut", "bake a runtime LUT (or all) at its texel centres into float EXR", sky::ref::tools::runLutCommand},
    {"image", "reference image of a scene's cloud layer (L_c, T_c and standard errors) as float EXR",
     sky::ref::tools::runImageCommand},
    {"strategies", "every participating-media strategy on the comparison scenes: error against time (CSV, plots)",
     sky::ref::tools::runStrategiesCommand},
    {"colour", "the colour reference: CIE 1931 XYZ from 48 wavelengths and the channel samples, for fixed views",
     sky::ref::tools::runColourCommand},
};

void printHelp() {
  std::cout << "usage: sky-ref SUBCOMMAND [flags]   (sky-ref SUBCOMMAND --help for its flags)\n\n"
               "The double-precision CPU reference of the sky engine. Output is CSV with a header\n"
               "line, to stdout unless --out FILE; progress goes to stderr. Bad input exits with\n"
               "status 2 and a message naming the flag and its allowed range.\n\nsubcommands:\n";
  for (const auto& s : kSubcommands) {
    std::string name = "  " + std::string(s.name);
    name.resize(14, ' ');
    std::cout << name << s.summary << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
      !std::strcmp(argv[1], "help")) {
    printHelp();
    return argc < 2 ? 2 : 0;
  }
  for (const auto& s : kSubcommands) {
    if (std::strcmp(argv[1], s.name) != 0) continue;
    if (!s.run) {
      std::cerr << "sky-ref: subcommand '" << s.name << "' is announced but not available yet\n";
      return 2;
    }
    // Exit 2 for bad input (std::invalid_argument: flags, files, fields, paths), 1 otherwise.
    return sky::cli::runTool(std::string("sky-ref ") + s.name, s.run, argc - 1, argv + 1);
  }
  std::cerr << "sky-ref: unknown subcommand '" << argv[1] << "' (allowed:";
  for (const auto& s : kSubcommands) std::cerr << " " << s.name;
  std::cerr << "; see sky-ref --help)\n";
  return 2;
}
