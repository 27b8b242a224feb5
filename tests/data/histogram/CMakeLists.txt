# tests/data/histogram: bin layout, global and local histograms, region queries, the cache.
easel_add_test(NAME easel_histogram_tests
  SOURCES
    histogram_bins_test.cpp
    volume_histograms_test.cpp
    histogram_extremes_test.cpp
    histogram_cache_test.cpp
    histogram_format_test.cpp
    value_gradient_histogram_test.cpp
  LIBS Threads::Threads
  LABELS unit)
