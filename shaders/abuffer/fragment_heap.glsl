// A pixel's ARRAY_SIZE nearest fragments beyond a key, gathered from its list into a max-heap
// (O(log S) per fragment, where insertion into a sorted array costs O(S)) and heap-sorted
// front to back. Loop iterations matter on llvmpipe: gallivm ends any loop nest after 65,535
// iterations, so work per invocation is kept O(N log S) and every loop's exit is checked
// (loopCut): a cut list is reported, never resolved as if complete.
Key keys[ARRAY_SIZE];
uint nodes[ARRAY_SIZE];
bool loopCut = false;

void heapSwap(uint a, uint b) {
  Key k = keys[a];
  keys[a] = keys[b];
  keys[b] = k;
  uint n = nodes[a];
  nodes[a] = nodes[b];
  nodes[b] = n;
}

// Restores the max-heap keys[0, n) below i.
void siftDown(uint i, uint n) {
  for (uint level = 0u; level < 32u; ++level) {
    uint l = 2u * i + 1u;
    if (l >= n) return;
    uint m = (l + 1u < n && keyLess(keys[l], keys[l + 1u])) ? l + 1u : l;
    if (!keyLess(keys[i], keys[m])) return;
    heapSwap(i, m);
    i = m;
  }
}

void siftUp(uint i) {
  for (uint level = 0u; level < 32u && i > 0u; ++level) {
    uint p = (i - 1u) / 2u;
    if (!keyLess(keys[p], keys[i])) return;
    heapSwap(p, i);
    i = p;
  }
}

// The nearest ARRAY_SIZE fragments of the list starting at head with keys beyond `after` (all
// when !hasAfter), sorted into keys/nodes; returns how many.
uint gather(uint head, bool hasAfter, Key after) {
  uint n = 0u;
  uint node = head;
  for (; node != kEndOfList; node = F[node].next) {
    Key k = fragmentKey(node);
    if (hasAfter && !keyLess(after, k)) continue;  // resolved by an earlier pass
    if (n < uint(ARRAY_SIZE)) {
      keys[n] = k;
      nodes[n] = node;
      siftUp(n);
      ++n;
    } else if (keyLess(k, keys[0])) {  // nearer than the farthest held: replace it
      keys[0] = k;
      nodes[0] = node;
      siftDown(0u, n);
    }
  }
  if (node != kEndOfList) loopCut = true;
  for (uint end = n; end > 1u; --end) {
    heapSwap(0u, end - 1u);
    siftDown(0u, end - 1u);
  }
  return n;
}
