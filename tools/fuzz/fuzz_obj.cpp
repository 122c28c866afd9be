// Fuzz target: the OBJ reader (load_mesh on a .obj file).
#include "fuzz_model.h"

RELIEVO_MODEL_FUZZ_TARGET("obj")
