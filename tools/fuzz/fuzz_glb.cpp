// Fuzz target: the GLB reader (load_mesh on a .glb file).
#include "fuzz_model.h"

RELIEVO_MODEL_FUZZ_TARGET("glb")
