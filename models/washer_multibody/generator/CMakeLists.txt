# The generator of the multi-DOF washer example (README.md one folder up): a library with the
# model equations, used by the executable rtmor-washer-model and by the tests.
add_library(rtmor_washer_model STATIC washer_model.cpp)
target_include_directories(rtmor_washer_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rtmor_washer_model PUBLIC Eigen3::Eigen PRIVATE rtmor_warnings)

add_executable(rtmor-washer-model main.cpp)
target_link_libraries(rtmor-washer-model PRIVATE rtmor_washer_model fmt::fmt CLI11::CLI11
                      rtmor_warnings)
