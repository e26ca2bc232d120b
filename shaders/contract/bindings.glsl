// Binding points, texture and image units, and compute work-group sizes of every pass: the one
// list both languages compile (prelude.glsl). Plain constants: GLSL 4.40+ takes them in layout
// qualifiers.
#ifndef SKY_CONTRACT_BINDINGS
#define SKY_CONTRACT_BINDINGS

// Uniform blocks. BLOCK_PASS carries the parameters of the pass that is running
// (contract/passes/<pass>.glsl); BLOCK_CLOUD_SAMPLING the cloud march's per-frame sampling.
const int BLOCK_ATMOSPHERE = 0;
const int BLOCK_VIEW = 1;
const int BLOCK_POST = 2;
const int BLOCK_CLOUDS = 3;
const int BLOCK_PASS = 4;
const int BLOCK_CLOUD_SAMPLING = 5;
const int BLOCK_COUNT = 6;

// Texture units sampled by the passes.
const int UNIT_TRANSMITTANCE = 0;
const int UNIT_MULTIPLE_SCATTERING = 1;
const int UNIT_SKY_VIEW = 2;
const int UNIT_IRRADIANCE = 3;
const int UNIT_AERIAL_PERSPECTIVE = 4;
const int UNIT_DEPTH = 5;
const int UNIT_PREVIOUS_ORDER = 6;
const int UNIT_RADIANCE = 7;
const int UNIT_AERIAL_TRANSMITTANCE = 8;
const int UNIT_SCENE_COLOR = 9;
const int UNIT_CLOUD_BASE = 10;
const int UNIT_CLOUD_DETAIL = 11;
const int UNIT_CLOUD_CURL = 12;
const int UNIT_CLOUD_WEATHER = 13;
const int UNIT_CLOUD_LAYER = 14;
const int UNIT_CLOUD_DISTANCE = 15;
const int UNIT_CLOUD_SHADOW_DEPTH = 16;
const int UNIT_CLOUD_SHADOW_RANGE = 17;
const int UNIT_CLOUD_BLUE_NOISE = 18;
const int UNIT_CLOUD_FRESH_LAYER = 19;
const int UNIT_CLOUD_FRESH_DISTANCE = 20;
const int UNIT_CLOUD_HISTORY_LAYER = 21;
const int UNIT_CLOUD_HISTORY_AUX = 22;
const int UNIT_SUN_TRANSMITTANCE = 23;
const int UNIT_MULTIPLE_SCATTERING_MIE = 24;
const int UNIT_MS_MIE_KERNEL = 25;
const int UNIT_PREVIOUS_MIE_ORDER = 26;
const int UNIT_COUNT = 27;

// Image units written (and, for the orders, read) by the compute passes.
const int IMAGE_OUT_0 = 0;
const int IMAGE_OUT_1 = 1;
const int IMAGE_IN_2 = 2;
const int IMAGE_OUT_3 = 3;
const int IMAGE_OUT_4 = 4;
const int IMAGE_COUNT = 5;

// Work-group side of the 2D (and, z = 1 or the side, 3D) compute passes.
const int GROUP_SIZE_2D = 8;
const int GROUP_SIZE_3D = 4;

#endif
