target_sources(rtmor PRIVATE main.cpp command_info.cpp)
