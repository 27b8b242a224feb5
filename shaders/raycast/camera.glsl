// The ray through the centre of pixel px (row 0 at the top), as data/camera.cpp cameraRay().
void cameraRay(ivec2 px, out vec3 origin, out vec3 dir) {
  float u = (float(px.x) + 0.5) / float(P.imageSize.x) - 0.5;
  float v = 0.5 - (float(px.y) + 0.5) / float(P.imageSize.y);
  if (P.march.w > 0.5) {
    origin = P.eye.xyz + P.camRight.xyz * u + P.camUp.xyz * v;
    dir = P.camForward.xyz;
  } else {
    origin = P.eye.xyz;
    dir = normalize(P.camForward.xyz + P.camRight.xyz * u + P.camUp.xyz * v);
  }
}
