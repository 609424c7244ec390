# libFuzzer targets, one per reader (configured only with -DRTMOR_FUZZ=ON and clang; see run.sh).
# They link only the reader sources (not all of rtmor_compiler), so that the instrumented build
# stays small.
add_library(rtmor_fuzz_readers STATIC)
target_include_directories(rtmor_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR}/compiler
                           ${PROJECT_SOURCE_DIR}/tests)
find_package(EXPAT REQUIRED)
target_link_libraries(rtmor_fuzz_readers PUBLIC Eigen3::Eigen fmt::fmt EXPAT::EXPAT
                      PRIVATE rtmor_warnings)
set(compiler ${PROJECT_SOURCE_DIR}/compiler)
target_sources(rtmor_fuzz_readers PRIVATE
  ${compiler}/support/errors.cpp ${compiler}/support/utf8.cpp ${compiler}/model/identifiers.cpp
  ${compiler}/io/text_lines.cpp ${compiler}/io/number_token.cpp ${compiler}/io/fortran_format.cpp
  ${compiler}/io/reader_options.cpp ${compiler}/io/matrix_records.cpp
  ${compiler}/io/numeric_table.cpp ${compiler}/io/matlab_script.cpp
  ${compiler}/io/controls_script.cpp ${compiler}/io/adm_dataset.cpp
  ${compiler}/io/plant_elements.cpp ${compiler}/io/adams_view_commands.cpp
  ${compiler}/io/motionsolve_xml.cpp
  ${compiler}/io/matrixx_fsave.cpp ${compiler}/io/adamsmat.cpp ${compiler}/io/adamsmat_title.cpp)
# What the .adm and .cmd readers work out about each signal's dimension.
target_sources(rtmor_fuzz_readers PRIVATE
  ${compiler}/io/adams_function_dimension.cpp ${compiler}/io/adams_variable_dimensions.cpp
  ${compiler}/model/physical_units.cpp)

foreach(reader numeric_table matlab_script controls_script adm_dataset adams_view_commands
               motionsolve_xml matrixx_fsave adamsmat)
  add_executable(fuzz_${reader} fuzz_${reader}.cpp)
  target_link_libraries(fuzz_${reader} PRIVATE rtmor_fuzz_readers rtmor_warnings)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
endforeach()
