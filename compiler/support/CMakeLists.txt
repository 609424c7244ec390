target_sources(rtmor_compiler PRIVATE errors.cpp sha256.cpp file_io.cpp input_file.cpp allocator.cpp)
