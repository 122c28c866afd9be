relievo_add_library(mesh
  SOURCES mesh.cpp
  DEPENDS relievo_core glm::glm)
