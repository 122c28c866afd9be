// Fuzz target: the OFF reader (load_mesh on a .off file).
#include "fuzz_model.h"

RELIEVO_MODEL_FUZZ_TARGET("off")
