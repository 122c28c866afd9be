# Stage 'penink': pen-and-ink rendering of parameterised surfaces (Winkenbach & Salesin 1996): the
# parameter domain, target tone, stretching factor, controlled-density line layout (stepping, fillers),
# stroke paths traced on the surface and clipped against the G-buffer, ink marks and stroke textures.
relievo_add_library(penink
  SOURCES domain.cpp tone.cpp stretching.cpp line_layout.cpp trace.cpp ink.cpp passes.cpp penink.cpp
  DEPENDS relievo_vector relievo_pipeline relievo_canvas relievo_mesh relievo_core glm::glm)
