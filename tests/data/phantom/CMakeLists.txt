# tests/data/phantom
easel_add_test(NAME easel_phantom_tests
  SOURCES random_test.cpp phantom_common_test.cpp torso_test.cpp vessel_test.cpp
          partial_volume_test.cpp air_pocket_test.cpp sinus_phantom_test.cpp
          dual_energy_test.cpp
  LABELS unit)
