#pragma once
// Texture readback into CPU images, rows top to bottom (GL's run bottom to top).
#include "gl/gl.h"
#include "sky/image.h"

namespace sky {

// The x, y, width, height region of level 0 of a 2D texture, its first `channels` channels as
// floats. Needs a pack state of alignment 1 and no pack buffer (gl::StateGuard's defaults).
Image readTextureRegion(GLuint texture, int x, int y, int width, int height, int channels);

}  // namespace sky
