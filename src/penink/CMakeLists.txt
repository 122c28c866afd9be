# Stage 'penink': pen-and-ink drawings after Winkenbach & Salesin (1996).

# The outlines of the planar map by edge type (o1–o4) and the cast shadows (shadow mask, stroke clipping).
relievo_add_library(penink_lines
  SOURCES depth_raster.cpp planar_edges.cpp creases.cpp outline_paths.cpp outlines.cpp shadow_map.cpp
  DEPENDS relievo_vector relievo_canvas relievo_mesh relievo_core glm::glm)

# The hatching: the parameter domain, target tone, stretching factor, controlled-density line layout
# (stepping, fillers), stroke paths traced on the surface and clipped against the G-buffer, ink marks and
# stroke textures.
relievo_add_library(penink
  SOURCES domain.cpp tone.cpp stretching.cpp line_layout.cpp trace.cpp ink.cpp passes.cpp penink.cpp
  DEPENDS relievo_penink_lines relievo_parameterize relievo_vector relievo_pipeline relievo_canvas relievo_mesh
          relievo_core glm::glm)
