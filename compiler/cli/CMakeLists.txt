target_sources(rtmor PRIVATE main.cpp command_info.cpp command_convert.cpp load_options.cpp
                             command_discretize.cpp command_compile.cpp)
