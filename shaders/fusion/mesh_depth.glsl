// The opaque-mesh pass's result (fusion/render/mesh_pass.h): per pixel the ray parameter of the
// nearest surface (+inf where none) and its shaded colour. GL rows run bottom-up.
layout(binding = FUSION_VOLUMES + 1) uniform sampler2D meshColourTex;
layout(binding = FUSION_VOLUMES + 2) uniform sampler2D meshDepthTex;

ivec2 meshTexel(ivec2 px) { return ivec2(px.x, P.imageSize.y - 1 - px.y); }
float meshT(ivec2 px) { return texelFetch(meshDepthTex, meshTexel(px), 0).r; }
vec3 meshColour(ivec2 px) { return texelFetch(meshColourTex, meshTexel(px), 0).rgb; }
