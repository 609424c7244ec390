# rtmor-rig-demo: the runtime running the paper's 1-DOF washer in the simulated rig. The demo
# (not the runtime) may use the compiler's libraries: yaml-cpp for the rig YAML, nlohmann-json
# for the summary, CLI11 for the options.
add_library(rtmor_rig_config STATIC rig_config.cpp)
target_include_directories(rtmor_rig_config PUBLIC ${PROJECT_SOURCE_DIR}/examples)
target_link_libraries(rtmor_rig_config PUBLIC rtmor::runtime rtmor_compiler PRIVATE rtmor_warnings yaml-cpp)

# The washer model headers, one per loop rate (the rate is a compile-time constant of each
# class), generated at build time by `rtmor compile` from the specs in models/washer_1dof/ into
# the build tree. rtmor_demo_washer_models carries their include directories.
set(washer_1dof_dir ${PROJECT_SOURCE_DIR}/models/washer_1dof)
set(washer_1dof_files)
foreach(ext m a b c d)
  list(APPEND washer_1dof_files ${washer_1dof_dir}/washer_1dof.${ext})
endforeach()
add_library(rtmor_demo_washer_models INTERFACE)
foreach(rate 1kHz 2kHz 5kHz 10kHz)
  if(rate STREQUAL "5kHz")
    set(spec ${washer_1dof_dir}/compile.yaml)
    set(header Washer1Dof.hpp)
  else()
    set(spec ${washer_1dof_dir}/compile_${rate}.yaml)
    set(header Washer1Dof${rate}.hpp)
  endif()
  rtmor_add_model(rtmor_washer_1dof_${rate} SPEC ${spec}
                  DIRECTORY ${PROJECT_BINARY_DIR}/generated/washer_1dof_${rate}
                  HEADERS ${header} DEPENDS ${washer_1dof_files})
  target_link_libraries(rtmor_demo_washer_models INTERFACE rtmor_washer_1dof_${rate})
endforeach()

add_executable(rtmor-rig-demo main.cpp)
target_link_libraries(rtmor-rig-demo PRIVATE rtmor_rig_config rtmor_demo_washer_models
                      rtmor_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
