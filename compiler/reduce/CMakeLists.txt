# Sources of this stage are listed here as they are written (see docs/architecture.md).
target_sources(rtmor_compiler PRIVATE balanced_truncation.cpp reduction_options.cpp reduction_notes.cpp
               order_selection.cpp reduction_path.cpp dense_balancing.cpp sparse_balancing.cpp shifted_solver.cpp second_order_pencil.cpp adi_shifts.cpp adi_shift_source.cpp residual_shifts.cpp
               low_rank_adi.cpp hsv_accuracy.cpp tall_matrices.cpp arnoldi.cpp marginal_subspaces.cpp
               in_band_order.cpp hankel_norm_approximation.cpp)
target_link_libraries(rtmor_compiler PRIVATE SuiteSparse::cholmod SuiteSparse::umfpack)
# CBLAS (DGEMM, DSYRK) for the tall products of the low-rank path (reduce/tall_matrices.hpp);
# on Debian the libblas.so alternative is OpenBLAS when libopenblas-dev is installed.
find_path(CBLAS_INCLUDE_DIR cblas.h PATH_SUFFIXES x86_64-linux-gnu REQUIRED)
find_library(BLAS_LIBRARY blas REQUIRED)
target_include_directories(rtmor_compiler SYSTEM PRIVATE ${CBLAS_INCLUDE_DIR})
target_link_libraries(rtmor_compiler PRIVATE ${BLAS_LIBRARY})
