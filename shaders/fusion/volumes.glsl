// The fused scene's volumes: one 3D texture each (units 0 .. FUSION_VOLUMES - 1), their TF tables
// as the rows of one 2D texture, and a record per volume (fusion/render/fused_params.h).
// sampleVolumes() mixes the samples of the volumes in a mask at one world position by the rule
// of fusion/render/fused_job.h: A = 1 - prod(1 - a_i) (accumulated as a += (1 - a) a_i, which
// keeps tiny opacities), C = sum a_i c_i / sum a_i.
layout(binding = 0) uniform sampler3D volumeTex[FUSION_VOLUMES];  // LINEAR, CLAMP_TO_EDGE
layout(binding = FUSION_VOLUMES) uniform sampler2D tfTables;     // RGBA32F, row = volume

struct FusedVolumeRecord {
  mat4 worldToIndex;
  mat4 gradientToWorld;   // inverse transpose of the linear part (upper 3x3 used)
  ivec4 dims;
  vec4 valueMap;          // physical value = texel * x + y
  vec4 table;             // lo, (n - 1) / (hi - lo), n, row in tfTables
  vec4 sampling;          // weight, dt / opacity unit distance
};
layout(std430, binding = 4) readonly buffer FusedVolumes { FusedVolumeRecord V[]; };

struct SampleMix {
  float alpha;     // 1 - prod(1 - a_i)
  vec3 weighted;   // sum a_i c_i
  float total;     // sum a_i
};

float volumeValue(int i, vec3 p) {
  return reconstructTexel(volumeTex[i], V[i].dims.xyz, p) * V[i].valueMap.x + V[i].valueMap.y;
}

// Row tb.w of the table texture, read like every 1D table (tf/table_coordinate.glsl).
vec4 classifyVolume(int i, float value) {
  vec4 tb = V[i].table;
  int j;
  float f;
  tableCoordinate(value, tb.x, tb.y, tb.z, j, f);
  int row = int(tb.w);
  return mix(texelFetch(tfTables, ivec2(j, row), 0), texelFetch(tfTables, ivec2(j + 1, row), 0), f);
}

#ifdef SHADING
vec3 volumeGradientWorld(int i, vec3 p) {
  vec3 g = 0.5 * vec3(volumeValue(i, p + vec3(1, 0, 0)) - volumeValue(i, p - vec3(1, 0, 0)),
                      volumeValue(i, p + vec3(0, 1, 0)) - volumeValue(i, p - vec3(0, 1, 0)),
                      volumeValue(i, p + vec3(0, 0, 1)) - volumeValue(i, p - vec3(0, 0, 1)));
  return mat3(V[i].gradientToWorld) * g;
}
#endif

// Volume i's sample at world position pw added to the mix. i is a literal at every call, so
// each texture access names a fixed unit.
void addVolumeSample(int i, vec3 pw, vec3 rayDir, inout SampleMix m) {
  vec3 p = (V[i].worldToIndex * vec4(pw, 1.0)).xyz;
#if defined(FUSION_BRUTE_FORCE) || defined(FUSION_BOX_TEST)
  // The brute-force variant (and the A-buffer resolve, whose intervals come from rasterised
  // proxies) tests every volume's box at every sample.
  if (any(lessThan(p, vec3(-0.5))) || any(greaterThan(p, vec3(V[i].dims.xyz) - 0.5))) return;
#endif
  float value = volumeValue(i, p);
  if (isnan(value) || isinf(value)) return;  // the kernel touched a NaN/Inf voxel
  vec4 c = classifyVolume(i, value);
#ifdef OPACITY_PER_SAMPLE
  float a = correctOpacity(c.a, V[i].sampling.y);
#else
  float a = c.a;
#endif
  a *= V[i].sampling.x;
  if (!(a > 0.0)) return;
  vec3 rgb = c.rgb;
#ifdef SHADING
  rgb = shade(rgb, volumeGradientWorld(i, p), rayDir);
#endif
  m.alpha += (1.0 - m.alpha) * a;
  m.weighted += a * rgb;
  m.total += a;
}

// With a literal mask (the specialised cases of fused.comp.glsl) every test below folds to a
// constant once the compiler inlines the call, leaving exactly the region's volumes.
#define FUSION_SAMPLE(n) if ((mask & (1u << n)) != 0u) addVolumeSample(n, pw, rayDir, m);
SampleMix sampleVolumes(uint mask, vec3 pw, vec3 rayDir) {
  SampleMix m = SampleMix(0.0, vec3(0.0), 0.0);
  FUSION_SAMPLE(0)
#if FUSION_VOLUMES > 1
  FUSION_SAMPLE(1)
#endif
#if FUSION_VOLUMES > 2
  FUSION_SAMPLE(2)
#endif
#if FUSION_VOLUMES > 3
  FUSION_SAMPLE(3)
#endif
#if FUSION_VOLUMES > 4
  FUSION_SAMPLE(4)
#endif
#if FUSION_VOLUMES > 5
  FUSION_SAMPLE(5)
#endif
#if FUSION_VOLUMES > 6
  FUSION_SAMPLE(6)
#endif
#if FUSION_VOLUMES > 7
  FUSION_SAMPLE(7)
#endif
#if FUSION_VOLUMES > 8
  FUSION_SAMPLE(8)
#endif
#if FUSION_VOLUMES > 9
  FUSION_SAMPLE(9)
#endif
#if FUSION_VOLUMES > 10
  FUSION_SAMPLE(10)
#endif
#if FUSION_VOLUMES > 11
  FUSION_SAMPLE(11)
#endif
#if FUSION_VOLUMES > 12
  FUSION_SAMPLE(12)
#endif
#if FUSION_VOLUMES > 13
#error "fusion/render/fused_job.h kMaxFusedVolumes is 13"
#endif
  return m;
}
