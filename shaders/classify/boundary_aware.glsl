// Boundary-aware reconstruction: classify/boundary_aware.h is the same algorithm in double, and
// docs/boundary-aware.md gives the formulas. BA_FEATURES features (1..8); BA_WIDE_TENT selects
// the tent over the Gaussian as the wide kernel, BA_FOOTPRINT_4 its 4^3 footprint over 3^3. Row f of featureTex is feature f's visual
// table (its own widgets, opacity not corrected) over the function's table domain (P.tfRange).
// Features 4k..4k+3 have their support (an NMD on the grid of P.nmdMap / P.nmdDims) in
// supportTex<k> and their per-voxel probabilities P(f | y_i) in probabilityTex<k>.
layout(binding = 4) uniform sampler2D featureTex;  // RGBA32F, n by BA_FEATURES; texelFetch
layout(binding = 7) uniform sampler3D supportTex0;  // RGBA8 (or fewer channels), NEAREST
layout(binding = 9) uniform sampler3D probabilityTex0;  // at the volume's voxels, NEAREST
#if BA_FEATURES > 4
layout(binding = 8) uniform sampler3D supportTex1;
layout(binding = 10) uniform sampler3D probabilityTex1;
#endif

vec4 featureRow(int row, float value) {
  int i;
  float f;
  tableCoordinate(value, P.tfRange.x, P.tfRange.z, P.tfRange.w, i, f);
  return mix(texelFetch(featureTex, ivec2(i, row), 0), texelFetch(featureTex, ivec2(i + 1, row), 0),
             f);
}

// Feature f's visual at signal value z with index-space gradient `gradient`: over (z, |grad z|)
// for functions over gradient magnitude (TF_USES_GRADIENT: P.tfInfo.z rows per feature over
// P.tfRangeY, interpolated as TfLut2D::sample does), over (z, zSecond) for functions over two
// channels (TF_TWO_CHANNELS: zSecond is the feature's channel-1 signal), else over z alone.
vec4 featureVisual(int f, float z, float zSecond, vec3 gradient) {
#if defined(TF_USES_GRADIENT) || defined(TF_TWO_CHANNELS)
#ifdef TF_TWO_CHANNELS
  float g = zSecond;
#else
  float g = length(mat3(P.gradientToWorld) * gradient);
#endif
  vec2 n = vec2(P.tfRange.w, float(P.tfInfo.z));
  vec2 u = clamp(vec2(z * P.tfRange.z - P.tfRange.x * P.tfRange.z,
                      g * P.tfRangeY.z - P.tfRangeY.x * P.tfRangeY.z),
                 vec2(0.0), n - 1.0);
  ivec2 i = min(ivec2(u), ivec2(n) - 2);
  vec2 t = u - vec2(i);
  i.y += f * P.tfInfo.z;
  vec4 a = mix(texelFetch(featureTex, i, 0), texelFetch(featureTex, i + ivec2(1, 0), 0), t.x);
  vec4 b = mix(texelFetch(featureTex, i + ivec2(0, 1), 0),
               texelFetch(featureTex, i + ivec2(1, 1), 0), t.x);
  return mix(a, b, t.y);
#else
  return featureRow(f, z);
#endif
}

// Weight of a voxel at offset d = x_i - p along one axis, and its derivative in p. The
// derivative at d == 0 is the one of the sample's own cell.
vec2 trilinearWeight(float d) {
  float a = abs(d);
  return a >= 1.0 ? vec2(0.0) : vec2(1.0 - a, d > 0.0 ? 1.0 : -1.0);
}

vec2 wideWeight(float d) {
#ifdef BA_WIDE_TENT
  float a = abs(d);
  return a >= 2.0 ? vec2(0.0) : vec2(1.0 - 0.5 * a, d > 0.0 ? 0.5 : -0.5);
#else
  float w = exp(-d * d * P.boundaryKernel.x);
  return vec2(w, w * d * 2.0 * P.boundaryKernel.x);
#endif
}

// The separable product of three 1D weights (value, derivative): weight, then its gradient.
vec4 separable(vec2 x, vec2 y, vec2 z) {
  return vec4(x.x * y.x * z.x, x.y * y.x * z.x, x.x * y.y * z.x, x.x * y.x * z.y);
}

// One kernel's sums for four features at once (one vec4 lane per feature): w P y, w P and
// their gradients per axis. vec4 lanes rather than per-feature arrays: llvmpipe keeps arrays
// indexed in loops in memory, which made frames 3x slower.
// numSecond: the same sum over channel 1 (two-channel volumes; never read otherwise).
struct KernelSums {
  vec4 num, den;
  vec4 gradNumX, gradNumY, gradNumZ, gradDenX, gradDenY, gradDenZ;
  vec4 numSecond;
};

KernelSums zeroSums() {
  return KernelSums(vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0),
                    vec4(0.0), vec4(0.0));
}

