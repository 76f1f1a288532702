// SPDX-License-Identifier: MIT
// The solver's one instantiation for D = 3 (integrate.cppm declares it extern); see solver_2d.cpp.
module rime.integrate;

template class rime::Solver<3>;
