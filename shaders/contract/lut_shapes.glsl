// Fixed shapes of LUTs that the C++ driver allocates and the GLSL fills: the one list both
// languages compile (contract.h, shaders/atmosphere/ms_directions.glsl).
#ifndef SKY_CONTRACT_LUT_SHAPES
#define SKY_CONTRACT_LUT_SHAPES

// directional_ms_lut: Gauss-Legendre panels (8 nodes each) per side of the horizon in cos(theta):
// order 1 (whose field in the planet's shadow is concentrated in a narrow band at the horizon)
// gets two, higher orders one.
const int COSINE_PANELS = 2;
const int HIGHER_PANELS = 1;

// The Mie table (multiple_scattering_mie_lut): view directions MIE_TABLE_COS x MIE_TABLE_PHI per
// (h, mu_s) texel, one layer each; at most MIE_TABLE_MODES azimuthal Fourier modes of the field.
const int MIE_TABLE_COS = 24;
const int MIE_TABLE_PHI = 16;
const int MIE_TABLE_MODES = 12;
const int MIE_TABLE_LAYERS = 384;  // MIE_TABLE_COS * MIE_TABLE_PHI

#endif
