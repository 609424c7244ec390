// The optional C interface to a generated model header, for C toolchains (DSP boards, rig
// frameworks written in C): a C header and a C++17 source that implements it with the class.
//
// For the class rig::washer::Washer1Dof in Washer1Dof.hpp, with P = rig_washer_Washer1Dof
// (a class in the global namespace, Washer1Dof, has P = Washer1Dof_c: the struct P cannot have
// the class's name, as a C++ file may include both headers):
//
//   Washer1Dof_c.h    (C99 and C++; includes nothing)
//     enum { P_STATES = n, P_INPUTS = m, P_OUTPUTS = p };
//     #define P_SAMPLE_PERIOD <seconds>
//     enum { P_INPUT_<ID> = index, ... };  enum { P_OUTPUT_<ID> = index, ... };
//                              // ID: the class's Input::/Output:: identifier, upper-cased
//     typedef struct P { Scalar state_[n]; } P;    // the model's state; the caller owns it
//     void P_reset(P* model);                      // x = 0; call it before any other function
//     void P_set_state(P* model, const Scalar* x); // x = x (the class's set_state)
//     void P_settle(P* model, const Scalar* u);    // the steady state for a constant u; only
//                                                  // when the class has settle()
//     void P_output(const P* model, const Scalar* u, Scalar* y);
//     void P_update(P* model, const Scalar* u);
//     void P_step(P* model, const Scalar* u, Scalar* y);
//     const char* P_input_name(int index);         // the original names; NULL out of range
//     const char* P_output_name(int index);
//   Washer1Dof_c.cpp  (compiled with the C++ toolchain, linked into the C program)
//
// Why the state lives in a C struct: C code cannot hold a C++ object, and the contract forbids
// the heap. The generated class is standard-layout with a single data member Scalar x_[n], so
// a struct of n Scalars has its size and alignment (static_asserts in the source check it);
// P_reset constructs the class in that storage with placement new, and the other functions
// reach it through std::launder. Each call is the class's own noexcept member function: the
// C path computes bit for bit what the C++ path computes.
#pragma once

#include <string>

#include "emit/cpp_header.hpp"

namespace rtmor {

struct CWrapperFiles {
  std::string header_name, header;  // "<Name>_c.h" and its text
  std::string source_name, source;  // "<Name>_c.cpp" and its text
};

// The C prefix P: the namespace's identifiers and the class name joined by '_'; in the global
// namespace the class name and "_c".
std::string c_prefix(const EmitOptions& options);

// The two files for the model whose C++ header emit_cpp_header produced as "<Name>.hpp".
CWrapperFiles emit_c_wrapper(const StateSpace& model, const EmitOptions& options);

}  // namespace rtmor
