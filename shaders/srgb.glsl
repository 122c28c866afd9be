// The sRGB transfer function, exactly as src/compose/srgb.h writes it: every image Relievo writes is
// sRGB-encoded, every computation happens on linear values. Included with #include "srgb.glsl".

vec3 srgb_encode(vec3 linear) {
  vec3 c = clamp(linear, 0.0, 1.0);
  return mix(1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, 12.92 * c, lessThanEqual(c, vec3(0.0031308)));
}

vec3 srgb_decode(vec3 encoded) {
  vec3 s = clamp(encoded, 0.0, 1.0);
  return mix(pow((s + 0.055) / 1.055, vec3(2.4)), s / 12.92, lessThanEqual(s, vec3(0.04045)));
}
