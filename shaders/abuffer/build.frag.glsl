#version 450 core
// A-buffer build (fusion/abuffer/abuffer_build.h): every rasterised fragment of a translucent
// mesh, shaded, or of a volume's proxy box, is appended to its pixel's list. A proxy fragment
// stores the exact entry or exit parameter of the pixel's ray through the box (the CPU
// reference's analytic one), not the rasterised depth. PROXY selects the proxy variant.
#include "fusion/params.glsl"
#include "common/ray_box.glsl"
#include "raycast/camera.glsl"
#include "abuffer/fragments.glsl"

in vec3 worldPosition;
flat in vec3 normal;

uniform uint object;
#ifdef PROXY
uniform mat4 proxyWorldToIndex;
uniform vec3 proxyLo, proxyHi;  // the proxy box in index space (fusion/abuffer/proxy_boxes.h)
#else
uniform vec4 meshColour;   // rgb, opacity
uniform vec2 meshShading;  // ambient, diffuse
#endif

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  px.y = P.imageSize.y - 1 - px.y;
  vec3 o, d;
  cameraRay(px, o, d);
  // Orthographic rays start on the view plane through the eye, perspective ones at the eye.
  float t = P.march.w > 0.5 ? dot(worldPosition - P.eye.xyz, d) : length(worldPosition - o);
#ifdef PROXY
  vec3 oi = (proxyWorldToIndex * vec4(o, 1.0)).xyz;
  vec3 di = (proxyWorldToIndex * vec4(d, 0.0)).xyz;
  vec2 span = intersectBox(oi, di, proxyLo, proxyHi);
  uint primitive;
  if (span.y >= span.x) {
    // The nearer of the two analytic crossings is the one this face stands for.
    primitive = abs(t - span.x) <= abs(t - span.y) ? kProxyEntry : kProxyExit;
    t = primitive == kProxyEntry ? span.x : span.y;
  } else {
    // The pixel centre grazes the box (float): keep the rasterised crossing.
    primitive = gl_FrontFacing ? kProxyEntry : kProxyExit;
  }
  vec4 rgba = vec4(0.0);
#else
  uint primitive = uint(gl_PrimitiveID);
  float len = length(normal);
  float ndotl = len > 0.0 ? abs(dot(normal / len, d)) : 1.0;
  vec4 rgba = vec4(min(meshColour.rgb * (meshShading.x + meshShading.y * ndotl), vec3(1.0)),
                   meshColour.a);
#endif
  imageAtomicAdd(countImage, px, 1u);
  uint index = atomicAdd(allocated, 1u);
  if (index >= capacity) return;  // counted; the renderer grows the pool and rebuilds
  uint next = imageAtomicExchange(headImage, px, index);
  F[index] = Fragment(t, object, primitive, next, rgba);
}
