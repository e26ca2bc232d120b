// Shared constants. Lengths in metres, angles in radians.
const float PI = 3.14159265358979;
