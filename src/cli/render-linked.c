/* Marks a program linked with the renderer (librender.a): bendrig-render (see cmd.h). */
#include "cmd.h"

const int cmd_renderer_linked = 1;
