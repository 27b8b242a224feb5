// Neighbourhood meta-data (classify/nmd.h): one 8-bit channel per material, fetched and
// interpolated by hand between block centres exactly as NmdVolume::sample does (samplers may
// filter 8-bit textures with low-precision weights). Spatial conditions read nmdTex; boundary-
// aware reconstruction reads its support volumes, on the same kind of grid, through nmdSample.
// Included at the top level (the assembler includes a file once, even inside #if).
layout(binding = 3) uniform sampler3D nmdTex;  // R8, RG8 or RGBA8; NEAREST, fetched by texelFetch

vec4 nmdSample(sampler3D tex, vec3 index) {
  vec3 u = clamp((index - P.nmdMap.y) * P.nmdMap.x, vec3(0.0), vec3(P.nmdDims.xyz - 1));
  ivec3 i0 = min(ivec3(floor(u)), P.nmdDims.xyz - 1);
  ivec3 i1 = min(i0 + 1, P.nmdDims.xyz - 1);
  vec3 f = u - vec3(i0);
  vec4 x00 = mix(texelFetch(tex, i0, 0), texelFetch(tex, ivec3(i1.x, i0.y, i0.z), 0), f.x);
  vec4 x10 = mix(texelFetch(tex, ivec3(i0.x, i1.y, i0.z), 0),
                 texelFetch(tex, ivec3(i1.x, i1.y, i0.z), 0), f.x);
  vec4 x01 = mix(texelFetch(tex, ivec3(i0.x, i0.y, i1.z), 0),
                 texelFetch(tex, ivec3(i1.x, i0.y, i1.z), 0), f.x);
  vec4 x11 = mix(texelFetch(tex, ivec3(i0.x, i1.y, i1.z), 0), texelFetch(tex, i1, 0), f.x);
  return mix(mix(x00, x10, f.y), mix(x01, x11, f.y), f.z);
}

vec4 nmdAt(vec3 index) { return nmdSample(nmdTex, index); }
