target_sources(rtmor_compiler PRIVATE number_token.cpp matrix_market.cpp signals_file.cpp
                                      model_folder.cpp load_model.cpp)
