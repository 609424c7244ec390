# Tools of the repository (not installed with rtmor): model generators for tests and benchmarks.
add_executable(rtmor-generate generate_structure.cpp)
target_link_libraries(rtmor-generate PRIVATE rtmor_compiler rtmor_warnings CLI11::CLI11)
