target_sources(rtmor_compiler PRIVATE errors.cpp sha256.cpp file_io.cpp allocator.cpp)
target_sources(rtmor_compiler PRIVATE utf8.cpp)
