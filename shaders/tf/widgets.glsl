// Analytic classification: every widget evaluated per sample from an SSBO, combined by the TF's
// rule. tf/widget.cpp and tf/transfer_function.cpp are the same functions in double; only the
// shapes the scene's TF contains are compiled (WIDGET_<SHAPE> defines from the ShaderKey).
struct TfWidget {
  vec4 p;       // shape parameters (tf/widget.h)
  vec4 colour;  // rgb, peak opacity
  ivec4 info;   // shape, first point, opacity point count, colour point count
};
layout(std430, binding = 4) readonly buffer TfWidgets { TfWidget widgets[]; };
// Points widgets' points: opacity points (value, opacity, 0, 0), then colour points (value, rgb).
layout(std430, binding = 5) readonly buffer TfPoints { vec4 points[]; };

// Fractions are formed from halves: b - a overflows for spans beyond FLT_MAX, b/2 - a/2 cannot.
float fraction(float x, float a, float b) { return (0.5 * x - 0.5 * a) / (0.5 * b - 0.5 * a); }

float rise(float x, float a, float b) {
  if (x < a) return 0.0;
  if (x >= b) return 1.0;
  return fraction(x, a, b);
}

#ifdef WIDGET_POINTS
// Linear interpolation through points[first .. first + count), ends held: the .y component
// (opacity) or .yzw (colour).
vec4 piecewise(int first, int count, float x) {
  if (x <= points[first].x) return points[first];
  int last = first + count - 1;
  if (x >= points[last].x) return points[last];
  for (int i = first + 1; i <= last; ++i) {
    vec4 b = points[i];
    if (x < b.x) {
      vec4 a = points[i - 1];
      return b.x > a.x ? mix(a, b, fraction(x, a.x, b.x)) : b;
    }
  }
  return points[last];
}
#endif

// Opacity of widget w at (x, y), before its peak opacity.
float widgetShape(TfWidget w, float x, float y) {
  vec4 p = w.p;
  switch (w.info.x) {
#ifdef WIDGET_TRAPEZOID
    case 0:
      if (x < p.x || x > p.w) return 0.0;
      if (x < p.y) return rise(x, p.x, p.y);
      if (x <= p.z) return 1.0;
      return 1.0 - rise(x, p.z, p.w);
#endif
#ifdef WIDGET_GAUSSIAN
    case 1: {
      float d = (x - p.x) / p.y;
      return abs(d) > 4.0 ? 0.0 : exp(-0.5 * d * d);
    }
#endif
#ifdef WIDGET_RAMP
    case 2: return rise(x, p.x, p.y);
#endif
#ifdef WIDGET_BOX
    case 3: return (x >= p.x && x <= p.y) ? 1.0 : 0.0;
#endif
#ifdef WIDGET_POINTS
    case 4: return piecewise(w.info.y, w.info.z, x).y;  // absolute opacity: peak is 1 here
#endif
#ifdef WIDGET_ELLIPSE
    case 5: {
      vec2 d = (vec2(x, y) - p.xy) / p.zw;
      return max(0.0, 1.0 - dot(d, d));
    }
#endif
#ifdef WIDGET_RECTANGLE
    case 6: return (x >= p.x && x <= p.y && y >= p.z && y <= p.w) ? 1.0 : 0.0;
#endif
#ifdef WIDGET_TRIANGLE
    case 7: {
      if (y < p.z || y > p.w || y <= 0.0) return 0.0;
      float halfWidth = p.y * y / p.w;  // ("half" is reserved in GLSL)
      float d = abs(x - p.x);
      return d >= halfWidth ? 0.0 : 1.0 - d / halfWidth;
    }
#endif
    default: return 0.0;
  }
}

vec3 widgetColour(TfWidget w, float x) {
#ifdef WIDGET_POINTS
  if (w.info.x == 4 && w.info.w > 0) return piecewise(w.info.y + w.info.z, w.info.w, x).yzw;
#endif
  return w.colour.rgb;
}

// Colour (not premultiplied) and opacity per unit distance; colour is irrelevant where the
// opacity is 0 (such samples are not composited).
vec4 classify(float value, float y) {
  vec3 weighted = vec3(0.0);
  float sum = 0.0, top = 0.0;
  for (int i = 0; i < P.tfInfo.x; ++i) {
    TfWidget w = widgets[i];
    float a = w.colour.a * widgetShape(w, value, y);
    if (a > 0.0) {
      vec3 rgb = widgetColour(w, value);
#ifdef SPATIAL_CONDITIONS
      conditionWidget(i, rgb, a);  // shaders/classify/conditions.glsl
      if (!(a > 0.0)) continue;
#endif
      weighted += rgb * a;
      sum += a;
      top = max(top, a);
    }
  }
  if (sum <= 0.0) return vec4(0.0);
#ifdef TF_COMBINE_ADDITIVE
  return vec4(weighted / sum, min(1.0, sum));
#else
  return vec4(weighted / sum, top);
#endif
}
