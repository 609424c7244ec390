# rtmor-paper-validation: the paper's Fig. 8 experiment (docs/paper-validation.md), on the
# generated 1-DOF washer headers of the rig demo.
add_executable(rtmor-paper-validation main.cpp svg_chart.cpp)
target_include_directories(rtmor-paper-validation PRIVATE ${PROJECT_SOURCE_DIR}/examples)
target_link_libraries(rtmor-paper-validation PRIVATE rtmor_rig_config rtmor_demo_washer_models
                      fmt::fmt CLI11::CLI11 rtmor_warnings)
