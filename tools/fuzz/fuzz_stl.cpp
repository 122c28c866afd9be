// Fuzz target: the STL reader (load_mesh on a .stl file).
#include "fuzz_model.h"

RELIEVO_MODEL_FUZZ_TARGET("stl")
