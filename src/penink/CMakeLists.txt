# Stage 'penink': pen-and-ink drawings after Winkenbach & Salesin (1996).

# The outlines of the planar map by edge type (o1–o4) and the cast shadows (shadow mask, stroke clipping).
relievo_add_library(penink_lines
  SOURCES depth_raster.cpp planar_edges.cpp creases.cpp outline_paths.cpp outlines.cpp shadow_map.cpp
  DEPENDS relievo_vector relievo_canvas relievo_mesh relievo_core glm::glm)
