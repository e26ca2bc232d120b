#pragma once
// Reference images of a scene's cloud layer (luts/reference/cloud_scene.h: renderSceneClouds),
// cached on disk in the build tree like reference_cache.h: the key is an FNV-1a hash of every
// scene field the clouds depend on, the image options and a format version, so a change of any
// recomputes. The ctest fixture reference.cache_fill renders allCloudReferenceCases() first.
#include <string>

#include "reference/cloud_image.h"
#include "sky/scene.h"

namespace sky::test {

// Reads the cached image or renders (and caches) it; `rendered_now` says which.
ref::CloudImage cloudReferenceImage(const Scene& scene, const ref::CloudImageOptions& options,
                                    const std::string& name, bool* rendered_now = nullptr);

}  // namespace sky::test
