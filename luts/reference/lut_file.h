#pragma once
// LUT files: a LutImage as a float EXR, one channel per value of a texel, through OpenImageIO
// (linked privately by sky_ref; the engine has its own writer, and the reference must not depend
// on the engine). Scanline y of the file is texel row y of the LUT (v = (y + 0.5) / height), the
// order the GPU texture is read back in, so file and texture compare texel by texel without a flip
// (image viewers show the LUT upside down). Written to a locked temporary beside the target and
// renamed into place, so a reader never sees a half-written file.
#include <string>
#include <utility>
#include <vector>

#include "transmittance_lut.h"

namespace sky::ref {

using LutAttributes = std::vector<std::pair<std::string, std::string>>;

// `channel_names` has one name per channel of `lut`; `attributes` become string metadata
// ("sky:" is prefixed to each key). Written through sky/model/output_file.h: a path that cannot
// be written throws std::invalid_argument naming it; an inconsistent LUT std::runtime_error.
void writeLutExr(const std::string& path, const LutImage& lut, const std::vector<std::string>& channel_names,
                 const LutAttributes& attributes = {});
// Reads the named channels, in the order given (EXR stores channels sorted by name, so the
// file's order is not the writer's); float widened to double. Throws if a channel is missing.
LutImage readLutExr(const std::string& path, const std::vector<std::string>& channel_names);

// "680nm", "550nm", ... for the wavelengths of an atmosphere (%g formatting).
std::vector<std::string> wavelengthChannelNames(const std::vector<double>& wavelengths_nm,
                                                const std::string& prefix = "");

}  // namespace sky::ref
