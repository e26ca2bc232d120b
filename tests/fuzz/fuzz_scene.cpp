// libFuzzer harness: the scene reader (sky::sceneFromJson, then validateScene as sky-render does)
// on any bytes. It may accept the text (then writing and reading it back gives the same scene) or
// reject it with std::invalid_argument of one line without library text; anything else (another
// exception, a crash, a sanitizer report, a hang) is a finding.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fuzz_check.h"
#include "sky/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  sky::Scene scene;
  try {
    scene = sky::sceneFromJson(text, "fuzz.json");
    sky::validateScene(scene);
  } catch (const std::invalid_argument& e) {
    sky::fuzz::checkMessage(e.what(), text);
    return 0;
  }
  const std::string written = sky::sceneToJson(scene);
  const sky::Scene back = sky::sceneFromJson(written, "round trip");
  sky::fuzz::require(sky::sceneToJson(back) == written, "a scene read back differs from the one written");
  return 0;
}
