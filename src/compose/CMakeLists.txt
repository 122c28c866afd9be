# Stage 'compose': painter's-order placement of the stroke meshes, the combined height field, relief maps.
relievo_add_library(compose
  SOURCES compose.cpp bake.cpp relief_anisotropy.cpp
  DEPENDS relievo_relief relievo_canvas relievo_core glm::glm)
