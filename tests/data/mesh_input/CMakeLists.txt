# tests/data/mesh_input: mesh inputs of hybrid scenes. TRX streamline files (zip and directory
# forms, written by the tests with minizip) and label surfaces of volumes built in memory:
# label unit. The shared studies (AFQ tracts with their b0, a TotalSegmentator aorta mask):
# label data. Building easel_mesh_input_tests builds both.
find_package(ZLIB REQUIRED)

easel_add_test(NAME easel_mesh_input_tests
  SOURCES
    ../io/io_test_util.cpp
    trx_test_writer.cpp
    trx_file_test.cpp
    label_surface_test.cpp
  LIBS PkgConfig::MINIZIP ZLIB::ZLIB
  LABELS unit)

easel_add_test(NAME easel_mesh_input_data_tests
  SOURCES mesh_input_data_test.cpp
  LABELS data)

add_dependencies(easel_mesh_input_tests easel_mesh_input_data_tests)
