# tests/tf

# Importers and exporters of ParaView colour maps and Slicer volume properties (tf/import/).
easel_add_test(NAME easel_tf_import_tests SOURCES import_test.cpp LIBS easel_tf LABELS unit)

# Pre-integrated classification tables for 1D transfer functions (tf/preintegration.h).
easel_add_test(NAME easel_tf_preintegration_tests SOURCES preintegration_test.cpp LIBS easel_tf LABELS unit)

# Widgets, combination rules, tables, classifiers and labels, Easel TF files, presets, the
# stability of opacity correction and the spatial rule grammar (tf/).
easel_add_test(NAME easel_tf_tests SOURCES widget_test.cpp combine_test.cpp classifiers_test.cpp tf_file_test.cpp presets_test.cpp opacity_stability_test.cpp spatial_rules_test.cpp LIBS easel_tf LABELS unit)
