// measure_distortion: how far a parameterisation is from the surface it maps — angle and area distortion
// per chart and over the mesh, and the flipped triangles.
#pragma once

#include "mesh/mesh.h"
#include "parameterize/parameterize.h"

namespace relievo {

/// Fills the measures of param->report (see ParameterizationReport): its charts' faces, area, flipped
/// and mean_angle_distortion, and the mesh-wide flipped_faces, angle and area distortions. Leaves the
/// charts' methods and the counters of how the charts were made as they are.
/// @pre  param->corner_uv and face_chart have #F entries, face_chart < chart_count,
///       report.charts has chart_count entries
void measure_distortion(const Mesh& mesh, Parameterization* param);

}  // namespace relievo
