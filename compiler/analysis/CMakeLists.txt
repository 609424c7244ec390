target_sources(rtmor_compiler PRIVATE poles.cpp modes.cpp dc_gain.cpp model_summary.cpp)
