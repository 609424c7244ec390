target_sources(rtmor PRIVATE main.cpp command_info.cpp command_hsv.cpp command_reduce.cpp)
