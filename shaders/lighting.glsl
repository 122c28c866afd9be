// Point-light shading shared by the relief (per fragment) and stroke-mesh (per vertex, Gouraud) shaders:
// Lambert + Blinn-Phong with a material, the same maths as the CPU preview (src/render/shading.h).
// Included with #include "lighting.glsl" (expanded by the viewer's shader loader).

struct Material {
  float ambient;    // constant term, fraction of albedo
  float diffuse;    // Lambert weight
  float specular;   // Blinn-Phong weight
  float shininess;  // Blinn-Phong exponent
  float metallic;   // 0: white highlights, 1: highlights tinted by the albedo
};

// albedo: linear RGB; n, l, v: unit normal, direction to the light and to the eye; lit: 1 lit, 0 in shadow.
vec3 shade_point(vec3 albedo, vec3 n, vec3 l, vec3 v, float lit, Material m) {
  float n_dot_l = max(dot(n, l), 0.0);
  vec3 h = normalize(l + v);
  float highlight = n_dot_l > 0.0 ? pow(max(dot(n, h), 0.0), m.shininess) : 0.0;
  vec3 highlight_color = mix(vec3(1.0), albedo, m.metallic);
  return albedo * (m.ambient + m.diffuse * n_dot_l * lit) + m.specular * highlight * lit * highlight_color;
}
