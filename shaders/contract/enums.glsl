// Enumerations the C++ side writes into blocks and the shaders branch on.
#ifndef SKY_CONTRACT_ENUMS
#define SKY_CONTRACT_ENUMS

// AtmosphereBlock.components[i].kind.x: the density profile.
const int PROFILE_CONSTANT = 0;
const int PROFILE_EXPONENTIAL = 1;
const int PROFILE_LAYERS = 2;
// AtmosphereBlock.components[i].kind.y: the phase function.
const int PHASE_UNIFORM = 0;
const int PHASE_RAYLEIGH = 1;
const int PHASE_HG = 2;
const int PHASE_CORNETTE_SHANKS = 3;
const int PHASE_TWO_LOBE_HG = 4;
// CloudBlock.steps.w: the droplets' phase function.
const int CLOUD_PHASE_TWO_LOBE_HG = 0;
const int CLOUD_PHASE_DROPLET = 1;

#endif
