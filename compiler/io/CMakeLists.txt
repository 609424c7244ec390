target_sources(rtmor_compiler PRIVATE number_token.cpp matrix_market.cpp signals_file.cpp
                                      model_folder.cpp load_model.cpp
                                      text_lines.cpp fortran_format.cpp reader_options.cpp
                                      numeric_table.cpp matlab_script.cpp controls_script.cpp
                                      adm_dataset.cpp adams_view_commands.cpp plant_elements.cpp
                                      adams_function_dimension.cpp adams_variable_dimensions.cpp
                                      motionsolve_xml.cpp
                                      matrix_records.cpp matrixx_fsave.cpp
                                      adamsmat.cpp adamsmat_title.cpp format_detection.cpp
                                      statematrix_command.cpp bundle.cpp
                                      yaml_mapping.cpp)
