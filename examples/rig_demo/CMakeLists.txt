# rtmor-rig-demo: the runtime running the paper's 1-DOF washer in the simulated rig. The demo
# (not the runtime) may use the compiler's libraries: yaml-cpp for the rig YAML, nlohmann-json
# for the summary, CLI11 for the options.
add_library(rtmor_rig_config STATIC rig_config.cpp)
target_include_directories(rtmor_rig_config PUBLIC ${PROJECT_SOURCE_DIR}/examples)
target_link_libraries(rtmor_rig_config PUBLIC rtmor::runtime rtmor_compiler PRIVATE rtmor_warnings yaml-cpp)

add_executable(rtmor-rig-demo main.cpp)
target_link_libraries(rtmor-rig-demo PRIVATE rtmor_rig_config rtmor_warnings CLI11::CLI11
                      nlohmann_json::nlohmann_json)
