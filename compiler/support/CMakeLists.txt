target_sources(rtmor_compiler PRIVATE errors.cpp failure_report.cpp sha256.cpp file_io.cpp allocator.cpp)
