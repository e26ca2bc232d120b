#pragma once
// The only way engine code reaches GL: the glad2 loader generated at build time.
#include <glad/gl.h>
