# Renames the generated glad2 loader's global symbols (glad_gl*, GLAD_GL_*, gladLoadGL*) to
# sky_glad_gl*, SKY_GLAD_GL_*, skyGladLoadGL*: the engine's loader is its own, and a host linking
# the static engine beside a glad loader of its own gets no duplicate symbols.
# cmake -DFILES=a|b -P prefix_glad.cmake
string(REPLACE "|" ";" FILES "${FILES}")
foreach(f ${FILES})
  file(READ ${f} text)
  string(REGEX REPLACE "([^A-Za-z0-9_])glad_gl" "\\1sky_glad_gl" text "${text}")
  string(REGEX REPLACE "([^A-Za-z0-9_])GLAD_GL_" "\\1SKY_GLAD_GL_" text "${text}")
  string(REGEX REPLACE "([^A-Za-z0-9_])gladLoadGL" "\\1skyGladLoadGL" text "${text}")
  file(WRITE ${f} "${text}")
endforeach()
