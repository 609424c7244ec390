target_sources(rtmor_tests PRIVATE
  test_sha256.cpp
  test_number_token.cpp
  test_matrix_market.cpp
  test_state_space_validation.cpp
  test_model_folder.cpp
  test_input_file.cpp
  test_descriptor_to_dense.cpp
  test_two_mass_analysis.cpp
  test_lattice_bodies.cpp
  test_identifiers.cpp
  test_physical_units.cpp
  test_output_files.cpp
  test_failure_report.cpp
)
# test_failure_report.cpp throws yaml-cpp's exceptions itself.
target_link_libraries(rtmor_tests PRIVATE yaml-cpp)
