# Sources of this stage are listed here as they are written (see docs/architecture.md).
target_sources(rtmor_compiler PRIVATE balanced_truncation.cpp shifted_solver.cpp adi_shifts.cpp
               low_rank_adi.cpp sparse_balanced_truncation.cpp)
target_link_libraries(rtmor_compiler PRIVATE SuiteSparse::cholmod SuiteSparse::umfpack)
