target_sources(rtmor_compiler PRIVATE errors.cpp failure_report.cpp sha256.cpp file_io.cpp input_file.cpp allocator.cpp
  posix_write.cpp signal_cleanup.cpp owned_folder.cpp temporary_names.cpp output_target.cpp
  output_files.cpp scratch_folder.cpp)
target_sources(rtmor_compiler PRIVATE utf8.cpp)
