# Tools of the repository: model generators for tests and benchmarks (not installed), and the
# fake UDP I/O target (installed with rtmor, docs/runtime.md), which a rig program's UDP backend
# runs against without an I/O computer.
add_executable(rtmor-generate generate_structure.cpp)
target_link_libraries(rtmor-generate PRIVATE rtmor_compiler rtmor_warnings CLI11::CLI11)

add_executable(rtmor-fake-udp-target fake_udp_target_main.cpp)
target_link_libraries(rtmor-fake-udp-target PRIVATE rtmor::runtime rtmor_warnings)
