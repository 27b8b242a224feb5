#include "fusion/abuffer/abuffer_options.h"

#include <algorithm>

#include "data/error.h"

namespace easel {

const char* abufferMethodName(ABufferMethod m) {
  switch (m) {
    case ABufferMethod::Static:
      return "static";
    case ABufferMethod::PpAO:
      return "ppao";
    case ABufferMethod::PpDP:
      return "ppdp";
    case ABufferMethod::PpAOPpDP:
      return "ppao+ppdp";
  }
  return "?";
}

ABufferMethod parseABufferMethod(const std::string& name) {
  for (ABufferMethod m :
       {ABufferMethod::Static, ABufferMethod::PpAO, ABufferMethod::PpDP, ABufferMethod::PpAOPpDP})
    if (name == abufferMethodName(m)) return m;
  throw Error("unknown A-buffer method '" + name + "'; use static, ppao, ppdp or ppao+ppdp");
}

std::vector<int> defaultBucketSizes() {
  std::vector<int> sizes;
  for (int s = 4; s <= 256; s *= 2) sizes.push_back(s);
  return sizes;
}

void ABufferOptions::check() const {
  auto checkSize = [](int s, const char* what) {
    if (s < 1 || s > kMaxArraySize)
      throw Error(std::string("A-buffer ") + what + " " + std::to_string(s) + " is outside 1.." +
                  std::to_string(kMaxArraySize));
  };
  checkSize(staticArray, "static array size");
  checkSize(peelArray, "peeling array size");
  if (deepPeelArray != 0) checkSize(deepPeelArray, "deep peeling array size");
  if (bucketSizes.empty()) throw Error("ppAO needs at least one bucket size");
  if (int(bucketSizes.size()) > kMaxBuckets - 1)
    throw Error("ppAO takes at most " + std::to_string(kMaxBuckets - 1) + " bucket sizes, got " +
                std::to_string(bucketSizes.size()));
  for (std::size_t i = 0; i < bucketSizes.size(); ++i) {
    checkSize(bucketSizes[i], "bucket size");
    if (i > 0 && bucketSizes[i] <= bucketSizes[i - 1])
      throw Error("ppAO bucket sizes must increase; " + std::to_string(bucketSizes[i]) +
                  " follows " + std::to_string(bucketSizes[i - 1]));
  }
}

std::vector<BucketSpec> bucketPlan(const ABufferOptions& o) {
  o.check();
  std::vector<BucketSpec> plan;
  switch (o.method) {
    case ABufferMethod::Static:
      plan.push_back({o.staticArray, false});
      break;
    case ABufferMethod::PpDP:
      plan.push_back({o.peelArray, true});
      break;
    case ABufferMethod::PpAO:
    case ABufferMethod::PpAOPpDP:
      for (int s : o.bucketSizes) plan.push_back({s, false});
      if (o.method == ABufferMethod::PpAOPpDP)
        plan.push_back({o.deepPeelArray > 0 ? o.deepPeelArray : o.bucketSizes.back(), true});
      break;
  }
  return plan;
}

int bucketOf(const std::vector<BucketSpec>& plan, std::uint32_t c) {
  int peel = -1;
  for (int i = 0; i < int(plan.size()); ++i) {
    if (plan[std::size_t(i)].peel) {
      peel = i;
      continue;
    }
    if (c <= std::uint32_t(plan[std::size_t(i)].arraySize)) return i;
  }
  return peel >= 0 ? peel : int(plan.size()) - 1;
}

std::uint64_t droppedInBucket(const BucketSpec& b, std::uint32_t c) {
  if (b.peel || c <= std::uint32_t(b.arraySize)) return 0;
  return c - std::uint32_t(b.arraySize);
}

}  // namespace easel
