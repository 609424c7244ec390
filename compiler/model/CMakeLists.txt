target_sources(rtmor_compiler PRIVATE state_space.cpp identifiers.cpp lattice_model.cpp)
