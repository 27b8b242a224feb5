#version 450 core
// The opaque-mesh pass (fusion/render/mesh_pass.h): world-space triangles, expanded so that each
// vertex carries its face normal (flat shading, as the CPU reference's Moller-Trumbore hit).
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 faceNormal;

uniform mat4 viewProjection;  // matches data/camera.cpp cameraRay() at pixel centres

out vec3 worldPosition;
flat out vec3 normal;

void main() {
  worldPosition = position;
  normal = faceNormal;
  gl_Position = viewProjection * vec4(position, 1.0);
}
