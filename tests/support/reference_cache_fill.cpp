// ctest fixture reference.cache_fill: answers every reference query set of the GL tests and
// sky-bench with one solver precompute, and renders every cloud reference image, into the cache
// they read.
#include <cstdio>

#include "cloud_reference_cache.h"
#include "cloud_reference_scenes.h"

#include "sky/model/atmosphere_file.h"
#include "reference_queries.h"

int main() {
  try {
    const sky::ref::Atmosphere earth = sky::ref::loadPreset("earth", {680.0, 550.0, 440.0});
    const auto sets = sky::test::allReferenceQuerySets(earth);
    const size_t answered = sky::test::fillReferenceCache(earth, sets);
    std::printf("reference cache: %zu query sets, %zu answered now, the rest cached\n", sets.size(), answered);
    for (const sky::test::CloudReferenceCase& c : sky::test::allCloudReferenceCases()) {
      bool now = false;
      const sky::ref::CloudImage img = sky::test::cloudReferenceImage(c.scene, c.options, c.name, &now);
      std::printf("cloud reference %s: %dx%d, %s (%.1f s)\n", c.name.c_str(), img.width, img.height,
                  now ? "rendered now" : "cached", img.seconds);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "reference cache fill: %s\n", e.what());
    return 1;
  }
}