void accumulate(inout KernelSums s, float w, vec3 gw, vec4 prob, float y, float ySecond) {
  s.num += (w * y) * prob;
  s.den += w * prob;
#ifdef TF_TWO_CHANNELS
  s.numSecond += (w * ySecond) * prob;
#endif
#if defined(SHADING) || defined(TF_USES_GRADIENT)
  vec4 py = prob * y;
  s.gradNumX += gw.x * py;
  s.gradNumY += gw.y * py;
  s.gradNumZ += gw.z * py;
  s.gradDenX += gw.x * prob;
  s.gradDenY += gw.y * prob;
  s.gradDenZ += gw.z * prob;
#endif
}

// One voxel of weight (and gradient) w added to a kernel's sums for every feature: `prob`
// holds the voxel's probabilities, `lanes` which features read this kernel.
void addVoxel(inout KernelSums s0, inout KernelSums s1, inout float weight, vec4 w, float y,
              float ySecond, vec4 prob0, vec4 prob1, vec4 lanes0, vec4 lanes1) {
  weight += w.x;
  accumulate(s0, w.x, w.yzw, prob0 * lanes0, y, ySecond);
#if BA_FEATURES > 4
  accumulate(s1, w.x, w.yzw, prob1 * lanes1, y, ySecond);
#endif
}

// Lane c of a kernel's sums: its share of feature f's contribution (normaliseKernel in
// classify/boundary_aware.cpp, then the feature's visual table).
// Sums relative to `origin` (the footprint's base voxel): see classify/boundary_aware.cpp.
// Returns whether the kernel is valid there; `gradient` is its signal's gradient (index space).
bool addKernel(int f, int c, float share, KernelSums s, float weight, float origin,
               float originSecond, inout vec3 rgb, inout float alpha, out vec3 gradient) {
  gradient = vec3(0.0);
  if (!(weight > 0.0)) return false;
  float den = s.den[c];
  float validity = smoothstep(P.boundaryBands.x, P.boundaryBands.y, den / weight);
  if (!(validity > 0.0)) return false;  // also guards the division: den >= validityLow * weight
  float offset = s.num[c] / den;
#if defined(SHADING) || defined(TF_USES_GRADIENT)
  vec3 gradNum = vec3(s.gradNumX[c], s.gradNumY[c], s.gradNumZ[c]);
  vec3 gradDen = vec3(s.gradDenX[c], s.gradDenY[c], s.gradDenZ[c]);
  gradient = (gradNum - offset * gradDen) / den;
#endif
  if (!(share > 0.0)) return true;
  vec4 visual = featureVisual(f, origin + offset, originSecond + s.numSecond[c] / den, gradient);
  float a = share * validity * visual.a;
  if (!(a > 0.0)) return true;
  rgb += a * visual.rgb;
  alpha += a;
  return true;
}

// Lanes of features that exist (textures with fewer channels read 1 in alpha).
vec4 featureLanes(int first) {
  return vec4(lessThan(vec4(first) + vec4(0.0, 1.0, 2.0, 3.0), vec4(float(BA_FEATURES))));
}

