target_sources(rtmor_tests PRIVATE
  test_number_grammar.cpp
  test_text_lines.cpp
  test_numeric_table.cpp
  test_matlab_script.cpp
  test_controls_script.cpp
  test_adm_dataset.cpp
  test_adams_view_commands.cpp
  test_motionsolve_xml.cpp
  test_matrixx_fsave.cpp
  test_adamsmat.cpp
  test_bundle.cpp
  test_statematrix_command.cpp
  test_signal_units.cpp
  test_adams_function_dimension.cpp
  test_cut_files.cpp
)
