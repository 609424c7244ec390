target_sources(rtmor_compiler PRIVATE state_space.cpp shape_rules.cpp identifiers.cpp unit_scaling.cpp lattice_model.cpp
  physical_units.cpp signal_units.cpp
  algebraic_elimination.cpp)
