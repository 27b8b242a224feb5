#version 450 core
// Shaded colour and the ray parameter t of the nearest opaque surface, per pixel: the raycaster
// stops its rays there (fusion/render/mesh_hit.h is the CPU reference).
in vec3 worldPosition;
flat in vec3 normal;

uniform vec3 eye;
uniform vec3 forward;
uniform int orthographic;
uniform vec3 meshColour;
uniform vec2 meshShading;  // ambient, diffuse

layout(location = 0) out vec4 outColour;
layout(location = 1) out float outT;

void main() {
  vec3 rayDir = orthographic != 0 ? forward : normalize(worldPosition - eye);
  // Orthographic rays start on the view plane through the eye, perspective ones at the eye.
  outT = orthographic != 0 ? dot(worldPosition - eye, forward) : length(worldPosition - eye);
  float len = length(normal);
  float ndotl = len > 0.0 ? abs(dot(normal / len, rayDir)) : 1.0;
  outColour = vec4(min(meshColour * (meshShading.x + meshShading.y * ndotl), vec3(1.0)), 1.0);
}
