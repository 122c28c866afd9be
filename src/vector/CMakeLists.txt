# Stage 'vector': resolution-independent line drawings shared by the line families: stroke paths and
# their ink outlines, the SVG writer and the anti-aliased polygon rasterizer.
relievo_add_library(vector
  SOURCES drawing.cpp svg_writer.cpp polygon_raster.cpp plotter.cpp
  DEPENDS relievo_core glm::glm)
