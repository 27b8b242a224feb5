// The A-buffer (fusion/abuffer/fragment_pool.h): each pixel's fragments as a linked list in one
// pool. Heads and counts are images indexed like the output (row 0 at the top). The count is
// incremented for every fragment, stored or not, so that it is the true depth complexity even
// when the pool overflows (the frame is then rebuilt with a larger pool).
struct Fragment {
  float t;          // ray parameter (data/camera.h)
  uint object;      // mesh index, or mesh count + volume index for a volume's proxy
  uint primitive;   // triangle index in the mesh, or kProxyEntry / kProxyExit
  uint next;        // pool index of the next fragment of this pixel, kEndOfList at the end
  vec4 rgba;        // shaded colour and opacity (mesh fragments)
};
layout(std430, binding = 9) buffer FragmentPool { Fragment F[]; };
layout(std430, binding = 10) buffer PoolState {
  uint allocated;   // fragments produced this frame (may exceed capacity)
  uint capacity;    // fragments the pool holds
};
layout(r32ui, binding = 2) uniform coherent uimage2D headImage;
layout(r32ui, binding = 3) uniform coherent uimage2D countImage;

const uint kEndOfList = 0xffffffffu;
const uint kProxyEntry = 0u;
const uint kProxyExit = 1u;
