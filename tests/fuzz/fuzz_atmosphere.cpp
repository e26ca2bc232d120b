// libFuzzer harness: the atmosphere reader (sky::model::atmosphereFromJsonText) on any bytes, at
// the GPU's three channel wavelengths. Accepted atmospheres pass validateAtmosphere and read back
// from atmosphereToJson unchanged; rejected ones throw std::invalid_argument of one line without
// library text. Anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fuzz_check.h"
#include "sky/model/atmosphere_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::vector<double> wl = {680, 550, 440};
  sky::model::Atmosphere a;
  try {
    a = sky::model::atmosphereFromJsonText(text, wl, "fuzz.json");
  } catch (const std::invalid_argument& e) {
    sky::fuzz::checkMessage(e.what(), text);
    return 0;
  }
  sky::model::validateAtmosphere(a);
  const nlohmann::json written = sky::model::atmosphereToJson(a);
  const sky::model::Atmosphere back = sky::model::atmosphereFromJson(written, wl);
  sky::fuzz::require(sky::model::atmosphereToJson(back) == written, "an atmosphere read back differs");
  return 0;
}
