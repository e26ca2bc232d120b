#pragma once
// Texture units and uniform-block bindings shared by all passes (shaders/common/bindings.glsl).
namespace sky::binding {
inline constexpr unsigned kBlockAtmosphere = 0, kBlockView = 1, kBlockPost = 2, kBlockClouds = 3;
inline constexpr unsigned kUnitTransmittance = 0, kUnitMultipleScattering = 1, kUnitSkyView = 2,
                          kUnitIrradiance = 3, kUnitAerialPerspective = 4, kUnitDepth = 5, kUnitPreviousOrder = 6,
                          kUnitRadiance = 7, kUnitAerialTransmittance = 8, kUnitSceneColor = 9;
inline constexpr unsigned kUnitCloudBase = 10, kUnitCloudDetail = 11, kUnitCloudCurl = 12, kUnitCloudWeather = 13,
                          kUnitCloudLayer = 14, kUnitCloudDistance = 15, kUnitCloudShadowDepth = 16,
                          kUnitCloudShadowRange = 17;
inline constexpr unsigned kUnitSunTransmittance = 18;
}  // namespace sky::binding
