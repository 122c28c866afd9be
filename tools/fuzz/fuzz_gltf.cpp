// Fuzz target: the GLTF reader (load_mesh on a .gltf file).
#include "fuzz_model.h"

RELIEVO_MODEL_FUZZ_TARGET("gltf")
