// Texture units and uniform-block bindings shared by all passes (engine/src/frame/bindings.h).
#define BLOCK_ATMOSPHERE 0
#define BLOCK_VIEW 1
#define BLOCK_POST 2
#define UNIT_TRANSMITTANCE 0
#define UNIT_MULTIPLE_SCATTERING 1
#define UNIT_SKY_VIEW 2
#define UNIT_IRRADIANCE 3
#define UNIT_AERIAL_PERSPECTIVE 4
#define UNIT_DEPTH 5
#define UNIT_PREVIOUS_ORDER 6
#define UNIT_AERIAL_TRANSMITTANCE 8
#define UNIT_SCENE_COLOR 9
#define UNIT_RADIANCE 7
