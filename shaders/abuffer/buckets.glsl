// ppAO buckets (fusion/abuffer/pixel_buckets.h): pixels grouped by depth complexity, each
// bucket resolved by a program compiled for its array size, over a compacted list of its
// pixels. Bucket b holds the pixels whose complexity is at most B.sizes[b] (the first such b),
// the peel bucket B.config.y (if >= 0) the deeper ones; without one the deeper pixels go to the
// last bucket, which keeps only its array's nearest fragments.
const int kMaxBuckets = 16;
layout(std140, binding = 1) uniform BucketParams {
  ivec4 sizes[kMaxBuckets / 4];  // array size of each bucket
  ivec4 config;                  // bucket count, peel bucket or -1, list stride, mesh count
} B;
layout(std430, binding = 11) buffer BucketPopulations {
  uint population[kMaxBuckets];  // pixels per bucket
  uint deepest[kMaxBuckets];     // the largest depth complexity in each bucket
  uint cutPixels;                // pixels whose resolve a loop limit cut short
};
layout(std430, binding = 12) buffer BucketPixels { uint bucketPixels[]; };  // y << 16 | x

int bucketSize(int b) { return B.sizes[b / 4][b % 4]; }
