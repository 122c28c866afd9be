// Fuzz target: the PLY reader (load_mesh on a .ply file).
#include "fuzz_model.h"

RELIEVO_MODEL_FUZZ_TARGET("ply")
