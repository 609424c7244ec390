# libFuzzer targets, one per reader (configured only with -DRTMOR_FUZZ=ON and clang; see run.sh).
foreach(reader numeric_table matlab_script controls_script adm_dataset matrixx_fsave adamsmat)
  add_executable(fuzz_${reader} fuzz_${reader}.cpp)
  target_include_directories(fuzz_${reader} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(fuzz_${reader} PRIVATE rtmor_compiler rtmor_warnings)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
endforeach()