// The sample's colour and opacity per unit distance (uncorrected); false when the footprint
// touches a non-finite voxel.
bool boundaryAwareSample(vec3 p, vec3 rayDir, out vec4 result) {
  result = vec4(0.0);
  // Inactive lanes (zero support, or no such feature) have probability 0: no sums, no share.
  vec4 support0 = nmdSample(supportTex0, p) * featureLanes(0);
  vec4 beta0 = smoothstep(vec4(P.boundaryKernel.y), vec4(P.boundaryKernel.z), support0);
  vec4 active0 = vec4(greaterThan(support0, vec4(0.0)));
  bool anyActive = any(greaterThan(support0, vec4(0.0)));
  bool anyWide = any(lessThan(beta0 + (1.0 - active0), vec4(1.0)));
#if BA_FEATURES > 4
  vec4 support1 = nmdSample(supportTex1, p) * featureLanes(4);
  vec4 beta1 = smoothstep(vec4(P.boundaryKernel.y), vec4(P.boundaryKernel.z), support1);
  vec4 active1 = vec4(greaterThan(support1, vec4(0.0)));
  anyActive = anyActive || any(greaterThan(support1, vec4(0.0)));
  anyWide = anyWide || any(lessThan(beta1 + (1.0 - active1), vec4(1.0)));
#endif
  if (!anyActive) return true;

  vec3 b = floor(p), fr = p - b;
  ivec3 base = ivec3(b), top = P.dims.xyz - 1;
#ifdef BA_FOOTPRINT_4
  ivec3 lo = ivec3(anyWide ? -1 : 0), hi = ivec3(anyWide ? 2 : 1);
#else
  // The wide footprint: the 3 voxels per axis nearest the sample, which hold the cell's 2.
  ivec3 lo = anyWide ? -ivec3(lessThan(fr, vec3(0.5))) : ivec3(0);
  ivec3 hi = lo + (anyWide ? 2 : 1);
#endif
  // A lane's trilinear sums are read only when beta > 0, its wide sums when beta < 1.
  vec4 triMask0 = active0 * vec4(greaterThan(beta0, vec4(0.0)));
  vec4 wideMask0 = active0 * vec4(lessThan(beta0, vec4(1.0)));
  KernelSums tri0 = zeroSums(), wide0 = zeroSums();
  KernelSums tri1 = zeroSums(), wide1 = zeroSums();  // read only with more than 4 features
#if BA_FEATURES > 4
  vec4 triMask1 = active1 * vec4(greaterThan(beta1, vec4(0.0)));
  vec4 wideMask1 = active1 * vec4(lessThan(beta1, vec4(1.0)));
#else
  vec4 triMask1 = vec4(0.0), wideMask1 = vec4(0.0);
#endif
  float triWeight = 0.0, wideWeightSum = 0.0;
  // Sums of w P (y - origin): a uniform neighbourhood gives z = origin and a zero gradient
  // exactly, where float sums of w P y would leave rounding noise that shading turns to speckle.
#ifdef TF_TWO_CHANNELS
  vec2 origins = voxelChannels(clamp(base, ivec3(0), top));
  float origin = origins.x, originSecond = origins.y;
#else
  float origin = texelValue(texelFetch(volumeTex, clamp(base, ivec3(0), top), 0).r);
  float originSecond = 0.0;
#endif
  for (int oz = lo.z; oz <= hi.z; ++oz)
    for (int oy = lo.y; oy <= hi.y; ++oy)
      for (int ox = lo.x; ox <= hi.x; ++ox) {
        ivec3 o = ivec3(ox, oy, oz);
        ivec3 voxel = clamp(base + o, ivec3(0), top);
#ifdef TF_TWO_CHANNELS
        vec2 ys = voxelChannels(voxel);
        float y = ys.x, ySecond = ys.y - originSecond;
        if (isnan(ySecond) || isinf(ySecond)) return false;
#else
        float y = texelValue(texelFetch(volumeTex, voxel, 0).r), ySecond = 0.0;
#endif
        if (isnan(y) || isinf(y)) return false;
        vec3 d = vec3(o) - fr;
        bool inner = all(greaterThanEqual(o, ivec3(0))) && all(lessThanEqual(o, ivec3(1)));
        y -= origin;
        vec4 p0 = texelFetch(probabilityTex0, voxel, 0);
#if BA_FEATURES > 4
        vec4 p1 = texelFetch(probabilityTex1, voxel, 0);
#else
        vec4 p1 = vec4(0.0);
#endif
        if (inner)
          addVoxel(tri0, tri1, triWeight,
                   separable(trilinearWeight(d.x), trilinearWeight(d.y), trilinearWeight(d.z)), y,
                   ySecond, p0, p1, triMask0, triMask1);
        if (anyWide)
          addVoxel(wide0, wide1, wideWeightSum,
                   separable(wideWeight(d.x), wideWeight(d.y), wideWeight(d.z)), y, ySecond, p0,
                   p1, wideMask0, wideMask1);
      }

  vec3 weighted = vec3(0.0);
  float sum = 0.0, strongest = 0.0;
  for (int f = 0; f < BA_FEATURES; ++f) {
    int c = f & 3;
#if BA_FEATURES > 4
    bool second = f >= 4;
    float support = second ? support1[c] : support0[c];
    float beta = second ? beta1[c] : beta0[c];
    KernelSums tri = second ? tri1 : tri0, wide = second ? wide1 : wide0;
#else
    float support = support0[c];
    float beta = beta0[c];
    KernelSums tri = tri0, wide = wide0;
#endif
    if (!(support > 0.0)) continue;
    vec3 rgb = vec3(0.0), triGradient, wideGradient;
    float alpha = 0.0;
    bool triValid = beta > 0.0 &&
                    addKernel(f, c, beta, tri, triWeight, origin, originSecond, rgb, alpha,
                              triGradient);
    bool wideValid = beta < 1.0 && addKernel(f, c, 1.0 - beta, wide, wideWeightSum, origin,
                                             originSecond, rgb, alpha, wideGradient);
    if (!(alpha > 0.0)) continue;
    rgb /= alpha;
#ifdef SHADING
    // Near boundaries the wide kernel's gradient (smooth; the trilinear one jumps at every cell
    // face), inside solid material the trilinear one.
    vec3 gradient = wideValid ? wideGradient : triGradient;
    rgb = shade(rgb, mat3(P.gradientToWorld) * gradient, rayDir);
#endif
    weighted += rgb * alpha;
    sum += alpha;
    strongest = max(strongest, alpha);
  }
  if (!(sum > 0.0)) return true;
#ifdef TF_COMBINE_ADDITIVE
  result = vec4(weighted / sum, min(1.0, sum));
#else
  result = vec4(weighted / sum, strongest);
#endif
  return true;
}
