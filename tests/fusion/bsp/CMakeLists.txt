# tests/fusion/bsp: boxes, cells and their split, the union-volume oracle, BSP invariants on
# random and degenerate scenes, and the errors.
easel_add_test(NAME easel_fusion_bsp_tests
  SOURCES
    oriented_box_test.cpp
    polyhedron_test.cpp
    union_volume_test.cpp
    bsp_invariants_test.cpp
    bsp_errors_test.cpp
    random_scenes.cpp
  LIBS easel_fusion_bsp easel_fusion_bsp_oracle
  LABELS unit)
