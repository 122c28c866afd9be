#include "export/engraving.h"

#include "compose/bake.h"
#include "core/png.h"
#include "export/relief_glb.h"
#include "render/preview.h"

namespace relievo {

namespace {

nlohmann::json solid_json(const SolidMesh& solid, const GlbReport& written) {
  return {{"vertices", solid.positions.size()},      {"triangles", solid.triangles.size()},
          {"cells", {solid.cells_x, solid.cells_y}}, {"volume_mm3", signed_volume(solid) * 1e9},
          {"closed", is_closed_manifold(solid)},     {"bytes", written.bytes}};
}

}  // namespace

EngravingFiles write_engraving(const std::filesystem::path& folder, std::vector<StrokeMesh>&& ridges,
                               CanvasSize canvas, const EngravingParams& params, StageTimer& timer) {
  const glm::vec3 plate_color = params.material.tint;
  timer.begin("engrave_compose");
  ComposeParams compose_params;
  compose_params.pile = false;  // every ridge stands on the plate; crossings take the higher one
  compose_params.canvas_color = plate_color;
  const Relief relief = compose(std::move(ridges), canvas, compose_params);
  timer.begin("engrave_bake");
  const ReliefMaps maps = bake(relief);
  timer.begin("engrave_preview");
  PreviewParams preview_params;
  preview_params.light = light_from_offset(params.light_offset, maps.aspect);
  const Preview preview = render_preview(maps, params.material.shading, preview_params);
  timer.begin("engrave_maps");
  EngravingFiles files;
  write_png16(folder / "height.png", maps.height);
  write_png(folder / "normal.png", maps.normal);
  write_png(folder / "preview.png", preview.image);
  files.names = {"height.png", "normal.png", "preview.png"};
  timer.begin("relief_glb");
  const ReliefGlbReport glb =
      write_relief_glb(folder / "relief.glb", relief, params.material, nullptr, {}, plate_color);
  files.names.push_back("relief.glb");
  nlohmann::json& report = files.report;
  if (params.solid) {
    timer.begin("solid_glb");
    const SolidMesh solid = relief_solid(relief.height, relief.aspect, params.solid_params);
    report["solid"] = solid_json(solid, write_solid_glb(folder / "relief_solid.glb", solid, params.material));
    files.names.push_back("relief_solid.glb");
  }
  timer.end();
  report["height"] = {{"max", relief.report.height_max}, {"mean", relief.report.height_mean}};
  report["maps"] = {{"width", maps.report.width},
                    {"height", maps.report.height},
                    {"height_scale", maps.height_scale},
                    {"pixel_size", maps.cell}};
  const glm::vec3 light = preview_params.light;
  report["preview"] = {{"light_position", {light.x, light.y, light.z}},
                       {"shadowed_pixels", preview.report.shadowed_pixels}};
  report["relief_glb"] = {{"vertices", glb.vertices}, {"triangles", glb.triangles}, {"bytes", glb.bytes}};
  return files;
}

}  // namespace relievo
