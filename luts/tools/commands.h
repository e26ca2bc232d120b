#pragma once
// Subcommands of sky-ref. Each takes the arguments after the subcommand name (argv[0] is the
// subcommand) and returns the process exit status; each has its flag table in a function of its
// own (make*Flags), which the flag fuzzer (tests/fuzz) parses too.
#include <memory>

#include "args.h"

namespace sky::ref::tools {

std::unique_ptr<ArgParser> makeRadianceFlags();
std::unique_ptr<ArgParser> makeIrradianceFlags();
std::unique_ptr<ArgParser> makeSlabFlags();
std::unique_ptr<ArgParser> makeLutFlags();
std::unique_ptr<ArgParser> makeImageFlags();
std::unique_ptr<ArgParser> makeColourFlags();

// sky-ref radiance: sky radiance in one or many directions (radiance_command.cpp).
int runRadianceCommand(int argc, char** argv);
// sky-ref irradiance: direct and diffuse irradiance on a horizontal plane (irradiance_command.cpp).
int runIrradianceCommand(int argc, char** argv);
// sky-ref slab: plane-parallel slab / semi-infinite medium by the path tracer (slab_command.cpp).
int runSlabCommand(int argc, char** argv);
// sky-ref lut: bake a runtime LUT (or all of them) at the GPU's texel centres (lut_command.cpp).
int runLutCommand(int argc, char** argv);
// sky-ref image: reference image of a scene's cloud layer (image_command.cpp).
int runImageCommand(int argc, char** argv);
// sky-ref strategies: the participating-media strategies side by side (strategies_command.cpp).
int runStrategiesCommand(int argc, char** argv);
// sky-ref colour: the colour reference (CIE XYZ at 48 wavelengths and the channel samples; colour_command.cpp).
int runColourCommand(int argc, char** argv);

}  // namespace sky::ref::tools
