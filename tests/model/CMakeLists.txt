# Tests of compiler/model/.
target_sources(rtmor_tests PRIVATE
  test_state_space.cpp
  test_descriptor_to_dense.cpp
  test_lattice_model.cpp
  test_identifiers.cpp
  test_physical_units.cpp
)
